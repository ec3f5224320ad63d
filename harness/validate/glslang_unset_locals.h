// Internal to the glslang module: locals read before anything is written
// to them (GlslUnsetRead). Accumulators declared with no value and summed
// in a lamp loop are the common case: llvmpipe folded such a sum to a
// constant, so that no light, material or position reached the colour at
// all, and "never reaches the colour" was said of each of them.
#pragma once

#include "harness/core/diagnostic.h"
#include "harness/source/shader_source.h"
#include "harness/validate/glsl_facts.h"

#include <vector>

namespace glslang {
class TIntermediate;
}

namespace phongcheck::glslang_detail {

// Each local's first appearance, in the order the code runs on a first pass.
struct LocalAppearances {
  std::vector<GlslUnsetRead> unsetReads;                          // GlslFacts::unsetReads
  std::vector<std::pair<std::string, int>> conditionalLocals;   // GlslFacts::conditionalLocals
};
[[nodiscard]] LocalAppearances findLocalAppearances(const glslang::TIntermediate& intermediate);
// The warning at each, in the user's lines.
[[nodiscard]] std::vector<Diagnostic> unsetReadWarnings(const GlslFacts& facts, const PreparedSource& source);

}  // namespace phongcheck::glslang_detail
