#include "harness/bind/delivery.h"

#include <fmt/format.h>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>

namespace phongcheck {
namespace {

using reference::Light;
using reference::Scene;

// A light the scene lacks is black, disabled and unattenuated (DESIGN.md),
// and sits at the eye: there L = V, so no normalize(L + V), distance or
// reflection of the program's is undefined for a light the page would have
// placed somewhere. (At the world's origin, the sphere's centre, L + V was
// 0 where the surface faces the eye, and a correct Blinn program failed.)
Light lightOrNeutral(const Scene& scene, int index) {
  if (index < int(scene.lights.size())) return scene.lights[std::size_t(index)];
  Light neutral;
  neutral.positionWorld = scene.camera.eyeWorld;
  return neutral;
}

std::vector<double> fromVec3(const glm::dvec3& v) { return {v.x, v.y, v.z}; }
std::vector<double> fromMat4(const glm::dmat4& m) {
  const double* p = glm::value_ptr(m);
  return {p, p + 16};
}

// The quantity's value in its natural form: vec3 (no w), mat4, or a scalar.
std::vector<double> valueOf(const Quantity& q, const Scene& scene, const reference::SceneTransforms& t, GlslType declared) {
  const Light light = lightOrNeutral(scene, q.light);
  const auto& m = scene.material;
  switch (q.kind) {
    case QuantityKind::ClipFromModel: return fromMat4(t.clipFromModel);
    case QuantityKind::WorldFromModel: return fromMat4(t.worldFromModel);
    case QuantityKind::EyeFromWorld: return fromMat4(t.eyeFromWorld);
    case QuantityKind::ClipFromEye: return fromMat4(t.clipFromEye);
    case QuantityKind::EyeFromModel: return fromMat4(t.eyeFromModel);
    case QuantityKind::ClipFromWorld: return fromMat4(t.clipFromWorld);
    case QuantityKind::NormalWorldFromModel:
      // A mat4 normal matrix is what course code computes: the full 4×4 inverse transpose.
      return declared == GlslType::Mat4 ? fromMat4(glm::inverseTranspose(t.worldFromModel)) : std::vector<double>{};
    case QuantityKind::NormalEyeFromModel:
      return declared == GlslType::Mat4 ? fromMat4(glm::inverseTranspose(t.eyeFromModel)) : std::vector<double>{};
    case QuantityKind::EyePositionWorld: return fromVec3(scene.camera.eyeWorld);
    case QuantityKind::LightPositionWorld: return fromVec3(light.positionWorld);
    case QuantityKind::LightPositionEye: return fromVec3(glm::dvec3(t.eyeFromWorld * glm::dvec4(light.positionWorld, 1.0)));
    case QuantityKind::LightAmbient: return fromVec3(light.ambient);
    case QuantityKind::LightDiffuse: return fromVec3(light.diffuse);
    case QuantityKind::LightSpecular: return fromVec3(light.specular);
    case QuantityKind::LightColor: return fromVec3(light.diffuse);
    case QuantityKind::LightAmbientProduct: return fromVec3(light.ambient * m.ambient);
    case QuantityKind::LightDiffuseProduct: return fromVec3(light.diffuse * m.diffuse);
    case QuantityKind::LightSpecularProduct: return fromVec3(light.specular * m.specular);
    case QuantityKind::LightAttenuation: return fromVec3(light.attenuationCoefficients);
    case QuantityKind::LightEnabled: return {q.light < int(scene.lights.size()) ? 1.0 : 0.0};
    case QuantityKind::AmbientGlobal: {
      glm::dvec3 sum(0.0);
      for (const auto& l : scene.lights) sum += l.ambient;
      return fromVec3(sum);
    }
    case QuantityKind::MaterialEmissive: return fromVec3(m.emissive);
    case QuantityKind::MaterialAmbient: return fromVec3(m.ambient);
    case QuantityKind::MaterialDiffuse: return fromVec3(m.diffuse);
    case QuantityKind::MaterialSpecular: return fromVec3(m.specular);
    case QuantityKind::MaterialShininess: return {m.shininess};
    case QuantityKind::Position: case QuantityKind::Normal: case QuantityKind::Color: break;
  }
  return {};
}

// The declared type decides the upload: floats, or ints as uniform1i gets
// them (JavaScript truncates toward zero; a bool is 0 or 1).
void appendAs(GlslType type, double v, UniformValue& u) {
  if (isFloatBased(type)) u.floats.push_back(float(v));
  else u.ints.push_back(isBoolBased(type) ? int(v != 0.0) : int(std::trunc(v)));
}

// Lay a natural value out for the declared type.
UniformValue shapedUniform(const InputBinding& b, std::vector<double> value, Shape shape, const reference::SceneTransforms& t) {
  UniformValue u{b.variable, b.type, {}, {}};
  if (b.grey && value.size() == 3) value.resize(1);  // a grey light's one intensity (undeliverable() keeps coloured ones out)
  if (shape == Shape::NormalMatrix && b.type == GlslType::Mat3) {
    const glm::dmat3 n = b.quantity->kind == QuantityKind::NormalWorldFromModel ? t.normalWorldFromModel : t.normalEyeFromModel;
    const double* p = glm::value_ptr(n);
    value.assign(p, p + 9);
  }
  if (b.type == GlslType::Vec4 && value.size() == 3) value.push_back(shape == Shape::Direction ? 0.0 : 1.0);
  for (double v : value) appendAs(b.type, v, u);
  return u;
}

UniformValue constantUniform(const InputBinding& b) {
  UniformValue u{b.variable, b.type, {}, {}};
  const std::size_t n = std::size_t(std::max(1, componentCount(b.type)));
  for (std::size_t i = 0; i < n; ++i) appendAs(b.type, i < b.constant.size() ? b.constant[i] : 0.0, u);
  return u;
}

AttributeStream attributeStream(const InputBinding& b, const Scene& scene, const reference::Mesh& mesh) {
  const bool four = b.type == GlslType::Vec4;
  AttributeStream s{b.variable, four ? 4 : 3, {}};
  s.data.reserve(mesh.positionsModel.size() * std::size_t(s.components));
  for (std::size_t v = 0; v < mesh.positionsModel.size(); ++v) {
    glm::vec4 value;
    switch (b.quantity->kind) {
      case QuantityKind::Position: value = glm::vec4(mesh.positionsModel[v], 1.0f); break;
      case QuantityKind::Normal: value = glm::vec4(mesh.normalsModel[v], 0.0f); break;
      default: value = glm::vec4(glm::vec3(scene.material.diffuse), 1.0f); break;  // color = Kd
    }
    for (int c = 0; c < s.components; ++c) s.data.push_back(value[c]);
  }
  return s;
}

// A constant attribute (`set`): the same value at every vertex, as WebGL's
// vertexAttrib4f gives a disabled array.
AttributeStream constantAttribute(const InputBinding& b, const reference::Mesh& mesh) {
  AttributeStream s{b.variable, std::max(1, componentCount(b.type)), {}};
  s.data.reserve(mesh.positionsModel.size() * std::size_t(s.components));
  for (std::size_t v = 0; v < mesh.positionsModel.size(); ++v)
    for (int c = 0; c < s.components; ++c) s.data.push_back(std::size_t(c) < b.constant.size() ? float(b.constant[std::size_t(c)]) : 0.0f);
  return s;
}

}  // namespace

std::string undeliverable(const BindingPlan& plan, const Scene& scene) {
  // Asked for every scene: nothing is derived unless a float holds a light colour.
  if (std::none_of(plan.inputs.begin(), plan.inputs.end(), [](const InputBinding& b) { return b.grey; })) return {};
  const auto transforms = reference::deriveTransforms(scene);
  for (const auto& b : plan.inputs) {
    if (!b.grey) continue;
    const auto v = valueOf(*b.quantity, scene, transforms, b.type);
    if (v.size() == 3 && (v[0] != v[1] || v[1] != v[2]))
      return fmt::format("{} is a float, which holds a white or grey light, and this scene's {} is coloured ({:g}, {:g}, {:g})", b.variable,
                         quantityName(*b.quantity), v[0], v[1], v[2]);
  }
  return {};
}

Delivery deliver(const BindingPlan& plan, const Scene& scene, const reference::Mesh& mesh) {
  const auto transforms = reference::deriveTransforms(scene);
  Delivery out;
  for (const auto& b : plan.inputs) {
    if (b.attribute) {
      if (b.quantity) out.attributes.push_back(attributeStream(b, scene, mesh));
      else if (!b.constant.empty()) out.attributes.push_back(constantAttribute(b, mesh));
      continue;
    }
    if (b.quantity) {
      const Shape shape = infoOf(b.quantity->kind).shape;
      out.uniforms.push_back(shapedUniform(b, valueOf(*b.quantity, scene, transforms, b.type), shape, transforms));
    } else if (!b.constant.empty()) {
      out.uniforms.push_back(constantUniform(b));
    }
  }
  return out;
}

Scene sceneAsDelivered(const BindingPlan& plan, Scene scene) {
  if (const auto* shininess = plan.boundTo(QuantityKind::MaterialShininess); shininess && shininess->type == GlslType::Int) {
    scene.material.shininess = std::trunc(scene.material.shininess);
  }
  return scene;
}

}  // namespace phongcheck
