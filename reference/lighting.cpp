#include "reference/lighting.h"

#include <algorithm>
#include <cmath>

namespace reference {

double attenuation(const Light& light, double d) {
  switch (light.attenuation) {
    case Attenuation::None: return 1.0;
    case Attenuation::InverseDistance: return 1.0 / d;
    case Attenuation::InverseSquare: return 1.0 / (d * d);
    case Attenuation::OpenGL: {
      const glm::dvec3& c = light.attenuationCoefficients;
      return std::min(1.0, 1.0 / (c.x + c.y * d + c.z * d * d));
    }
  }
  return 1.0;
}

glm::dvec3 towardsLight(const glm::dvec3& positionEye, const EyeLight& light, const LightingOptions& o) {
  const glm::dvec3 P = o.pointNormalised ? glm::normalize(positionEye) : positionEye;
  return (o.lightPositionsInWorld ? light.light.positionWorld : light.positionEye) - P;
}

LightingTerms lightPoint(const glm::dvec3& positionEye, const glm::dvec3& normalEye, const std::vector<EyeLight>& lights,
                         const Material& m, const LightingOptions& o) {
  LightingTerms t;
  const glm::dvec3 N = normalEye;
  const glm::dvec3 P = o.pointNormalised ? glm::normalize(positionEye) : positionEye;
  const double shininess = o.fixedShininess > 0.0 ? o.fixedShininess : m.shininess;
  if (!o.emissivePerLight) t.emissive = m.emissive;
  for (const auto& eyeLight : lights) {
    const Light& light = eyeLight.light;
    const glm::dvec3 toLight = towardsLight(positionEye, eyeLight, o);
    const glm::dvec3 L = glm::normalize(toLight);                     // unit vector towards the light
    const glm::dvec3 V = o.lightAsViewer ? L : glm::normalize(-P);     // unit vector towards the eye
    const double d = o.attenuationDistance == AttenuationDistance::ToLight ? glm::length(toLight)
                   : o.attenuationDistance == AttenuationDistance::ToEye   ? glm::length(P)
                                                                           : 1.0;
    const double att = attenuation(light, d);
    const double nDotL = glm::dot(N, L);
    if (o.emissivePerLight) t.emissive += m.emissive;                 // the lecture's literal reading
    t.ambient += light.ambient * m.ambient * (o.ambientAttenuated ? att : 1.0);  // ambient: not attenuated
    t.diffuse += light.diffuse * m.diffuse * att * (o.clampNDotL ? std::max(0.0, nDotL) : nDotL);
    if (o.specular == Specular::None || (o.gateSpecularByNDotL && nDotL <= 0.0)) continue;
    double cosine = 0.0;
    if (o.specular == Specular::Phong) {
      const glm::dvec3 R = o.reflectLAboutN ? glm::reflect(L, N) : glm::reflect(-L, N);  // 2(N·L)N − L
      cosine = glm::dot(R, V);
    } else {
      const glm::dvec3 H = o.halfVectorUnit ? glm::normalize(L + V) : L + V;             // halfway vector
      cosine = glm::dot(N, H);
    }
    const double base = o.clampSpecular ? std::max(0.0, cosine) : cosine;
    // pow(0, Se) = 0 for Se > 0; a negative base (unclamped) gives NaN, as GLSL's pow does.
    t.specular += light.specular * m.specular * att * std::pow(base, shininess);
  }
  return t;
}

}  // namespace reference
