// Internal to the glslang module: the undefined-prone operations
// (GlslOperation) whose result reaches nothing a shader outputs. One
// course program computed `float att0 = 1.0/(1.0 + 0.0*r0 + …)` from
// `r0 = sqrt(pow(u_LampSet[0].pos.x, 2.0) + …)` and never used att0: pow of
// a negative base is undefined, but a value nothing reads changes no
// pixel, and watching it failed a correct step.
#pragma once

#include <set>
#include <string>
#include <utility>
#include <vector>

class TIntermNode;  // glslang declares it outside its namespace
namespace glslang {
class TIntermediate;
}  // namespace glslang

namespace phongcheck::glslang_detail {

// The operation nodes (pow, normalize, sqrt, inversesqrt, log, log2, a
// division) that lie only in what locals are given that no live code reads
// (and those locals: a probe of one proves nothing about the colour),
// where live code is what writes an output, a varying, a global or a
// parameter, a condition, a return, an index, or a call of the program's
// own functions (which may write through `out`).
struct DeadValues {
  std::set<const TIntermNode*> operations;
  std::vector<std::pair<std::string, int>> locals;  // each value given to a local nothing live reads: (name, compiler line)
};
[[nodiscard]] DeadValues findDeadValues(const glslang::TIntermediate& intermediate);

}  // namespace phongcheck::glslang_detail
