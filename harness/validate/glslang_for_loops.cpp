#include "harness/validate/glslang_for_loops.h"

#include "harness/validate/glslang_stage_io.h"

#include <glslang/MachineIndependent/localintermediate.h>

#include <algorithm>
#include <cmath>

namespace phongcheck::glslang_detail {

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

long long symbolIdOf(glslang::TIntermTyped* node) {
  auto* symbol = node ? node->getAsSymbolNode() : nullptr;
  return symbol ? symbol->getId() : -1;
}

std::optional<LoopRange> rangeOf(const glslang::TIntermAggregate* wrapper, glslang::TIntermLoop& loop) {
  auto* test = loop.getTest() ? loop.getTest()->getAsBinaryNode() : nullptr;
  if (!test) return std::nullopt;
  const long long index = symbolIdOf(test->getLeft());
  const auto bound = constantOf(test->getRight());
  if (index < 0 || !bound) return std::nullopt;

  std::optional<double> start;
  const auto initialises = [&](TIntermNode* node) {
    auto* assign = node ? node->getAsBinaryNode() : nullptr;
    if (assign && assign->getOp() == glslang::EOpAssign && symbolIdOf(assign->getLeft()) == index) start = constantOf(assign->getRight());
  };
  if (wrapper) {
    TIntermNode* init = wrapper->getSequence()[0];
    if (auto* list = init->getAsAggregate()) for (TIntermNode* each : list->getSequence()) initialises(each);
    else initialises(init);
  }
  if (!start) return std::nullopt;

  std::optional<double> step;
  if (auto* unary = loop.getTerminal() ? loop.getTerminal()->getAsUnaryNode() : nullptr; unary && symbolIdOf(unary->getOperand()) == index) {
    switch (unary->getOp()) {
      case glslang::EOpPostIncrement: case glslang::EOpPreIncrement: step = 1; break;
      case glslang::EOpPostDecrement: case glslang::EOpPreDecrement: step = -1; break;
      default: break;
    }
  } else if (auto* binary = loop.getTerminal() ? loop.getTerminal()->getAsBinaryNode() : nullptr; binary && symbolIdOf(binary->getLeft()) == index) {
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
  const long long trips = (long long)std::min(count, 1e15);
  return LoopRange{index, test->getLeft()->getAsSymbolNode()->getName().c_str(), trips, *start, *start + *step * double(std::max(trips - 1, 0LL))};
}

bool ForLoops::visitAggregate(glslang::TVisit visit, glslang::TIntermAggregate* node) {
  if (const auto* loop = visit == glslang::EvPreVisit ? forLoopIn(*node) : nullptr) wrappers_[loop] = node;
  return true;
}

bool ForLoops::visitLoop(glslang::TVisit visit, glslang::TIntermLoop* loop) {
  if (visit == glslang::EvPostVisit) {
    leaveLoop();
    return true;
  }
  const auto wrapper = wrappers_.find(loop);
  enterLoop(*loop, rangeOf(wrapper == wrappers_.end() ? nullptr : wrapper->second, *loop));
  return true;
}

}  // namespace phongcheck::glslang_detail
