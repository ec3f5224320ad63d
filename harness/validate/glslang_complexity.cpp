#include "harness/validate/glslang_complexity.h"

#include "harness/validate/glslang_stage_io.h"

#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include <algorithm>
#include <map>
#include <optional>
#include <string>

namespace phongcheck::glslang_detail {
namespace {

using glslang::TIntermAggregate;

struct Deepest {
  int depth = 0;
  glslang::TSourceLoc loc{};
};

// ANGLE's depth of the tree under `node`, whose parent is at `depth`. The
// walk stops one past the limit: deeper says nothing more.
class TreeDepth {
 public:
  Deepest deepest;

  void walk(::TIntermNode* node, int depth) {
    if (!node || deepest.depth > kAngleMaxTreeDepth) return;
    if (auto* aggregate = node->getAsAggregate()) return walkAggregate(aggregate, depth);
    if (auto* binary = node->getAsBinaryNode()) {
      enter(node, ++depth);
      walk(binary->getLeft(), depth);
      if (binary->getOp() != glslang::EOpVectorSwizzle) walk(binary->getRight(), depth);  // a swizzle's fields are no node in ANGLE
      return;
    }
    if (auto* unary = node->getAsUnaryNode()) {
      enter(node, ++depth);
      return walk(unary->getOperand(), depth);
    }
    if (auto* selection = node->getAsSelectionNode()) {
      enter(node, ++depth);
      walk(selection->getCondition(), depth);
      const bool statement = selection->getBasicType() == glslang::EbtVoid;  // an if; else a ?: expression
      for (::TIntermNode* branch : {selection->getTrueBlock(), selection->getFalseBlock()}) walkGuarded(branch, depth, statement);
      return;
    }
    if (auto* loop = node->getAsLoopNode()) {
      enter(node, ++depth);
      walk(loop->getTest(), depth);
      walk(loop->getTerminal(), depth);
      return walkGuarded(loop->getBody(), depth, true);
    }
    if (auto* branch = node->getAsBranchNode(); branch && branch->getExpression()) {
      enter(node, ++depth);
      return walk(branch->getExpression(), depth);
    }
    if (auto* switchNode = node->getAsSwitchNode()) {
      enter(node, ++depth);
      walk(switchNode->getCondition(), depth);
      return walk(switchNode->getBody(), depth);
    }
    // Symbols and constants have no children: they add nothing.
  }

 private:
  void enter(::TIntermNode* node, int depth) {
    if (depth > deepest.depth) deepest = {depth, node->getLoc()};
  }

  // ANGLE puts every if's and loop's body in a block, braces or not.
  void walkGuarded(::TIntermNode* body, int depth, bool block) {
    if (!body) return;
    const auto* aggregate = body->getAsAggregate();
    const bool isBlock = aggregate && aggregate->getOp() == glslang::EOpSequence;
    if (block && !isBlock) {
      enter(body, ++depth);
    }
    walk(body, depth);
  }

  void walkAggregate(TIntermAggregate* aggregate, int depth) {
    switch (aggregate->getOp()) {
      case glslang::EOpLinkerObjects:
      case glslang::EOpParameters:
        return;  // no node of ANGLE's
      case glslang::EOpSequence:
        // glslang wraps a for loop and its initialiser in a sequence of their own; ANGLE's loop holds both.
        if (!forLoopIn(*aggregate)) enter(aggregate, ++depth);
        break;
      default:
        enter(aggregate, ++depth);  // a function, a call, a constructor, a built-in of several arguments
    }
    for (::TIntermNode* child : aggregate->getSequence()) walk(child, depth);
  }

};

// The longest chain of calls from each function, in functions (itself included).
class CallChains {
 public:
  explicit CallChains(::TIntermNode* root) {
    auto* top = root ? root->getAsAggregate() : nullptr;
    if (!top) return;
    for (::TIntermNode* child : top->getSequence()) {
      auto* function = child->getAsAggregate();
      if (!function || function->getOp() != glslang::EOpFunction) continue;
      Function& f = functions_[function->getName().c_str()];
      f.loc = function->getLoc();
      f.name = function->getName().c_str();
      collectCalls(function, f.callees);
    }
  }

  // The first function (in source order) whose chain passes the limit, and its name.
  std::optional<std::pair<const glslang::TSourceLoc*, std::string>> tooDeep() {
    const Function* first = nullptr;
    for (auto& [mangled, f] : functions_)
      if (chain(mangled) > kAngleMaxCallStackDepth && (!first || f.loc.line < first->loc.line)) first = &f;
    if (!first) return std::nullopt;
    return std::pair{&first->loc, first->name.substr(0, first->name.find('('))};
  }

 private:
  struct Function {
    std::string name;
    glslang::TSourceLoc loc{};
    std::vector<std::string> callees;
    int chain = 0;          // 0: not measured yet
    bool measuring = false;  // recursion is an error of its own
  };
  std::map<std::string, Function> functions_;

  static void collectCalls(::TIntermNode* node, std::vector<std::string>& out) {
    struct Calls : glslang::TIntermTraverser {
      std::vector<std::string>& out;
      explicit Calls(std::vector<std::string>& o) : out(o) {}
      bool visitAggregate(glslang::TVisit, TIntermAggregate* a) override {
        if (a->getOp() == glslang::EOpFunctionCall && a->isUserDefined()) out.push_back(a->getName().c_str());
        return true;
      }
    } calls(out);
    node->traverse(&calls);
  }

  // Depth-first, each function measured once.
  int chain(const std::string& mangled) {
    auto it = functions_.find(mangled);
    if (it == functions_.end()) return 0;
    Function& f = it->second;
    if (f.chain || f.measuring) return f.chain;
    f.measuring = true;
    int longest = 0;
    for (const auto& callee : f.callees) longest = std::max(longest, chain(callee));
    f.measuring = false;
    return f.chain = longest + 1;
  }
};

}  // namespace

std::vector<Diagnostic> checkComplexity(const glslang::TIntermediate& intermediate, const PreparedSource& source) {
  std::vector<Diagnostic> out;
  ::TIntermNode* root = intermediate.getTreeRoot();
  TreeDepth depth;
  depth.walk(root, 0);
  if (depth.deepest.depth > kAngleMaxTreeDepth) {
    const SourceLine where = source.map(depth.deepest.loc.line);
    out.push_back({where.file, where.line, depth.deepest.loc.column, Severity::Error,
                   "this shader nests too deep for WebGL: here it is more than " + std::to_string(kAngleMaxTreeDepth) +
                       " levels down (blocks, ifs and loops, each operator and call), where the browser stops with \"Expression too "
                       "complex\"; split the expression into variables or flatten the nesting",
                   "phongcheck"});
  }
  CallChains calls(root);
  if (auto deep = calls.tooDeep()) {
    const SourceLine where = source.map(deep->first->line);
    out.push_back({where.file, where.line, deep->first->column, Severity::Error,
                   deep->second + " starts a chain of more than " + std::to_string(kAngleMaxCallStackDepth) +
                       " nested function calls; the browser refuses a call stack that deep (\"Call stack too deep\"); call fewer "
                       "functions inside one another",
                   "phongcheck"});
  }
  return out;
}

}  // namespace phongcheck::glslang_detail
