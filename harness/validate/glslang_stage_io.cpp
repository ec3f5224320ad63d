#include "harness/validate/glslang_stage_io.h"

#include "harness/validate/info_log.h"

#include <algorithm>

#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

namespace phongcheck::glslang_detail {

std::string typeName(const glslang::TType& type) {
  std::string name;
  if (type.isStruct()) {
    name = type.getTypeName().c_str();
  } else if (type.isMatrix()) {
    name = "mat" + std::to_string(type.getMatrixCols());
    if (type.getMatrixCols() != type.getMatrixRows()) name += "x" + std::to_string(type.getMatrixRows());
  } else {
    const char* prefix = "";
    switch (type.getBasicType()) {
      case glslang::EbtInt: prefix = "i"; break;
      case glslang::EbtUint: prefix = "u"; break;
      case glslang::EbtBool: prefix = "b"; break;
      default: break;
    }
    if (type.getVectorSize() > 1) name = std::string(prefix) + "vec" + std::to_string(type.getVectorSize());
    else name = type.getBasicTypeString().c_str();
  }
  if (type.isArray() && type.getArraySizes()->getNumDims() > 0) name += "[" + std::to_string(type.getOuterArraySize()) + "]";
  return name;
}

std::string precisionName(const glslang::TType& type) {
  switch (type.getQualifier().precision) {
    case glslang::EpqLow: return "lowp";
    case glslang::EpqMedium: return "mediump";
    case glslang::EpqHigh: return "highp";
    default: return "";
  }
}

bool isAssignment(glslang::TOperator op) { return op >= glslang::EOpAssign && op <= glslang::EOpRightShiftAssign; }

// The variable an l-value expression ends in: v, v.xy, v[i], s.member …
const glslang::TIntermSymbol* baseSymbol(const TIntermNode* node) {
  while (node != nullptr) {
    if (const auto* symbol = const_cast<TIntermNode*>(node)->getAsSymbolNode()) return symbol;
    const auto* binary = const_cast<TIntermNode*>(node)->getAsBinaryNode();
    if (binary == nullptr) return nullptr;
    switch (binary->getOp()) {
      case glslang::EOpIndexDirect: case glslang::EOpIndexIndirect:
      case glslang::EOpIndexDirectStruct: case glslang::EOpVectorSwizzle:
        node = binary->getLeft();
        break;
      default: return nullptr;
    }
  }
  return nullptr;
}

namespace {

int elementsOf(const glslang::TType& type) {
  return type.isArray() && type.getArraySizes()->getNumDims() > 0 ? std::max(1, type.getOuterArraySize()) : 1;
}

int vectorsOf(const glslang::TType& type) {
  int each = 1;
  if (type.isStruct()) {
    each = 0;
    for (const auto& member : *type.getStruct()) each += vectorsOf(*member.type);
  } else if (type.getBasicType() == glslang::EbtSampler) {
    each = 0;
  } else if (type.isMatrix()) {
    each = type.getMatrixCols();
  }
  return elementsOf(type) * each;
}

class IoCollector : public glslang::TIntermTraverser {
 public:
  IoCollector(StageIo& io, glslang::TStorageQualifier varyingStorage, bool invariantAll)
      : io_(io), varyingStorage_(varyingStorage), invariantAll_(invariantAll) {}

  void visitSymbol(glslang::TIntermSymbol* symbol) override {
    if (auto* v = find(*symbol)) v->read = true;
  }
  bool visitBinary(glslang::TVisit, glslang::TIntermBinary* node) override {
    if (isAssignment(node->getOp())) markWritten(node->getLeft());
    return true;
  }
  bool visitUnary(glslang::TVisit, glslang::TIntermUnary* node) override {
    switch (node->getOp()) {
      case glslang::EOpPostIncrement: case glslang::EOpPostDecrement:
      case glslang::EOpPreIncrement: case glslang::EOpPreDecrement:
        markWritten(node->getOperand());
        break;
      default: break;
    }
    return true;
  }
  bool visitAggregate(glslang::TVisit, glslang::TIntermAggregate* node) override {
    if (node->getOp() == glslang::EOpLinkerObjects) {
      for (TIntermNode* child : node->getSequence()) declare(child->getAsSymbolNode());
      return false;  // declarations, not uses
    }
    if (node->getOp() == glslang::EOpFunctionCall) {
      // An argument may be an out parameter: count it as written (never a false "never written").
      for (TIntermNode* child : node->getSequence()) markWritten(child);
    }
    return true;
  }

