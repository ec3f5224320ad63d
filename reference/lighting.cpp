#include "reference/lighting.h"

#include <algorithm>
#include <cmath>

namespace reference {
namespace {

template <typename T>
T attenuationIn(const Light& light, T d, AttenuationChange change = AttenuationChange::None) {
  switch (light.attenuation) {
    case Attenuation::None: return T(1);
    case Attenuation::InverseDistance: return T(1) / d;
    case Attenuation::InverseSquare: return change == AttenuationChange::InverseDistanceForSquare ? T(1) / d : T(1) / (d * d);
    case Attenuation::OpenGL: {
      const glm::dvec3& c = light.attenuationCoefficients;
      const T linear = T(change == AttenuationChange::LinearQuadraticSwapped ? c.z : c.y);
      const T quadratic = T(change == AttenuationChange::LinearQuadraticSwapped ? c.y : c.z);
      const T att = T(1) / (T(c.x) + linear * d + quadratic * d * d);
      return change == AttenuationChange::WithoutMin ? att : std::min(T(1), att);
    }
  }
  return T(1);
}

template <typename T>
using Vec3 = glm::vec<3, T, glm::defaultp>;

template <typename T>
Vec3<T> widen(const glm::dvec3& v) {
  return Vec3<T>(T(v.x), T(v.y), T(v.z));
}

// The P that L = light − P starts from, in eye space: the point, or the
// wrong models' normalised one. The view is rigid, so the world-space P
// normalised is (P − o)/|P − o| + o in eye space, o the world's origin.
template <typename T>
Vec3<T> pointTowardsLightIn(const glm::dvec3& positionEye, const EyeLight& light, PointNormalised how) {
  const Vec3<T> P = widen<T>(positionEye);
  switch (how) {
    case PointNormalised::No: return P;
    case PointNormalised::InEye: return glm::normalize(P);
    case PointNormalised::InWorld: {
      const Vec3<T> origin = widen<T>(light.worldOriginEye);
      return glm::normalize(P - origin) + origin;
    }
  }
  return P;
}

// L = light − P as the options read it (which light position, which P).
template <typename T>
Vec3<T> towardsLightIn(const glm::dvec3& positionEye, const EyeLight& light, const LightingOptions& o) {
  return widen<T>(o.lightPositionsInWorld ? light.light.positionWorld : light.positionEye) -
         pointTowardsLightIn<T>(positionEye, light, o.pointNormalised);
}

// The lecture's sum in precision T; one line per term.
template <typename T>
Vec3<T> sumIn(const glm::dvec3& positionEye, const glm::dvec3& normalEye, const std::vector<EyeLight>& lights,
              const Material& m, const LightingOptions& o, LightingTerms* terms, std::vector<LightGeometry>* geometry,
              const InterpolatedDirections* directions = nullptr) {
  const Vec3<T> N = widen<T>(normalEye);
  const Vec3<T> P = widen<T>(positionEye);  // V and the distance to the eye: the point as it is
  const T shininess = T(o.fixedShininess > 0.0 ? o.fixedShininess : m.shininess);
  Vec3<T> emissive(T(0)), ambient(T(0)), diffuse(T(0)), specular(T(0));
  if (!o.emissivePerLight) emissive = widen<T>(m.emissive);
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const EyeLight& eyeLight = lights[i];
    const Light& light = eyeLight.light;
    const bool given = directions && i < directions->towardsLights.size();
    const Vec3<T> lightPos = widen<T>(o.lightPositionsInWorld ? light.positionWorld
                                      : o.lightMovedByModel  ? eyeLight.positionEyeMovedByModel
                                                             : eyeLight.positionEye);
    const Vec3<T> toLight = lightPos - pointTowardsLightIn<T>(positionEye, eyeLight, o.pointNormalised);
    const Vec3<T> L = glm::normalize(given ? widen<T>(directions->towardsLights[i]) : toLight);  // unit, towards the light
    const bool eyeGiven = directions && directions->towardsEye;
    const Vec3<T> V = o.lightAsViewer ? L : glm::normalize(eyeGiven ? widen<T>(*directions->towardsEye) : -P);  // unit, towards the eye
    const T d = o.attenuationDistance == AttenuationDistance::ToLight ? glm::length(toLight)
              : o.attenuationDistance == AttenuationDistance::ToEye   ? glm::length(P)
                                                                      : T(1);
    const T att = attenuationIn(light, d, o.attenuationChange);
    if (o.emissiveAttenuated && &eyeLight == &lights.front() && !o.emissivePerLight) emissive *= att;
    const T nDotL = glm::dot(N, L);
    LightGeometry g{double(glm::length(toLight)), double(att), double(nDotL), 0.0, double(glm::length(L + V)), false};
    if (o.emissivePerLight) emissive += widen<T>(m.emissive);   // the lecture's literal reading
    ambient += widen<T>(light.ambient * m.ambient) * (o.ambientAttenuated ? att : T(1));  // ambient: not attenuated
    diffuse += widen<T>(light.diffuse * m.diffuse) * att * (o.clampNDotL ? std::max(T(0), nDotL) : nDotL);
    if (o.specular != Specular::None && !(o.gateSpecularByNDotL && nDotL <= T(0))) {
      T cosine = T(0);
      if (o.specular == Specular::Phong) {
        const Vec3<T> R = o.reflectLAboutN ? glm::reflect(L, N) : glm::reflect(-L, N);  // 2(N·L)N − L
        cosine = glm::dot(R, V);
      } else {
        const Vec3<T> sum = (o.halfFromUnnormalisedL ? toLight : L) + V;
        const Vec3<T> H = o.halfVectorUnit ? glm::normalize(sum) : sum;                // halfway vector
        cosine = glm::dot(N, H);
      }
      const T base = o.clampSpecular ? std::max(T(0), cosine) : cosine;
      // pow(0, Se) = 0 for Se > 0; a negative base (unclamped) gives NaN, as GLSL's pow does.
      specular += widen<T>(light.specular * m.specular) * att * std::pow(base, shininess);
      g.cosine = double(cosine);
      g.specularUsed = true;
    }
    if (geometry) geometry->push_back(g);
  }
  if (terms) {
    terms->emissive = glm::dvec3(emissive);
    terms->ambient = glm::dvec3(ambient);
    terms->diffuse = glm::dvec3(diffuse);
    terms->specular = glm::dvec3(specular);
  }
  return emissive + ambient + diffuse + specular;
}

}  // namespace

