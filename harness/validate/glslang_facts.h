// Internal to the glslang module: GlslFacts read from one stage's AST.
#pragma once

#include "harness/validate/glsl_facts.h"

#include <string>

namespace glslang {
class TIntermediate;
}

namespace phongcheck::glslang_detail {

// `text` is what glslang parsed (the prepared text): AST positions are in it.
[[nodiscard]] GlslFacts collectFacts(const glslang::TIntermediate& intermediate, const std::string& text);

}  // namespace phongcheck::glslang_detail
