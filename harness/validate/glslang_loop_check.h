// Internal to the glslang module: loops llvmpipe, which renders here, does
// not run as a browser does. Measured on Mesa 22.3.6: one shader invocation
// stops after about 65,535 loop iterations in all, whatever the loops. (Its
// other limit, fragment `mediump int` evaluated in 16 bits so that a bound of
// 32,768 or more wraps, is cured where the program is drawn: ints are drawn
// as highp, render/llvmpipe_text.h.) A shader whose loops need more cannot be
// judged here: neither pass nor fail would be true.
#pragma once

#include "harness/core/diagnostic.h"
#include "harness/source/shader_source.h"

#include <optional>
#include <vector>

namespace glslang {
class TIntermediate;
}

namespace phongcheck::glslang_detail {

inline constexpr long long kLlvmpipeLoopIterations = 65535;

struct LoopBudget {
  long long iterations = 0;             // every loop's count, times the counts of the loops around it
  std::optional<Diagnostic> overBudget;  // at the loop that takes the total past llvmpipe's
};

// Loops with a constant bound count (GLSL ES 1.00 allows no other); a loop
// in a helper counts once, however often it is called.
[[nodiscard]] LoopBudget countLoopIterations(const glslang::TIntermediate& intermediate, const PreparedSource& source);

// `a[i]` inside a loop on i whose constant range leaves a's elements (a
// lamp loop of two over a material array of one): a warning at the index.
// GLSL ES leaves the value undefined (browsers differ: some clamp the index).
[[nodiscard]] std::vector<Diagnostic> indicesPastTheEnd(const glslang::TIntermediate& intermediate, const PreparedSource& source);

}  // namespace phongcheck::glslang_detail
