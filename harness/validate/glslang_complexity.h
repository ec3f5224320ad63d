// Internal to the glslang module: the two size limits Chromium's WebGL
// compiler (ANGLE) puts on a shader's syntax tree, which glslang does not.
// - Depth: at most 256 nodes with children on the way from the root to any
//   node ("Expression too complex"). Measured in ANGLE's tree, where a block,
//   an if and the block it guards, a loop, an operator, a call and a
//   declaration are each one; glslang's tree is counted as ANGLE's would be
//   (a braceless if still guards a block, a for loop's own wrapper is none,
//   a declaration is an aggregate in both).
// - Calls: at most 256 functions on the call stack, main included, along any
//   chain of calls in the shader, called or not ("Call stack too deep").
// Both measured against the browser in tests/browser_agreement.
#pragma once

#include "harness/core/diagnostic.h"
#include "harness/source/shader_source.h"

#include <vector>

namespace glslang {
class TIntermediate;
}

namespace phongcheck::glslang_detail {

inline constexpr int kAngleMaxTreeDepth = 256;
inline constexpr int kAngleMaxCallStackDepth = 256;

[[nodiscard]] std::vector<Diagnostic> checkComplexity(const glslang::TIntermediate& intermediate, const PreparedSource& source);

}  // namespace phongcheck::glslang_detail