 private:
  StageVariable* find(const glslang::TIntermSymbol& symbol) {
    auto& table = tableFor(symbol.getQualifier().storage);
    if (&table == &none_) return nullptr;
    auto it = table.find(symbol.getName().c_str());
    return it == table.end() ? nullptr : &it->second;
  }
  std::map<std::string, StageVariable>& tableFor(glslang::TStorageQualifier storage) {
    if (storage == varyingStorage_) return io_.varyings;
    return storage == glslang::EvqUniform ? io_.uniforms : none_;
  }
  void declare(const glslang::TIntermSymbol* symbol) {
    if (symbol == nullptr || symbol->getName().compare(0, 3, "gl_") == 0) return;
    auto& table = tableFor(symbol->getQualifier().storage);
    if (&table == &none_) return;
    StageVariable& v = table[symbol->getName().c_str()];
    const glslang::TType& type = symbol->getType();
    v.type = typeName(type);
    v.precision = precisionName(type);
    v.invariant = type.getQualifier().invariant || (varyingStorage_ == glslang::EvqVaryingOut && invariantAll_);
    v.columns = type.isMatrix() ? type.getMatrixRows() : type.getVectorSize();
    v.vectors = vectorsOf(type);
    v.rows = (type.isMatrix() ? type.getMatrixCols() : 1) * elementsOf(type);
  }
  void markWritten(const TIntermNode* node) {
    if (const auto* symbol = baseSymbol(node)) {
      if (auto* v = find(*symbol)) v->written = true;
      const auto storage = symbol->getQualifier().storage;
      if (varyingStorage_ == glslang::EvqVaryingIn &&
          (storage == glslang::EvqFragColor || storage == glslang::EvqVaryingOut ||
           symbol->getQualifier().builtIn == glslang::EbvFragColor || symbol->getQualifier().builtIn == glslang::EbvFragData))
        io_.writesColour = true;
    }
  }

