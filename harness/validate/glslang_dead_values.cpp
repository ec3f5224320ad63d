#include "harness/validate/glslang_dead_values.h"

#include "harness/validate/glslang_stage_io.h"

#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include <vector>

namespace phongcheck::glslang_detail {
namespace {

// What one value reads: its symbols, the watched operations in it, and
// whether it calls one of the program's functions.
struct ValueParts : glslang::TIntermTraverser {
  std::set<long long> reads;
  std::vector<const TIntermNode*> operations;
  bool callsAFunction = false;
  void visitSymbol(glslang::TIntermSymbol* s) override { reads.insert(s->getId()); }
  bool visitAggregate(glslang::TVisit, glslang::TIntermAggregate* node) override {
    if (node->getOp() == glslang::EOpFunctionCall) callsAFunction = true;
    if (node->getOp() == glslang::EOpPow) operations.push_back(node);
    return true;
  }
  bool visitUnary(glslang::TVisit, glslang::TIntermUnary* node) override {
    switch (node->getOp()) {
      case glslang::EOpNormalize: case glslang::EOpSqrt: case glslang::EOpInverseSqrt: case glslang::EOpLog: case glslang::EOpLog2:
        operations.push_back(node);
        break;
      default: break;
    }
    return true;
  }
  bool visitBinary(glslang::TVisit, glslang::TIntermBinary* node) override {
    if (node->getOp() == glslang::EOpDiv || node->getOp() == glslang::EOpDivAssign) operations.push_back(node);
    return true;
  }
};

// A local given a value: it is live when something live reads it.
struct LocalValue {
  long long target = -1;
  std::string name;
  int line = 0;
  ValueParts parts;
};

class Flow : public glslang::TIntermTraverser {
 public:
  std::vector<LocalValue> values;
  std::set<long long> live;  // symbols read by live code

  bool visitBinary(glslang::TVisit visit, glslang::TIntermBinary* node) override {
    if (visit != glslang::EvPreVisit || !isAssignment(node->getOp())) return true;
    const auto* target = baseSymbol(node->getLeft());
    if (!target || target->getQualifier().storage != glslang::EvqTemporary) return true;  // an output, varying, global…: all of it is live
    LocalValue value{target->getId(), target->getName().c_str(), node->getLoc().line, {}};
    node->getRight()->traverse(&value.parts);
    if (node->getOp() != glslang::EOpAssign) value.parts.reads.insert(target->getId());  // x += …: x is read too
    if (node->getOp() == glslang::EOpDivAssign) value.parts.operations.push_back(node);
    // The target's indices decide where the value goes: read by live code.
    ValueParts place;
    node->getLeft()->traverse(&place);
    for (const long long id : place.reads)
      if (id != target->getId()) live.insert(id);
    values.push_back(std::move(value));
    return false;
  }

  void visitSymbol(glslang::TIntermSymbol* s) override { live.insert(s->getId()); }
};

}  // namespace

DeadValues findDeadValues(const glslang::TIntermediate& intermediate) {
  Flow flow;
  if (auto* root = intermediate.getTreeRoot()) root->traverse(&flow);
  // What live code reads makes the values given to it live, and so on.
  std::vector<bool> liveValue(flow.values.size(), false);
  for (bool grew = true; grew;) {
    grew = false;
    for (std::size_t i = 0; i < flow.values.size(); ++i) {
      const LocalValue& v = flow.values[i];
      if (liveValue[i] || !(v.parts.callsAFunction || flow.live.count(v.target))) continue;
      liveValue[i] = grew = true;
      flow.live.insert(v.parts.reads.begin(), v.parts.reads.end());
    }
  }
  DeadValues dead;
  for (std::size_t i = 0; i < flow.values.size(); ++i) {
    if (liveValue[i]) continue;
    const LocalValue& v = flow.values[i];
    dead.operations.insert(v.parts.operations.begin(), v.parts.operations.end());
    dead.locals.push_back({v.name, v.line});
  }
  return dead;
}

}  // namespace phongcheck::glslang_detail
