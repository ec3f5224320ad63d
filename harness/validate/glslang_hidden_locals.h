// Internal to the glslang module: a local declared again in an inner block,
// `vec3 specular = …;` inside an `if` below an outer `vec3 specular`. What
// the inner one is given is never read, and the outer one, read after the
// block, keeps its old value: a term silently lost (REAL-CODE.md's
// "shadowed locals that disable a term"). A warning at the inner
// declaration; nothing where the inner variable is read (hiding on purpose).
#pragma once

#include "harness/core/diagnostic.h"
#include "harness/source/shader_source.h"
#include "harness/validate/glsl_facts.h"

#include <vector>

namespace glslang {
class TIntermediate;
}

namespace phongcheck::glslang_detail {

// Every such local of the shader (GlslFacts::hiddenLocals).
[[nodiscard]] std::vector<GlslHiddenLocal> findHiddenLocals(const glslang::TIntermediate& intermediate);
// The warning at each, in the user's lines.
[[nodiscard]] std::vector<Diagnostic> hiddenLocalWarnings(const GlslFacts& facts, const PreparedSource& source);

}  // namespace phongcheck::glslang_detail
