// Internal to the glslang module: a global variable initialised from a
// uniform or another global. GLSL ES 1.00 asks for a constant expression;
// WebGL 1 browsers take it for old content, with a warning, and so does
// phongcheck (glslang is given GL_EXT_shader_non_constant_global_initializers).
#pragma once

#include "harness/core/diagnostic.h"
#include "harness/source/shader_source.h"

#include <vector>

namespace glslang {
class TIntermediate;
}

namespace phongcheck::glslang_detail {

[[nodiscard]] std::vector<Diagnostic> checkGlobalInitialisers(const glslang::TIntermediate& intermediate, const PreparedSource& source);

}  // namespace phongcheck::glslang_detail
