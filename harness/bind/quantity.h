// The semantic quantities the harness can supply (DESIGN.md's table), by
// name: "position", "clip_from_model", "light[1].position_eye",
// "material.shininess". One table in quantity.cpp says each one's name,
// whether it is an attribute, and which declared types can receive it.
#pragma once

#include "harness/core/glsl_type.h"

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace phongcheck {

enum class QuantityKind {
  Position, Normal, Color,
  ClipFromModel, WorldFromModel, EyeFromWorld, ClipFromEye, EyeFromModel, ClipFromWorld,
  NormalWorldFromModel, NormalEyeFromModel, EyePositionWorld,
  LightPositionWorld, LightPositionEye, LightAmbient, LightDiffuse, LightSpecular, LightColor,
  LightAmbientProduct, LightDiffuseProduct, LightSpecularProduct, LightAttenuation, LightEnabled,
  AmbientGlobal,
  MaterialEmissive, MaterialAmbient, MaterialDiffuse, MaterialSpecular, MaterialShininess,
};

// How a value is laid out and which declared types may receive it.
enum class Shape {
  Point,         // vec3, or vec4 with w = 1
  Direction,     // vec3, or vec4 with w = 0
  Colour,        // vec3, or vec4 with alpha 1
  Coefficients,  // vec3 only
  Matrix4,       // mat4 only
  NormalMatrix,  // mat3, or mat4 (the full inverse transpose)
  Scalar,        // float, or int (truncated, as uniform1i would)
  Flag,          // bool, int or float: 1 or 0
};

struct QuantityInfo {
  QuantityKind kind;
  std::string_view name;  // for per-light kinds, the part after "light[i]."
  bool perLight;
  bool attribute;
  Shape shape;
  std::string_view meaning;
};

struct Quantity {
  QuantityKind kind = QuantityKind::Position;
  int light = 0;  // for per-light kinds
  friend bool operator==(const Quantity&, const Quantity&) = default;
};

[[nodiscard]] std::span<const QuantityInfo> allQuantities();
[[nodiscard]] const QuantityInfo& infoOf(QuantityKind kind);
[[nodiscard]] std::optional<Quantity> parseQuantity(std::string_view text);
[[nodiscard]] std::string quantityName(const Quantity& q);
[[nodiscard]] bool accepts(Shape shape, GlslType declared);
[[nodiscard]] std::string acceptedTypesText(Shape shape);
// Every quantity's name, per-light ones as light[0]. …: the candidates for
// "did you mean" suggestions.
[[nodiscard]] std::vector<std::string> allQuantityNames();
// Those an input of this type and kind can hold: a mat4 uniform, matrices.
[[nodiscard]] std::vector<std::string> quantityNamesFor(GlslType type, bool attribute);

// Closest names (edit distance) among `candidates`, best first, at most `n`.
[[nodiscard]] std::vector<std::string> closestNames(std::string_view name, const std::vector<std::string>& candidates,
                                                    std::size_t n = 3);

}  // namespace phongcheck
