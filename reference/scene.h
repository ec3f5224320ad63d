// The scene as the reference models it: camera, model placement, lights and
// material, all in double precision. Pure data; the harness fills it from the
// suite and derives the uniforms it uploads from the same values.
#pragma once

#include <glm/glm.hpp>
#include <vector>

namespace reference {

struct Camera {
  glm::dvec3 eyeWorld{0.0, 0.0, 3.0};
  glm::dvec3 targetWorld{0.0, 0.0, 0.0};
  glm::dvec3 upWorld{0.0, 1.0, 0.0};
  double fovyDegrees = 45.0;
  double nearPlane = 1.0;
  double farPlane = 10.0;
  bool operator==(const Camera&) const = default;  // whole: the reference cache's key
};

// worldFromModel = translate · rotate · scale (scale applied first).
struct ModelPlacement {
  glm::dvec3 translateWorld{0.0};
  glm::dvec3 rotationAxis{0.0, 1.0, 0.0};
  double rotationDegrees = 0.0;
  glm::dvec3 scale{1.0};
  bool operator==(const ModelPlacement&) const = default;  // whole: the reference cache's key
};

enum class Attenuation { None, InverseDistance, InverseSquare, OpenGL };

struct Light {
  glm::dvec3 positionWorld{0.0};
  glm::dvec3 ambient{0.0};   // Ia
  glm::dvec3 diffuse{0.0};   // Id
  glm::dvec3 specular{0.0};  // Is
  Attenuation attenuation = Attenuation::None;
  glm::dvec3 attenuationCoefficients{1.0, 0.0, 0.0};  // c1, c2, c3
  bool operator==(const Light&) const = default;  // whole: the reference cache's key
};

// Neutral values (DESIGN.md): a term a scene does not use contributes nothing.
struct Material {
  glm::dvec3 emissive{0.0};  // Ke
  glm::dvec3 ambient{0.0};   // Ka
  glm::dvec3 diffuse{0.0};   // Kd
  glm::dvec3 specular{0.0};  // Ks
  double shininess = 1.0;    // Se, as delivered to the shader
  bool operator==(const Material&) const = default;  // whole: the reference cache's key
};

struct Scene {
  int width = 256;
  int height = 256;
  glm::dvec3 background{0.0, 0.2, 0.1};
  Camera camera;
  ModelPlacement model;
  std::vector<Light> lights;
  Material material;
  bool operator==(const Scene&) const = default;  // whole: the reference cache's key
  // Whether any light dims with distance (elsewhere Att is the constant 1).
  [[nodiscard]] bool anyLightAttenuates() const {
    for (const Light& l : lights)
      if (l.attenuation != Attenuation::None) return true;
    return false;
  }
};

}  // namespace reference
