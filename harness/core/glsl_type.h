// The GLSL types a uniform or attribute can be declared with, and their GL
// enum values (standard numbers, so no GL header is needed here).
#pragma once

#include <optional>
#include <string_view>

namespace phongcheck {

enum class GlslType {
  Float, Vec2, Vec3, Vec4,
  Int, IVec2, IVec3, IVec4,
  Bool, BVec2, BVec3, BVec4,
  Mat2, Mat3, Mat4,
  Sampler2D, SamplerCube,
  Other,
};

[[nodiscard]] GlslType glslTypeFromGlEnum(int glEnum);
[[nodiscard]] std::string_view glslTypeName(GlslType type);
[[nodiscard]] int componentCount(GlslType type);  // 16 for mat4, 0 for samplers
[[nodiscard]] bool isFloatBased(GlslType type);   // float, vecN, matN
[[nodiscard]] bool isBoolBased(GlslType type);

}  // namespace phongcheck
