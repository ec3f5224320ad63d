// How far a correct fp32 shader may honestly land from the double reference
// at a point, and whether the point has an answer at all.
//
// The shader computes in fp32 from inputs that are themselves rounded (the
// interpolated P and N, the uniforms). Each direction it builds (N, L, V, R,
// H) is off by an angle of about kFp32InputError divided by the length of
// the vector it normalised; each distance by that much relative to the
// positions involved. The spread is the change of the lecture's sum when
// those errors act, evaluated as finite differences of the scalar steps
// (max(0, ·), pow(·, Se), Att(d)), so it grows where the model is stiff:
// with Se at the highlight's rim and peak, with 1/d² near the light, with
// 1/|L + V| where the halfway vector vanishes. Points where a quantity has
// no defined value are named instead (GLSL ES 1.00 §8: pow(0, y ≤ 0) and
// normalize of a zero vector are undefined).
#pragma once

#include "reference/models.h"

#include <cstdint>
#include <optional>
#include <string_view>

namespace reference {

enum class Undefined : std::uint8_t {
  None,
  ZeroNormal,      // normalize(N) with |N| = 0
  LightAtPoint,    // L = normalize(light − P) with the light on the point
  HalfVectorZero,  // H = normalize(L + V) with L + V = 0 (light exactly opposite the eye)
  PowZeroToZero,   // pow(0, Se) with Se ≤ 0
};
inline constexpr int kUndefinedKinds = 5;

[[nodiscard]] std::string_view undefinedReason(Undefined u);
[[nodiscard]] std::string_view undefinedId(Undefined u);  // short, for JSON: "pow-zero-to-zero"

// The relative error an fp32 shader carries into each value it derives: 8
// ulps of 2⁻²⁴. Calibrated on this machine's llvmpipe: over the ladder and
// the stress catalogue, wherever the spread exceeds the canvas tolerance,
// the bundled shaders' errors used at most 5% of it (`phongcheck stress
// --json`: largest_share_of_spread), a 20× margin. 64 ulps used 0.6%.
inline constexpr double kFp32InputError = 8.0 / 16777216.0;

struct Conditioning {
  glm::dvec3 spread{0.0};  // per channel, absolute: how far the colour can move
  Undefined undefined = Undefined::None;
  std::optional<glm::dvec3> colour;  // the lighting sum it evaluated on the way (Lighting models, defined points)
};

// At one evaluation point: P in eye space and N as the shader holds it
// before the model (re)normalises it.
[[nodiscard]] Conditioning conditionAt(const ShadingModel& model, const glm::dvec3& positionEye, const glm::dvec3& normalEye,
                                       bool normalise, const ShadingContext& context);

}  // namespace reference
