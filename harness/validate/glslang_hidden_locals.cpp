#include "harness/validate/glslang_hidden_locals.h"

#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include <fmt/format.h>

#include <map>
#include <set>
#include <string>

namespace phongcheck::glslang_detail {
namespace {

struct Place {
  int line = 0, column = 0;
  auto operator<=>(const Place&) const = default;
};

// One variable as a function sees it: where it is first named (its
// declaration, for a local or a parameter), and where it is last read
// (nowhere: {0, 0}).
struct Variable {
  std::string name;
  bool local = false;      // declared in a block of this function (not a parameter, not a global)
  bool parameter = false;  // one of this function's parameters
  Place first{INT32_MAX, INT32_MAX}, lastRead{0, 0};
  [[nodiscard]] bool read() const { return lastRead.line > 0; }
};

// Every symbol of every function, by function and symbol id; a symbol that
// only receives an assignment (`x = …`, `x.y = …`, `x[i] = …`) is written,
// not read.
class Uses : public glslang::TIntermTraverser {
 public:
  std::map<const glslang::TIntermAggregate*, std::map<long long, Variable>> byFunction;

  bool visitAggregate(glslang::TVisit visit, glslang::TIntermAggregate* node) override {
    if (node->getOp() == glslang::EOpFunction) function_ = visit == glslang::EvPreVisit ? node : nullptr;
    return true;
  }

  bool visitBinary(glslang::TVisit visit, glslang::TIntermBinary* node) override {
    if (visit != glslang::EvPreVisit || node->getOp() != glslang::EOpAssign) return true;
    TIntermNode* target = node->getLeft();
    while (auto* part = target->getAsBinaryNode()) {
      const auto op = part->getOp();
      if (op != glslang::EOpIndexDirect && op != glslang::EOpIndexIndirect && op != glslang::EOpIndexDirectStruct &&
          op != glslang::EOpVectorSwizzle)
        break;
      target = part->getLeft();
    }
    if (auto* symbol = target->getAsSymbolNode()) written_.insert(symbol);
    return true;
  }

  void visitSymbol(glslang::TIntermSymbol* node) override {
    if (!function_) return;
    Variable& v = byFunction[function_][node->getId()];
    v.name = node->getName().c_str();
    const auto storage = node->getQualifier().storage;
    v.local = storage == glslang::EvqTemporary;
    v.parameter = storage == glslang::EvqIn || storage == glslang::EvqOut || storage == glslang::EvqInOut ||
                  storage == glslang::EvqConstReadOnly;
    const Place at{node->getLoc().line, node->getLoc().column};
    v.first = std::min(v.first, at);
    if (!written_.count(node)) v.lastRead = std::max(v.lastRead, at);
  }

 private:
  const glslang::TIntermAggregate* function_ = nullptr;
  std::set<const glslang::TIntermSymbol*> written_;
};

}  // namespace

std::vector<GlslHiddenLocal> findHiddenLocals(const glslang::TIntermediate& intermediate) {
  std::vector<GlslHiddenLocal> out;
  Uses uses;
  if (auto* root = intermediate.getTreeRoot()) root->traverse(&uses);
  for (const auto& [function, variables] : uses.byFunction) {
    for (const auto& [innerId, inner] : variables) {
      if (!inner.local || inner.read() || inner.name.empty()) continue;
      // The outer one: a local or parameter declared before the inner and
      // read after it, so the inner one was declared while the outer was
      // still in scope, and the read is what the warning names. Of several, the latest declared. (A global's
      // first place in a function is a use, not its declaration: not said.)
      const Variable* outer = nullptr;
      for (const auto& [id, v] : variables)
        if (id != innerId && (v.local || v.parameter) && v.name == inner.name && v.first < inner.first && inner.first < v.lastRead &&
            (!outer || outer->first < v.first))
          outer = &v;
      if (!outer) continue;
      const std::string mangled = function->getName().c_str();  // "main(", "lamp(vf3;f1;"
      out.push_back({inner.name, mangled.substr(0, mangled.find('(')), inner.first.line, inner.first.column, outer->first.line,
                     outer->lastRead.line});
    }
  }
  return out;
}

std::vector<Diagnostic> hiddenLocalWarnings(const GlslFacts& facts, const PreparedSource& source) {
  std::vector<Diagnostic> out;
  for (const auto& h : facts.hiddenLocals) {
    const SourceLine at = source.map(h.line);
    out.push_back({at.file, at.line, h.column, Severity::Warning,
                   fmt::format("`{0}` declared here hides the `{0}` of line {1}, and nothing reads what this `{0}` is given: "
                               "line {2} reads the other one, which this does not change; to assign that one, leave out the type "
                               "(`{0} = …`)",
                               h.name, source.map(h.outerLine).line, source.map(h.readLine).line),
                   "phongcheck"});
  }
  return out;
}

}  // namespace phongcheck::glslang_detail
