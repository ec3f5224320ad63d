// Internal to the glslang module: loops whose constant bound llvmpipe does
// not honour. Measured on Mesa 22.3.6: a `for` loop bounded at 32768 or more
// runs zero times, and a fragment's loops stop after about 65535 iterations
// in all, so such a shader renders here unlike in a browser.
#pragma once

#include "harness/core/diagnostic.h"
#include "harness/source/shader_source.h"

#include <vector>

namespace glslang {
class TIntermediate;
}

namespace phongcheck::glslang_detail {

inline constexpr long long kLlvmpipeSkippedLoopBound = 32768;

[[nodiscard]] std::vector<Diagnostic> checkLoopBounds(const glslang::TIntermediate& intermediate,
                                                      const PreparedSource& source);

}  // namespace phongcheck::glslang_detail
