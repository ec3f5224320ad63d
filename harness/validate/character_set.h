// WebGL 1 takes shader text in the GLSL ES character set only, comments
// apart (WebGL 1.0 §6.18 "Characters Outside the GLSL Source Character
// Set"): a byte-order mark, or a letter such as 'é' in an identifier, fails
// in the browser. Checked before glslang, which would say no more than
// "unexpected token" about a stray byte.
#pragma once

#include "harness/core/diagnostic.h"
#include "harness/source/shader_source.h"

#include <vector>

namespace phongcheck {

// At most one error per line, at the first character outside the set.
[[nodiscard]] std::vector<Diagnostic> checkCharacterSet(const PreparedSource& source);

}  // namespace phongcheck
