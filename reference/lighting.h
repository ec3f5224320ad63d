// The lecture's lighting model, per point, in double precision:
//
//   RGB = Ke + Σ_i [ Ia·Ka + Id·Kd·Att·max(0, N·L) + Is·Ks·Att·max(0, R·V)^Se ]
//   R = reflect(−L, N) = 2(N·L)N − L   (Phong)   or   (N·H)^Se, H = (L+V)/|L+V|
//   Att = 1 | 1/d | 1/d² | min(1, 1/(c1 + c2·d + c3·d²)); ambient is not attenuated
//
// Everything is in eye space (the eye at the origin); eye space is world
// space moved rigidly, so the result is the same. The switches below are the
// accepted readings of the lecture and the mistakes real course code makes;
// each wrong model is one switch away from the correct one.
#pragma once

#include "reference/scene.h"

#include <optional>
#include <vector>

namespace reference {

enum class Specular { None, Phong, BlinnPhong };
// Where a wrong model normalises P before L = light − P: eye-space code
// normalises the eye-space P, world-space code the world-space one.
enum class PointNormalised { No, InEye, InWorld };
enum class AttenuationDistance { ToLight, ToEye, OfUnitVector };
// Wrong readings of the attenuation formula the scene's light asks for.
enum class AttenuationChange {
  None,
  InverseDistanceForSquare,  // 1/d where 1/d² is asked
  WithoutMin,                // OpenGL's 1/(c1 + c2·d + c3·d²) without min(1, ·)
  LinearQuadraticSwapped,    // c1 + c3·d + c2·d²
};

struct LightingOptions {
  Specular specular = Specular::Phong;
  // Accepted readings.
  bool clampNDotL = true;          // max(0, N·L)
  bool gateSpecularByNDotL = false;  // no highlight where N·L ≤ 0
  bool emissivePerLight = false;   // the lecture's literal Σ_i (Ke + …)
  // Wrong models (false/default = correct).
  bool lightPositionsInWorld = false;  // light world position used with eye-space points
  bool reflectLAboutN = false;         // reflect(L, N) instead of reflect(−L, N)
  PointNormalised pointNormalised = PointNormalised::No;  // P normalised before L = light − P
  bool halfVectorUnit = true;          // H normalised
  bool clampSpecular = true;           // max(0, R·V)
  double fixedShininess = 0.0;         // > 0: Se replaced by this
  AttenuationDistance attenuationDistance = AttenuationDistance::ToLight;
  bool ambientAttenuated = false;
  bool lightAsViewer = false;          // V = L
  AttenuationChange attenuationChange = AttenuationChange::None;
  bool emissiveAttenuated = false;     // Ke multiplied by the (first) light's Att
  bool halfFromUnnormalisedL = false;  // H = normalize((light − P) + V), L not normalised first
  bool lightMovedByModel = false;      // the light position turned by the model matrix, as if part of the object
  bool operator==(const LightingOptions&) const = default;  // whole: the reference cache's key
};

// One point light in eye space, with its world position kept for the
// wrong model that mixes the two.
struct EyeLight {
  Light light;
  glm::dvec3 positionEye{0.0};
  glm::dvec3 positionEyeMovedByModel{0.0};  // eyeFromWorld · worldFromModel · position: the wrong model that moves it
  glm::dvec3 worldOriginEye{0.0};           // eyeFromWorld · (0, 0, 0): the wrong model that normalises the world-space P
};

struct LightingTerms {
  glm::dvec3 emissive{0.0}, ambient{0.0}, diffuse{0.0}, specular{0.0};
  [[nodiscard]] glm::dvec3 sum() const { return emissive + ambient + diffuse + specular; }
};

// What each light saw at the point, for the conditioning estimate
// (conditioning.h): the values the sum was built from.
struct LightGeometry {
  double distance = 0.0;     // |light − P|
  double attenuation = 1.0;  // Att
  double nDotL = 0.0;        // N·L, unclamped
  double cosine = 0.0;       // R·V or N·H, unclamped; 0 without specular
  double halfLength = 2.0;   // |L + V| (Blinn-Phong's singularity where it is 0)
  bool specularUsed = false; // the specular term was evaluated (not gated off, not None)
};

// L and V as a fragment shader gets them when the vertex shader computed
// them (unit there) and they were interpolated: one towards each light, one
// towards the eye, normalised again per pixel here. Either may be missing
// (no lights listed, no eye direction): that one comes from P, as a
// shader that computes only L per vertex has it. The distance for
// attenuation still comes from P.
struct InterpolatedDirections {
  std::vector<glm::dvec3> towardsLights;
  std::optional<glm::dvec3> towardsEye;
};

// P and N in eye space; N need not be unit (a caller that forgets to
// renormalise passes it as it is). `geometry`, when given, receives one
// entry per light; `directions`, when given, replaces L and V.
[[nodiscard]] LightingTerms lightPoint(const glm::dvec3& positionEye, const glm::dvec3& normalEye,
                                       const std::vector<EyeLight>& lights, const Material& material,
                                       const LightingOptions& options, std::vector<LightGeometry>* geometry = nullptr,
                                       const InterpolatedDirections* directions = nullptr);

// The same sum evaluated in long double, for testing the double reference
// against a higher-precision evaluation of the same formula.
[[nodiscard]] glm::dvec3 lightPointLongDouble(const glm::dvec3& positionEye, const glm::dvec3& normalEye,
                                              const std::vector<EyeLight>& lights, const Material& material,
                                              const LightingOptions& options);

[[nodiscard]] double attenuation(const Light& light, double distance);
// d Att / d d, for the conditioning estimate.
[[nodiscard]] double attenuationSlope(const Light& light, double distance);

// L = light − P as the options read it (which light position, which P):
// the one place both the N·L and the full model take it from.
[[nodiscard]] glm::dvec3 towardsLight(const glm::dvec3& positionEye, const EyeLight& light, const LightingOptions& options);

}  // namespace reference
