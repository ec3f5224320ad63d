#include "reference/conditioning.h"

#include <algorithm>
#include <cmath>

namespace reference {
namespace {

constexpr double e = kFp32InputError;
// A vector this many errors long or shorter has no direction fp32 can trust.
constexpr double kSingularMultiple = 4.0;

// The largest change of f over [x − dx, x + dx]: one-sided finite
// differences, which see kinks (max) and peaks (pow at 1) a derivative misses.
template <typename F>
double changeOver(F f, double x, double dx) {
  const double at = f(x);
  const double change = std::max(std::abs(f(x + dx) - at), std::abs(at - f(x - dx)));
  return std::isfinite(change) ? change : 0.0;
}

}  // namespace

std::string_view undefinedReason(Undefined u) {
  switch (u) {
    case Undefined::None: return "";
    case Undefined::ZeroNormal: return "the normal has zero length: normalize(N) is undefined";
    case Undefined::LightAtPoint: return "the light lies on the point: normalize(light − P) is undefined";
    case Undefined::HalfVectorZero: return "L + V = 0 (light exactly opposite the eye): the halfway vector is undefined";
    case Undefined::PowZeroToZero: return "pow(0, Se) with Se ≤ 0 is undefined";
  }
  return "";
}

std::string_view undefinedId(Undefined u) {
  switch (u) {
    case Undefined::None: return "none";
    case Undefined::ZeroNormal: return "zero-normal";
    case Undefined::LightAtPoint: return "light-at-point";
    case Undefined::HalfVectorZero: return "half-vector-zero";
    case Undefined::PowZeroToZero: return "pow-zero-to-zero";
  }
  return "none";
}

Conditioning conditionAt(const ShadingModel& model, const glm::dvec3& P, const glm::dvec3& rawNormal, bool normalise,
                         const ShadingContext& context) {
  Conditioning out;
  if (model.kind == ModelKind::NormalsAsColour) {
    out.spread = glm::dvec3(e);  // (N + 1) / 2 of an attribute: one rounding
    return out;
  }
  const double normalLength = glm::length(rawNormal);
  if (normalise && !(normalLength > kSingularMultiple * e)) {  // NaN too: a vertex normalised zero
    out.undefined = Undefined::ZeroNormal;
    return out;
  }
  const glm::dvec3 N = normalise ? glm::normalize(rawNormal) : rawNormal;  // as shadePixel has it
  const double dN = e * (1.0 + 1.0 / std::max(normalLength, e));  // angle error of N
  const double dV = 2.0 * e;                                      // V = normalize(−P)
  const double p = glm::length(P);
  const LightingOptions& o = model.lighting;
  auto clampedIf = [](bool clamp) { return [clamp](double x) { return clamp ? std::max(0.0, x) : x; }; };

  if (model.kind == ModelKind::NDotL) {
    if (context.lights.empty()) return out;
    const EyeLight& light = context.lights.front();
    const glm::dvec3 toLight = towardsLight(P, light, o);
    const double positionError = e * (glm::length(light.positionEye) + p);
    const double d = glm::length(toLight);
    if (d <= kSingularMultiple * positionError) {
      out.undefined = Undefined::LightAtPoint;
      return out;
    }
    const double dNDotL = dN + e + positionError / d + e;
    out.spread = glm::dvec3(changeOver(clampedIf(o.clampNDotL), glm::dot(N, toLight / d), dNDotL) + e);
    return out;
  }

  thread_local std::vector<LightGeometry> geometry;  // reused: this runs once per pixel
  geometry.clear();
  const Material& m = context.scene->material;
  const LightingTerms terms = lightPoint(P, N, context.lights, m, o, &geometry);
  const double shininess = o.fixedShininess > 0.0 ? o.fixedShininess : m.shininess;
  glm::dvec3 spread = e * glm::abs(terms.sum());  // the final sum's own rounding
  for (std::size_t i = 0; i < context.lights.size(); ++i) {
    const Light& light = context.lights[i].light;
    const LightGeometry& g = geometry[i];
    const glm::dvec3 lightPos = o.lightPositionsInWorld ? light.positionWorld : context.lights[i].positionEye;
    const double positionError = e * (glm::length(lightPos) + p);  // absolute, of light − P
    if (g.distance <= kSingularMultiple * positionError) {
      out.undefined = Undefined::LightAtPoint;
      return out;
    }
    const double dL = e + positionError / g.distance;
    const double distanceError = o.attenuationDistance == AttenuationDistance::ToLight ? positionError
                               : o.attenuationDistance == AttenuationDistance::ToEye   ? e * p
                                                                                      : 0.0;
    const double dAtt = light.attenuation == Attenuation::None ? 0.0  // Att = 1 exactly
                      : std::abs(attenuationSlope(light, g.distance)) * distanceError + e * g.attenuation;
    const double dNDotL = dN + dL + e;
    const auto nDotLTerm = clampedIf(o.clampNDotL);
    const glm::dvec3 kd = light.diffuse * m.diffuse;
    spread += kd * (g.attenuation * changeOver(nDotLTerm, g.nDotL, dNDotL) + std::abs(nDotLTerm(g.nDotL)) * dAtt);
    if (o.ambientAttenuated) spread += light.ambient * m.ambient * dAtt;

    const glm::dvec3 ks = light.specular * m.specular;
    const bool gateMayToggle = o.gateSpecularByNDotL && std::abs(g.nDotL) <= dNDotL;
    if (ks == glm::dvec3(0.0) || (!g.specularUsed && !gateMayToggle)) continue;
    double dCosine = 0.0;
    if (o.specular == Specular::Phong) {
      dCosine = 2.0 * dN + dL + dV + e;  // R = 2(N·L)N − L doubles N's error
    } else {
      if (o.halfVectorUnit && g.halfLength <= kSingularMultiple * (dL + dV)) {
        out.undefined = Undefined::HalfVectorZero;
        return out;
      }
      dCosine = dN + (dL + dV) / std::min(g.halfLength, 1.0) + e;
    }
    const auto base = clampedIf(o.clampSpecular);
    if (shininess <= 0.0 && base(g.cosine - dCosine) <= 0.0) {
      out.undefined = Undefined::PowZeroToZero;
      return out;
    }
    const auto highlight = [&](double c) { return std::pow(base(c), shininess); };
    const double value = g.specularUsed ? highlight(g.cosine) : 0.0;
    double dHighlight = changeOver(highlight, g.cosine, dCosine);
    if (value > 0.0) dHighlight += value * shininess * std::abs(std::log(base(g.cosine))) * e;  // Se's rounding
    if (gateMayToggle) dHighlight = std::max(dHighlight, highlight(g.cosine));
    if (std::isfinite(value)) spread += ks * (g.attenuation * dHighlight + value * dAtt);
  }
  out.spread = spread;
  out.colour = terms.sum();
  return out;
}

}  // namespace reference
