#include "harness/validate/glslang_global_init.h"

#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

namespace phongcheck::glslang_detail {

std::vector<Diagnostic> checkGlobalInitialisers(const glslang::TIntermediate& intermediate, const PreparedSource& source) {
  std::vector<Diagnostic> out;
  auto* root = intermediate.getTreeRoot() ? intermediate.getTreeRoot()->getAsAggregate() : nullptr;
  if (!root) return out;
  // Initialised globals sit in the root sequence, beside the functions; a
  // constant one is folded to a constant there.
  const auto flag = [&](TIntermNode* node) {
    auto* assign = node ? node->getAsBinaryNode() : nullptr;
    if (!assign || assign->getOp() != glslang::EOpAssign || assign->getRight()->getAsConstantUnion()) return;
    const SourceLine where = source.map(assign->getLoc().line);
    const auto* symbol = assign->getLeft()->getAsSymbolNode();
    out.push_back({where.file, where.line, assign->getLoc().column, Severity::Warning,
                   "global '" + std::string(symbol ? symbol->getName().c_str() : "") +
                       "' is initialised from a uniform or another variable; GLSL ES wants a constant expression here, and the "
                       "browser allows it only for old pages, with a warning; assign it at the start of main() instead",
                   "phongcheck"});
  };
  for (TIntermNode* child : root->getSequence()) {
    if (auto* list = child->getAsAggregate(); list && list->getOp() == glslang::EOpSequence)
      for (TIntermNode* each : list->getSequence()) flag(each);  // `float a = u, b = u;`
    else
      flag(child);
  }
  return out;
}

}  // namespace phongcheck::glslang_detail