double attenuation(const Light& light, double d) { return attenuationIn(light, d); }

double attenuationSlope(const Light& light, double d) {
  switch (light.attenuation) {
    case Attenuation::None: return 0.0;
    case Attenuation::InverseDistance: return -1.0 / (d * d);
    case Attenuation::InverseSquare: return -2.0 / (d * d * d);
    case Attenuation::OpenGL: {
      const glm::dvec3& c = light.attenuationCoefficients;
      const double q = c.x + c.y * d + c.z * d * d;
      return 1.0 / q >= 1.0 ? 0.0 : -(c.y + 2.0 * c.z * d) / (q * q);  // min(1, …) holds: flat
    }
  }
  return 0.0;
}

glm::dvec3 towardsLight(const glm::dvec3& positionEye, const EyeLight& light, const LightingOptions& o) {
  return towardsLightIn<double>(positionEye, light, o);
}

LightingTerms lightPoint(const glm::dvec3& positionEye, const glm::dvec3& normalEye, const std::vector<EyeLight>& lights,
                         const Material& m, const LightingOptions& o, std::vector<LightGeometry>* geometry,
                         const InterpolatedDirections* directions) {
  LightingTerms t;
  (void)sumIn<double>(positionEye, normalEye, lights, m, o, &t, geometry, directions);
  return t;
}

glm::dvec3 lightPointLongDouble(const glm::dvec3& positionEye, const glm::dvec3& normalEye, const std::vector<EyeLight>& lights,
                                const Material& m, const LightingOptions& o) {
  return glm::dvec3(sumIn<long double>(positionEye, normalEye, lights, m, o, nullptr, nullptr));
}

}  // namespace reference
