// Internal to the glslang module: for loops as Appendix A of GLSL ES 1.00
// allows them (a constant start, bound and step on one index), with how
// many times each body runs, for the checks that walk the tree loop by loop
// (glslang_loop_check.h, glslang_unset_locals.h).
#pragma once

#include <glslang/Include/intermediate.h>

#include <map>
#include <optional>
#include <string>

namespace phongcheck::glslang_detail {

// A constant int or float, or nothing.
[[nodiscard]] std::optional<double> constantOf(glslang::TIntermTyped* node);
// The id of the symbol a node is, or -1.
[[nodiscard]] long long symbolIdOf(glslang::TIntermTyped* node);

// `for (i = a; i OP b; i += s)`: its index, how many times the body runs and
// the index's first and last value.
struct LoopRange {
  long long index = -1;
  std::string name;
  long long count = 0;
  double first = 0, last = 0;
};

// Nothing where any part is not a constant on the loop's index. `wrapper`:
// the sequence glslang puts a for loop and its initialiser in (or null).
[[nodiscard]] std::optional<LoopRange> rangeOf(const glslang::TIntermAggregate* wrapper, glslang::TIntermLoop& loop);

// Walks the tree handing each loop its range (nothing where rangeOf finds
// none) on the way in, and saying when it is left. glslang puts a for loop
// and its initialiser in a sequence of their own, seen before the loop.
class ForLoops : public glslang::TIntermTraverser {
 public:
  ForLoops() : TIntermTraverser(true, false, true) {}
  bool visitAggregate(glslang::TVisit visit, glslang::TIntermAggregate* node) override;
  bool visitLoop(glslang::TVisit visit, glslang::TIntermLoop* loop) override;

 protected:
  virtual void enterLoop(glslang::TIntermLoop& loop, std::optional<LoopRange> range) = 0;
  virtual void leaveLoop() = 0;

 private:
  std::map<const glslang::TIntermLoop*, const glslang::TIntermAggregate*> wrappers_;
};

}  // namespace phongcheck::glslang_detail
