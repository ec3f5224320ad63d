#include "harness/validate/glslang_unset_locals.h"

#include "harness/validate/glslang_for_loops.h"
#include "harness/validate/glslang_stage_io.h"

#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include <fmt/format.h>

#include <set>
#include <string>

namespace phongcheck::glslang_detail {
namespace {

// The GLSL name of a plain type (float, vec3, ivec2, bool, mat4, a struct),
// or "" for arrays and what has no value to write as an example.
std::string typeText(const glslang::TType& type) {
  if (type.isArray()) return "";
  if (type.isStruct()) return type.getTypeName().c_str();
  const int n = type.getVectorSize();
  if (type.isMatrix()) return type.getBasicType() == glslang::EbtFloat && type.getMatrixCols() == type.getMatrixRows()
                                  ? "mat" + std::to_string(type.getMatrixCols()) : "";
  switch (type.getBasicType()) {
    case glslang::EbtFloat: return n > 1 ? "vec" + std::to_string(n) : "float";
    case glslang::EbtInt: return n > 1 ? "ivec" + std::to_string(n) : "int";
    case glslang::EbtBool: return n > 1 ? "bvec" + std::to_string(n) : "bool";
    default: return "";
  }
}

// Visits each function's code in the order it runs on the first pass
// through (an assignment's value before its target), noting each local's
// first appearance: whether it surely runs, and if so whether it is a read.
class FirstAppearances : public ForLoops {
 public:
  LocalAppearances found;

  bool visitAggregate(glslang::TVisit visit, glslang::TIntermAggregate* node) override {
    if (node->getOp() == glslang::EOpFunction) {
      function_ = visit == glslang::EvPreVisit ? node->getName().c_str() : "";
      seen_.clear();
      maybeNotRun_ = 0;
      left_ = false;
    }
    // A user function's argument may be an `out` parameter: its first
    // appearance there is taken as a write.
    if (visit == glslang::EvPreVisit && node->getOp() == glslang::EOpFunctionCall)
      for (TIntermNode* argument : node->getSequence())
        if (const auto* symbol = baseSymbol(argument)) written_.insert(symbol);
    return ForLoops::visitAggregate(visit, node);
  }

  bool visitBinary(glslang::TVisit visit, glslang::TIntermBinary* node) override {
    if (visit != glslang::EvPreVisit) return true;
    const auto op = node->getOp();
    if (op == glslang::EOpAssign) {
      // The value is computed before it is stored: `s = s + x` reads s first.
      node->getRight()->traverse(this);
      if (const auto* target = baseSymbol(node->getLeft())) written_.insert(target);
      node->getLeft()->traverse(this);
      return false;
    }
    if (op == glslang::EOpLogicalAnd || op == glslang::EOpLogicalOr) {
      node->getLeft()->traverse(this);
      ++maybeNotRun_;  // the right side runs only for some values of the left
      node->getRight()->traverse(this);
      --maybeNotRun_;
      return false;
    }
    return true;
  }

  bool visitSelection(glslang::TVisit visit, glslang::TIntermSelection* node) override {
    if (visit != glslang::EvPreVisit) return true;
    if (auto* condition = node->getCondition()) condition->traverse(this);
    ++maybeNotRun_;
    if (auto* yes = node->getTrueBlock()) yes->traverse(this);
    if (auto* no = node->getFalseBlock()) no->traverse(this);
    --maybeNotRun_;
    return false;
  }

  bool visitBranch(glslang::TVisit visit, glslang::TIntermBranch* node) override {
    // What comes after a break, continue, return or discard may not run
    // (nor, in a loop, before a write that a later pass made).
    if (visit == glslang::EvPreVisit && node->getExpression()) node->getExpression()->traverse(this);
    left_ = true;
    return false;
  }

  void visitSymbol(glslang::TIntermSymbol* node) override {
    if (function_.empty() || node->getQualifier().storage != glslang::EvqTemporary) return;
    const std::string name = node->getName().c_str();
    if (name.empty() || name[0] == '@' || !seen_.insert(node->getId()).second) return;
    if (maybeNotRun_ > 0 || left_) {
      found.conditionalLocals.push_back({name, node->getLoc().line});
      return;
    }
    if (written_.count(node)) return;
    found.unsetReads.push_back(
        {name, function_.substr(0, function_.find('(')), typeText(node->getType()), node->getLoc().line, node->getLoc().column});
  }

 private:
  void enterLoop(glslang::TIntermLoop&, std::optional<LoopRange> range) override {
    const bool runs = range && range->count >= 1;
    runs_.push_back(runs);
    if (!runs) ++maybeNotRun_;
  }
  void leaveLoop() override {
    if (!runs_.back()) --maybeNotRun_;
    runs_.pop_back();
  }

  std::string function_;             // the mangled name ("main(", "lamp(vf3;"); "" outside functions
  std::set<long long> seen_;         // the locals that have appeared in this function
  std::set<const glslang::TIntermSymbol*> written_;  // appearances that are written, not read
  int maybeNotRun_ = 0;              // conditions and loops around that may skip this code
  bool left_ = false;                // a branch has been passed in this function
  std::vector<bool> runs_;           // per loop around: whether its body surely runs
};

std::string zeroOf(const std::string& type) {
  if (type == "float") return "0.0";
  if (type == "int") return "0";
  if (type == "bool") return "false";
  if (type.starts_with("vec") || type.starts_with("mat")) return type + "(0.0)";
  if (type.starts_with("ivec")) return type + "(0)";
  if (type.starts_with("bvec")) return type + "(false)";
  return "";
}

}  // namespace

LocalAppearances findLocalAppearances(const glslang::TIntermediate& intermediate) {
  FirstAppearances walk;
  if (auto* root = intermediate.getTreeRoot()) root->traverse(&walk);
  return walk.found;
}

std::vector<Diagnostic> unsetReadWarnings(const GlslFacts& facts, const PreparedSource& source) {
  std::vector<Diagnostic> out;
  for (const auto& u : facts.unsetReads) {
    const SourceLine at = source.map(u.line);
    const std::string zero = zeroOf(u.type);
    out.push_back({at.file, at.line, u.column, Severity::Warning,
                   fmt::format("`{0}` is read here before anything is written to it: GLSL ES leaves a local's value undefined "
                               "until it is given one, and a compiler may make anything of what it meets; give it a value where "
                               "it is declared{1}",
                               u.name, zero.empty() ? "" : fmt::format(" (`{} {} = {};`)", u.type, u.name, zero)),
                   "phongcheck"});
  }
  return out;
}

}  // namespace phongcheck::glslang_detail
