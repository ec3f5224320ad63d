#include "harness/validate/glslang_loop_check.h"

#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include <cstdlib>
#include <optional>

namespace phongcheck::glslang_detail {
namespace {

// The constant a loop condition compares its index against, if any.
std::optional<long long> constantBound(glslang::TIntermTyped* test) {
  auto* binary = test ? test->getAsBinaryNode() : nullptr;
  if (!binary) return std::nullopt;
  for (glslang::TIntermTyped* side : {binary->getRight(), binary->getLeft()}) {
    if (auto* c = side->getAsConstantUnion(); c && c->getConstArray().size() == 1) {
      const auto& value = c->getConstArray()[0];
      switch (value.getType()) {
        case glslang::EbtInt: return value.getIConst();
        case glslang::EbtFloat: return (long long)value.getDConst();
        default: return std::nullopt;
      }
    }
  }
  return std::nullopt;
}

class LoopBounds : public glslang::TIntermTraverser {
 public:
  explicit LoopBounds(const PreparedSource& source) : source_(source) {}
  std::vector<Diagnostic> found;

  bool visitLoop(glslang::TVisit, glslang::TIntermLoop* loop) override {
    const auto bound = constantBound(loop->getTest());
    if (bound && std::llabs(*bound) >= kLlvmpipeSkippedLoopBound) {
      const SourceLine where = source_.map(loop->getLoc().line);
      found.push_back({where.file, where.line, loop->getLoc().column, Severity::Warning,
                       "this loop is bounded at " + std::to_string(*bound) +
                           "; Mesa's llvmpipe, which renders here, skips loops bounded at 32768 or more, so this check "
                           "can differ from a browser; keep loop bounds small",
                       "phongcheck"});
    }
    return true;
  }

 private:
  const PreparedSource& source_;
};

}  // namespace

std::vector<Diagnostic> checkLoopBounds(const glslang::TIntermediate& intermediate, const PreparedSource& source) {
  LoopBounds check(source);
  if (auto* root = intermediate.getTreeRoot()) root->traverse(&check);
  return check.found;
}

}  // namespace phongcheck::glslang_detail
