#include "harness/validate/glslang_loop_check.h"

#include "harness/validate/glslang_stage_io.h"

#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include <cmath>
#include <map>

namespace phongcheck::glslang_detail {
namespace {

std::optional<double> constantOf(glslang::TIntermTyped* node) {
  auto* c = node ? node->getAsConstantUnion() : nullptr;
  if (!c || c->getConstArray().size() != 1) return std::nullopt;
  const auto& value = c->getConstArray()[0];
  switch (value.getType()) {
    case glslang::EbtInt: return double(value.getIConst());
    case glslang::EbtFloat: return value.getDConst();
    default: return std::nullopt;
  }
}

long long indexOf(glslang::TIntermTyped* node) {
  auto* symbol = node ? node->getAsSymbolNode() : nullptr;
  return symbol ? symbol->getId() : -1;
}

// `for (i = a; i OP b; i += s)`: how many times the body runs, or nothing
// where any part is not a constant on the loop's index.
std::optional<long long> tripCount(const glslang::TIntermAggregate* wrapper, glslang::TIntermLoop& loop) {
  auto* test = loop.getTest() ? loop.getTest()->getAsBinaryNode() : nullptr;
  if (!test) return std::nullopt;
  const long long index = indexOf(test->getLeft());
  const auto bound = constantOf(test->getRight());
  if (index < 0 || !bound) return std::nullopt;

  std::optional<double> start;
  const auto initialises = [&](TIntermNode* node) {
    auto* assign = node ? node->getAsBinaryNode() : nullptr;
    if (assign && assign->getOp() == glslang::EOpAssign && indexOf(assign->getLeft()) == index) start = constantOf(assign->getRight());
  };
  if (wrapper) {
    TIntermNode* init = wrapper->getSequence()[0];
    if (auto* list = init->getAsAggregate()) for (TIntermNode* each : list->getSequence()) initialises(each);
    else initialises(init);
  }
  if (!start) return std::nullopt;

  std::optional<double> step;
  if (auto* unary = loop.getTerminal() ? loop.getTerminal()->getAsUnaryNode() : nullptr; unary && indexOf(unary->getOperand()) == index) {
    switch (unary->getOp()) {
      case glslang::EOpPostIncrement: case glslang::EOpPreIncrement: step = 1; break;
      case glslang::EOpPostDecrement: case glslang::EOpPreDecrement: step = -1; break;
      default: break;
    }
  } else if (auto* binary = loop.getTerminal() ? loop.getTerminal()->getAsBinaryNode() : nullptr; binary && indexOf(binary->getLeft()) == index) {
    const auto by = constantOf(binary->getRight());
    if (by && binary->getOp() == glslang::EOpAddAssign) step = *by;
    if (by && binary->getOp() == glslang::EOpSubAssign) step = -*by;
  }
  if (!step || *step == 0) return std::nullopt;

  const double span = (*bound - *start) / *step;  // steps from the start to the bound
  double count = 0;
  switch (test->getOp()) {
    case glslang::EOpLessThan: case glslang::EOpGreaterThan: count = std::ceil(span); break;
    case glslang::EOpLessThanEqual: case glslang::EOpGreaterThanEqual: count = std::floor(span) + 1; break;
    case glslang::EOpNotEqual: count = span == std::floor(span) ? span : -1; break;
    default: return std::nullopt;
  }
  if (count < 0) return std::nullopt;  // never ends, or never starts: nothing to count
  return (long long)std::min(count, 1e15);
}

class Iterations : public glslang::TIntermTraverser {
 public:
  explicit Iterations(const PreparedSource& source) : TIntermTraverser(true, false, true), source_(source) {}
  LoopBudget budget;

  bool visitAggregate(glslang::TVisit visit, glslang::TIntermAggregate* node) override {
    // glslang puts a for loop and its initialiser in a sequence of their own.
    if (const auto* loop = visit == glslang::EvPreVisit ? forLoopIn(*node) : nullptr) wrappers_[loop] = node;
    return true;
  }

  bool visitLoop(glslang::TVisit visit, glslang::TIntermLoop* loop) override {
    if (visit == glslang::EvPostVisit) {
      multipliers_.pop_back();
      return true;
    }
    const auto wrapper = wrappers_.find(loop);
    const long long count = tripCount(wrapper == wrappers_.end() ? nullptr : wrapper->second, *loop).value_or(1);
    const long long around = multipliers_.empty() ? 1 : multipliers_.back();
    const long long here = (long long)std::min(1e15, double(around) * double(count));
    budget.iterations = (long long)std::min(1e15, double(budget.iterations) + double(here));
    if (budget.iterations > kLlvmpipeLoopIterations && !budget.overBudget) {
      const SourceLine where = source_.map(loop->getLoc().line);
      budget.overBudget = Diagnostic{where.file, where.line, loop->getLoc().column, Severity::Warning,
                                     "with this loop the shader runs " + std::to_string(budget.iterations) +
                                         " loop iterations or more per pixel or vertex; Mesa's llvmpipe, which draws here, stops a shader after " +
                                         std::to_string(kLlvmpipeLoopIterations) +
                                         ", so phongcheck cannot draw it as a browser would; fewer iterations let it be checked",
                                     "phongcheck"};
    }
    multipliers_.push_back(here);
    return true;
  }

 private:
  const PreparedSource& source_;
  std::map<const glslang::TIntermLoop*, const glslang::TIntermAggregate*> wrappers_;
  std::vector<long long> multipliers_;
};

}  // namespace

LoopBudget countLoopIterations(const glslang::TIntermediate& intermediate, const PreparedSource& source) {
  Iterations count(source);
  if (auto* root = intermediate.getTreeRoot()) root->traverse(&count);
  return count.budget;
}

}  // namespace phongcheck::glslang_detail
