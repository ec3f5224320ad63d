#include "harness/core/glsl_type.h"

namespace phongcheck {

GlslType glslTypeFromGlEnum(int glEnum) {
  switch (glEnum) {
    case 0x1406: return GlslType::Float;
    case 0x8B50: return GlslType::Vec2;
    case 0x8B51: return GlslType::Vec3;
    case 0x8B52: return GlslType::Vec4;
    case 0x1404: return GlslType::Int;
    case 0x8B53: return GlslType::IVec2;
    case 0x8B54: return GlslType::IVec3;
    case 0x8B55: return GlslType::IVec4;
    case 0x8B56: return GlslType::Bool;
    case 0x8B57: return GlslType::BVec2;
    case 0x8B58: return GlslType::BVec3;
    case 0x8B59: return GlslType::BVec4;
    case 0x8B5A: return GlslType::Mat2;
    case 0x8B5B: return GlslType::Mat3;
    case 0x8B5C: return GlslType::Mat4;
    case 0x8B5E: return GlslType::Sampler2D;
    case 0x8B60: return GlslType::SamplerCube;
    default: return GlslType::Other;
  }
}

std::string_view glslTypeName(GlslType type) {
  switch (type) {
    case GlslType::Float: return "float";
    case GlslType::Vec2: return "vec2";
    case GlslType::Vec3: return "vec3";
    case GlslType::Vec4: return "vec4";
    case GlslType::Int: return "int";
    case GlslType::IVec2: return "ivec2";
    case GlslType::IVec3: return "ivec3";
    case GlslType::IVec4: return "ivec4";
    case GlslType::Bool: return "bool";
    case GlslType::BVec2: return "bvec2";
    case GlslType::BVec3: return "bvec3";
    case GlslType::BVec4: return "bvec4";
    case GlslType::Mat2: return "mat2";
    case GlslType::Mat3: return "mat3";
    case GlslType::Mat4: return "mat4";
    case GlslType::Sampler2D: return "sampler2D";
    case GlslType::SamplerCube: return "samplerCube";
    case GlslType::Other: return "other";
  }
  return "other";
}

int componentCount(GlslType type) {
  switch (type) {
    case GlslType::Float: case GlslType::Int: case GlslType::Bool: return 1;
    case GlslType::Vec2: case GlslType::IVec2: case GlslType::BVec2: return 2;
    case GlslType::Vec3: case GlslType::IVec3: case GlslType::BVec3: return 3;
    case GlslType::Vec4: case GlslType::IVec4: case GlslType::BVec4: case GlslType::Mat2: return 4;
    case GlslType::Mat3: return 9;
    case GlslType::Mat4: return 16;
    default: return 0;
  }
}

bool isFloatBased(GlslType t) {
  return t == GlslType::Float || t == GlslType::Vec2 || t == GlslType::Vec3 || t == GlslType::Vec4 ||
         t == GlslType::Mat2 || t == GlslType::Mat3 || t == GlslType::Mat4;
}
bool isBoolBased(GlslType t) {
  return t == GlslType::Bool || t == GlslType::BVec2 || t == GlslType::BVec3 || t == GlslType::BVec4;
}

}  // namespace phongcheck
