#include "harness/validate/glslang_loop_check.h"

#include "harness/validate/glslang_for_loops.h"

#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

namespace phongcheck::glslang_detail {
namespace {

// Each `a[i]` inside a loop on i whose range leaves a's elements.
class PastTheEnd : public ForLoops {
 public:
  explicit PastTheEnd(const PreparedSource& source) : source_(source) {}
  std::vector<Diagnostic> found;

  // An index under an `if` or `?:` whose condition reads it may be guarded
  // (`if (i < 1)`): not judged. A condition on something else (a mode
  // switch) guards nothing.
  bool visitSelection(glslang::TVisit visit, glslang::TIntermSelection* node) override {
    std::vector<long long> read;
    if (auto* condition = node->getCondition()) {
      struct Symbols : glslang::TIntermTraverser {
        std::vector<long long>* ids;
        void visitSymbol(glslang::TIntermSymbol* s) override { ids->push_back(s->getId()); }
      } symbols;
      symbols.ids = &read;
      condition->traverse(&symbols);
    }
    for (const long long id : read) {
      if (visit == glslang::EvPreVisit) guarded_.insert(id);
      else if (const auto it = guarded_.find(id); it != guarded_.end()) guarded_.erase(it);
    }
    return true;
  }

  bool visitBinary(glslang::TVisit visit, glslang::TIntermBinary* node) override {
    if (visit != glslang::EvPreVisit || node->getOp() != glslang::EOpIndexIndirect) return true;
    const auto* array = node->getLeft()->getAsSymbolNode();
    const long long index = symbolIdOf(node->getRight());
    if (!array || index < 0 || !array->getType().isArray() || array->getType().getOuterArraySize() <= 0) return true;
    const int size = array->getType().getOuterArraySize();
    for (auto it = ranges_.rbegin(); it != ranges_.rend(); ++it) {
      const LoopRange& r = it->range;
      if (r.index != index) continue;
      if (guarded_.count(index)) break;
      const double lowest = std::min(r.first, r.last), highest = std::max(r.first, r.last);
      if (r.count > 0 && (lowest < 0 || highest > size - 1)) {
        const std::string name = array->getName().c_str();
        const SourceLine where = source_.map(node->getLoc().line);
        if (said_.insert({name, where.line}).second)
          found.push_back({where.file, where.line, node->getLoc().column, Severity::Warning,
                           fmt::format("{}[{}]: {} runs from {:g} to {:g} (the loop at line {}), past its last element: {} has {} element{}; "
                                       "what a read past an array's end gives is undefined in GLSL ES (a browser may clamp the index, "
                                       "another read 0): keep the index within 0 to {}",
                                       name, r.name, r.name, r.first, r.last, source_.map(it->line).line, name, size, size == 1 ? "" : "s",
                                       size - 1),
                           "phongcheck"});
      }
      break;
    }
    return true;
  }

 private:
  void enterLoop(glslang::TIntermLoop& loop, std::optional<LoopRange> range) override {
    // A loop that may end early (`if (i >= u_count) break;`) may never reach
    // the indices past the end: its range proves nothing.
    if (range && loop.getBody() && leavesEarly(*loop.getBody())) range.reset();
    ranges_.push_back({range.value_or(LoopRange{}), loop.getLoc().line});
  }
  void leaveLoop() override { ranges_.pop_back(); }

  const PreparedSource& source_;
  struct Around {
    LoopRange range;
    int line = 0;
  };
  std::vector<Around> ranges_;        // the loops around, innermost last
  std::multiset<long long> guarded_;  // symbols read by the conditions of the ifs and ?: around
  std::set<std::pair<std::string, int>> said_;

  static bool leavesEarly(TIntermNode& body) {
    struct Branches : glslang::TIntermTraverser {
      bool found = false;
      bool visitBranch(glslang::TVisit, glslang::TIntermBranch* b) override {
        const auto op = b->getFlowOp();
        found = found || op == glslang::EOpBreak || op == glslang::EOpReturn || op == glslang::EOpKill;
        return true;
      }
    } branches;
    body.traverse(&branches);
    return branches.found;
  }
};

class Iterations : public ForLoops {
 public:
  explicit Iterations(const PreparedSource& source) : source_(source) {}
  LoopBudget budget;

 private:
  void enterLoop(glslang::TIntermLoop& loop, std::optional<LoopRange> range) override {
    const long long count = range ? range->count : 1;
    const long long around = multipliers_.empty() ? 1 : multipliers_.back();
    const long long here = (long long)std::min(1e15, double(around) * double(count));
    budget.iterations = (long long)std::min(1e15, double(budget.iterations) + double(here));
    if (budget.iterations > kLlvmpipeLoopIterations && !budget.overBudget) {
      const SourceLine where = source_.map(loop.getLoc().line);
      budget.overBudget = Diagnostic{where.file, where.line, loop.getLoc().column, Severity::Warning,
                                     "with this loop the shader runs " + std::to_string(budget.iterations) +
                                         " loop iterations or more per pixel or vertex; Mesa's llvmpipe, which draws here, stops a shader after " +
                                         std::to_string(kLlvmpipeLoopIterations) +
                                         ", so phongcheck cannot draw it as a browser would; fewer iterations let it be checked",
                                     "phongcheck"};
    }
    multipliers_.push_back(here);
  }
  void leaveLoop() override { multipliers_.pop_back(); }

  const PreparedSource& source_;
  std::vector<long long> multipliers_;
};

}  // namespace

std::vector<Diagnostic> indicesPastTheEnd(const glslang::TIntermediate& intermediate, const PreparedSource& source) {
  PastTheEnd check(source);
  if (auto* root = intermediate.getTreeRoot()) root->traverse(&check);
  return check.found;
}

LoopBudget countLoopIterations(const glslang::TIntermediate& intermediate, const PreparedSource& source) {
  Iterations count(source);
  if (auto* root = intermediate.getTreeRoot()) root->traverse(&count);
  return count.budget;
}

}  // namespace phongcheck::glslang_detail