  StageIo& io_;
  glslang::TStorageQualifier varyingStorage_;  // out in a vertex shader, in in a fragment shader
  bool invariantAll_;                          // #pragma STDGL invariant(all): every output invariant
  std::map<std::string, StageVariable> none_;
};

}  // namespace

Diagnostic atDeclaration(const PreparedSource& source, const std::string& name, std::string message) {
  const int line = name.empty() ? 0 : declarationLine(source, name);
  const std::string file = source.origin.empty() ? std::string() : source.origin.front().file;
  return {file, line, line > 0 ? columnOf(source.userLine(line), name) : 0, Severity::Error, std::move(message), "phongcheck"};
}

const glslang::TIntermLoop* forLoopIn(const glslang::TIntermAggregate& sequence) {
  const auto& children = sequence.getSequence();
  if (sequence.getOp() != glslang::EOpSequence || children.size() != 2 || children[0]->getAsLoopNode()) return nullptr;
  const auto* loop = children[1]->getAsLoopNode();
  return loop && loop->testFirst() ? loop : nullptr;
}

StageIo collectStageIo(const glslang::TIntermediate& intermediate, bool invariantAll) {
  StageIo io;
  const bool vertex = intermediate.getStage() == EShLangVertex;
  IoCollector collector(io, vertex ? glslang::EvqVaryingOut : glslang::EvqVaryingIn, invariantAll || intermediate.isInvariantAll());
  // Declarations first (the linker-objects node is last in the tree), then uses.
  if (auto* root = intermediate.getTreeRoot()) {
    if (auto* sequence = root->getAsAggregate()) {
      for (TIntermNode* child : sequence->getSequence()) {
        if (auto* agg = child->getAsAggregate(); agg && agg->getOp() == glslang::EOpLinkerObjects) agg->traverse(&collector);
      }
    }
    root->traverse(&collector);
  }
  return io;
}

void forgetUnusedMismatchedUniforms(glslang::TIntermediate& self, const StageIo& selfIo, const StageIo& otherIo) {
  auto* root = self.getTreeRoot() ? self.getTreeRoot()->getAsAggregate() : nullptr;
  if (!root) return;
  const auto forgotten = [&](TIntermNode* node) {
    const auto* symbol = node->getAsSymbolNode();
    if (!symbol || symbol->getQualifier().storage != glslang::EvqUniform) return false;
    const auto mine = selfIo.uniforms.find(symbol->getName().c_str());
    const auto theirs = otherIo.uniforms.find(symbol->getName().c_str());
    return mine != selfIo.uniforms.end() && !mine->second.read && theirs != otherIo.uniforms.end() &&
           theirs->second.precision != mine->second.precision;
  };
  for (TIntermNode* child : root->getSequence())
    if (auto* objects = child->getAsAggregate(); objects && objects->getOp() == glslang::EOpLinkerObjects)
      std::erase_if(objects->getSequence(), forgotten);
}

InterfaceCheck checkInterface(const StageIo& vertex, const StageIo& fragment, const PreparedSource& vertexSource,
                              const PreparedSource& fragmentSource) {
  InterfaceCheck check;
  std::vector<Diagnostic>& out = check.diagnostics;
  for (const auto& [name, in] : fragment.varyings) {
    if (!in.read) continue;
    const auto out_ = vertex.varyings.find(name);
    if (out_ == vertex.varyings.end()) {
      out.push_back(atDeclaration(fragmentSource, name,
                       "the fragment shader reads varying '" + name +
                           "', which the vertex shader never declares; declare it there and write it (WebGL will not link this)"));
    } else if (out_->second.type != in.type) {
      out.push_back(atDeclaration(fragmentSource, name,
                       "varying '" + name + "' is " + in.type + " here but " + out_->second.type +
                           " in the vertex shader; both stages must declare the same type"));
    } else if (out_->second.invariant != in.invariant) {
      out.push_back(atDeclaration(fragmentSource, name,
                       "varying '" + name + "' is " + (in.invariant ? "invariant here but not" : "not invariant here but invariant") +
                           " in the vertex shader (where #pragma STDGL invariant(all) counts too)"
                           "; WebGL links a varying only if both stages agree (declare it `invariant varying` in both, or in neither)"));
    } else if (!out_->second.written) {
      Diagnostic d = atDeclaration(vertexSource, name,
                        "varying '" + name +
                            "' is read by the fragment shader but the vertex shader never writes it, so its value is undefined; assign it in main()");
      d.severity = Severity::Warning;  // WebGL links it
      out.push_back(std::move(d));
      check.unwrittenVaryings.push_back(name);
    }
  }
  for (const auto& [name, fu] : fragment.uniforms) {
    const auto vu = vertex.uniforms.find(name);
    if (vu == vertex.uniforms.end()) continue;
    if (vu->second.type != fu.type) {
      out.push_back(atDeclaration(fragmentSource, name,
                       "uniform '" + name + "' is " + fu.type + " here but " + vu->second.type +
                           " in the vertex shader; a uniform shared by both stages needs one type"));
    } else if (vu->second.precision != fu.precision && fu.type.find("sampler") == std::string::npos && vu->second.read && fu.read) {
      // Precision the browser compares only where both stages use the uniform; types always.
      out.push_back(atDeclaration(fragmentSource, name,
                       "uniform '" + name + "' is " + (fu.precision.empty() ? "without precision" : fu.precision) +
                           " here but " + vu->second.precision +
                           " in the vertex shader; WebGL refuses to link uniforms whose precisions differ (declare it highp in both)"));
    }
  }
  return check;
}

}  // namespace phongcheck::glslang_detail
