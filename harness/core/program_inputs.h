// Values ready for upload, laid out for their declared GLSL types. Plain
// data shared by the binder (which makes them) and renderers (which upload).
#pragma once

#include "harness/core/glsl_type.h"

#include <string>
#include <vector>

namespace phongcheck {

struct UniformValue {
  std::string name;
  GlslType type = GlslType::Other;
  std::vector<float> floats;  // float-based types; matrices column-major
  std::vector<int> ints;      // int and bool types
};

struct AttributeStream {
  std::string name;
  int components = 0;       // per vertex
  std::vector<float> data;  // vertexCount · components
};

struct ProgramInputs {
  std::vector<UniformValue> uniforms;
  std::vector<AttributeStream> attributes;
};

}  // namespace phongcheck
