#include "harness/validate/glslang_facts.h"

#include "harness/validate/glsl_text.h"
#include "harness/validate/glslang_dead_values.h"
#include "harness/validate/glslang_hidden_locals.h"
#include "harness/validate/glslang_unset_locals.h"
#include "harness/validate/glslang_stage_io.h"

#include <glslang/MachineIndependent/localintermediate.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>

namespace phongcheck::glslang_detail {
namespace {

namespace text = glsl_text;

std::string assignmentName(glslang::TOperator op) {
  switch (op) {
    case glslang::EOpAssign: return "=";
    case glslang::EOpAddAssign: return "+=";
    case glslang::EOpSubAssign: return "-=";
    case glslang::EOpMulAssign: case glslang::EOpVectorTimesMatrixAssign: case glslang::EOpVectorTimesScalarAssign:
    case glslang::EOpMatrixTimesScalarAssign: case glslang::EOpMatrixTimesMatrixAssign: return "*=";
    case glslang::EOpDivAssign: return "/=";
    case glslang::EOpModAssign: return "%=";
    default: return "op=";
  }
}

const char* hidingName(glslang::TOperator op) {
  switch (op) {
    case glslang::EOpMax: return "max";
    case glslang::EOpMin: return "min";
    case glslang::EOpClamp: return "clamp";
    case glslang::EOpMix: return "mix";
    case glslang::EOpStep: return "step";
    case glslang::EOpSmoothStep: return "smoothstep";
    default: return nullptr;
  }
}

// Operations a NaN passes through unchanged on its way to a hiding built-in.
bool carriesValue(const TIntermNode* node) {
  auto* n = const_cast<TIntermNode*>(node);
  if (const auto* b = n->getAsBinaryNode()) {
    switch (b->getOp()) {
      case glslang::EOpAdd: case glslang::EOpSub: case glslang::EOpMul: case glslang::EOpDiv:
      case glslang::EOpVectorTimesScalar: case glslang::EOpVectorTimesMatrix: case glslang::EOpMatrixTimesVector:
      case glslang::EOpVectorSwizzle: case glslang::EOpIndexDirect: case glslang::EOpIndexIndirect: return true;
      default: return false;
    }
  }
  if (const auto* u = n->getAsUnaryNode()) return u->getOp() == glslang::EOpNegative || u->getOp() == glslang::EOpConstructFloat;
  if (const auto* a = n->getAsAggregate()) return a->getOp() > glslang::EOpConstructGuardStart && a->getOp() < glslang::EOpConstructGuardEnd;
  return false;
}

bool floatValued(const glslang::TType& type) {
  return type.getBasicType() == glslang::EbtFloat && !type.isMatrix() && !type.isArray() && !type.isStruct();
}

// A divisor known not to be zero: a constant with no zero component.
bool nonZeroConstant(TIntermNode* node) {
  const auto* c = node->getAsConstantUnion();
  if (c == nullptr) return false;
  const auto& values = c->getConstArray();
  for (int i = 0; i < values.size(); ++i)
    if (values[i].getDConst() == 0.0) return false;
  return true;
}

// The earliest position any node of a subtree records: where an operand's text begins, or after it.
// The earliest and the latest place a subtree's nodes record.
class EarliestLoc : public glslang::TIntermTraverser {
 public:
  glslang::TSourceLoc loc{};     // TSourceLoc has no constructor: zero it (line 0 = none yet)
  glslang::TSourceLoc latest{};
  void take(const glslang::TSourceLoc& l) {
    if (l.line <= 0) return;
    if (loc.line <= 0 || l.line < loc.line || (l.line == loc.line && l.column < loc.column)) loc = l;
    if (latest.line <= 0 || l.line > latest.line || (l.line == latest.line && l.column > latest.column)) latest = l;
  }
  void visitSymbol(glslang::TIntermSymbol* n) override { take(n->getLoc()); }
  void visitConstantUnion(glslang::TIntermConstantUnion* n) override { take(n->getLoc()); }
  bool visitBinary(glslang::TVisit, glslang::TIntermBinary* n) override { take(n->getLoc()); return true; }
  bool visitUnary(glslang::TVisit, glslang::TIntermUnary* n) override { take(n->getLoc()); return true; }
  bool visitAggregate(glslang::TVisit, glslang::TIntermAggregate* n) override { take(n->getLoc()); return true; }
};

class FactsCollector : public glslang::TIntermTraverser {
 public:
  FactsCollector(GlslFacts& facts, const std::string& code, bool vertex, std::set<const TIntermNode*> dead)
      : facts_(facts), code_(code), vertex_(vertex), dead_(std::move(dead)) {}

  void declareGlobals(TIntermNode* linkerObjects) {
    inLinkerObjects_ = true;
    linkerObjects->traverse(this);
    inLinkerObjects_ = false;
  }

  void visitSymbol(glslang::TIntermSymbol* symbol) override { note(*symbol); }

  bool visitAggregate(glslang::TVisit visit, glslang::TIntermAggregate* node) override {
    if (visit != glslang::EvPreVisit) return true;
    switch (node->getOp()) {
      case glslang::EOpLinkerObjects: return inLinkerObjects_;
      case glslang::EOpFunction: enterFunction(*node); return true;
      case glslang::EOpParameters:
        for (TIntermNode* child : node->getSequence())
          if (auto* s = child->getAsSymbolNode()) note(*s, VariableStorage::Parameter);
        return false;
      case glslang::EOpPow: operation(UndefinedOpKind::Pow, *node); called("pow"); return true;
      case glslang::EOpDot: called("dot"); return true;
      case glslang::EOpReflect: called("reflect"); return true;
      case glslang::EOpDistance: called("distance"); return true;
      default: return true;
    }
  }

  bool visitUnary(glslang::TVisit visit, glslang::TIntermUnary* node) override {
    if (visit != glslang::EvPreVisit) return true;
    switch (node->getOp()) {
      case glslang::EOpNormalize: operation(UndefinedOpKind::Normalize, *node); break;
      case glslang::EOpSqrt: operation(UndefinedOpKind::Sqrt, *node); break;
      case glslang::EOpInverseSqrt: operation(UndefinedOpKind::InverseSqrt, *node); break;
      case glslang::EOpLog: operation(UndefinedOpKind::Log, *node); break;
      case glslang::EOpLog2: operation(UndefinedOpKind::Log2, *node); break;
      case glslang::EOpLength: called("length"); break;
      default: break;
    }
    return true;
  }

  bool visitBinary(glslang::TVisit visit, glslang::TIntermBinary* node) override {
    if (visit != glslang::EvPreVisit) return true;
    const auto op = node->getOp();
    if (isAssignment(op)) {
      if (const auto* target = baseSymbol(node->getLeft())) {
        const auto* value = node->getRight()->getAsSymbolNode();
        const bool copiesAUniform = op == glslang::EOpAssign && value && value->getQualifier().storage == glslang::EvqUniform &&
                                    value->getType().isScalar();
        facts_.assignments.push_back({target->getName().c_str(), assignmentName(op), function_, node->getLoc().line,
                                      copiesAUniform ? value->getName().c_str() : ""});
        noteColourOutput(*target, node->getLeft());
      }
    }
    if ((op == glslang::EOpDiv || op == glslang::EOpDivAssign) && floatValued(node->getType()) &&
        floatValued(node->getRight()->getType()) && !nonZeroConstant(node->getRight()))
      division(*node);
    if (op == glslang::EOpMatrixTimesVector) matrixProduct(*node);
    comparison(*node);
    return true;
  }

  bool visitBranch(glslang::TVisit visit, glslang::TIntermBranch* node) override {
    if (visit == glslang::EvPreVisit && node->getFlowOp() == glslang::EOpReturn && function_ == "main") {
      const std::size_t at = text::offsetAt(code_, node->getLoc().line, node->getLoc().column);
      if (at != kNoOffset && code_.compare(at, 6, "return") == 0) facts_.mainReturns.push_back(at);
    }
    return true;
  }

 private:
  void called(const char* name) {
    if (std::find(facts_.builtInsCalled.begin(), facts_.builtInsCalled.end(), name) == facts_.builtInsCalled.end())
      facts_.builtInsCalled.emplace_back(name);
  }

  // `u_Mode == 2` or `2 == u_Mode`: a scalar uniform against a constant.
  void comparison(const glslang::TIntermBinary& node) {
    const char* op = nullptr;
    const char* flipped = nullptr;
    switch (node.getOp()) {
      case glslang::EOpEqual: op = flipped = "=="; break;
      case glslang::EOpNotEqual: op = flipped = "!="; break;
      case glslang::EOpLessThan: op = "<", flipped = ">"; break;
      case glslang::EOpGreaterThan: op = ">", flipped = "<"; break;
      case glslang::EOpLessThanEqual: op = "<=", flipped = ">="; break;
      case glslang::EOpGreaterThanEqual: op = ">=", flipped = "<="; break;
      default: return;
    }
    const auto* symbol = node.getLeft()->getAsSymbolNode();
    const auto* constant = node.getRight()->getAsConstantUnion();
    if (!symbol || !constant) {
      symbol = node.getRight()->getAsSymbolNode();
      constant = node.getLeft()->getAsConstantUnion();
      op = flipped;
    }
    // A varying in the fragment shader may be a copy of a uniform (`v_State = u_State` in the vertex shader).
    const auto storage = symbol ? symbol->getQualifier().storage : glslang::EvqTemporary;
    if (!symbol || !constant || (storage != glslang::EvqUniform && storage != glslang::EvqVaryingIn) || !symbol->getType().isScalar()) return;
    const auto& value = constant->getConstArray()[0];
    double v = 0.0;
    switch (value.getType()) {
      case glslang::EbtInt: v = value.getIConst(); break;
      case glslang::EbtUint: v = value.getUConst(); break;
      case glslang::EbtBool: v = value.getBConst() ? 1.0 : 0.0; break;
      case glslang::EbtFloat: case glslang::EbtDouble: v = value.getDConst(); break;
      default: return;
    }
    facts_.comparisons.push_back({symbol->getName().c_str(), op, v, function_, node.getLoc().line, storage == glslang::EvqVaryingIn});
  }

  VariableStorage storageOf(const glslang::TIntermSymbol& symbol) const {
    const auto& q = symbol.getQualifier();
    if (symbol.getName().compare(0, 3, "gl_") == 0 || q.builtIn != glslang::EbvNone) return VariableStorage::BuiltIn;
    switch (q.storage) {
      case glslang::EvqUniform: return VariableStorage::Uniform;
      case glslang::EvqVaryingIn: return vertex_ ? VariableStorage::Attribute : VariableStorage::Varying;
      case glslang::EvqVaryingOut: return vertex_ ? VariableStorage::Varying : VariableStorage::Output;
      case glslang::EvqIn: case glslang::EvqOut: case glslang::EvqInOut: case glslang::EvqConstReadOnly: return VariableStorage::Parameter;
      case glslang::EvqGlobal: return VariableStorage::Global;
      default: return function_.empty() || inLinkerObjects_ ? VariableStorage::Global : VariableStorage::Local;
    }
  }

  void note(const glslang::TIntermSymbol& symbol, std::optional<VariableStorage> storage = std::nullopt) {
    const long long id = symbol.getId();
    if (seen_.count(id)) return;
    seen_[id] = facts_.variables.size();
    GlslVariable v{symbol.getName().c_str(), typeName(symbol.getType()), precisionName(symbol.getType()),
                   storage ? *storage : storageOf(symbol), inLinkerObjects_ ? std::string() : function_, symbol.getLoc().line};
    if (v.line <= 0) v.line = declarationLine(v.name);
    facts_.variables.push_back(std::move(v));
  }

  // A global's declaration precedes every use: its first whole-word occurrence.
  int declarationLine(const std::string& name) const {
    for (std::size_t at = code_.find(name); at != std::string::npos; at = code_.find(name, at + 1)) {
      const bool before = at > 0 && (std::isalnum(static_cast<unsigned char>(code_[at - 1])) || code_[at - 1] == '_');
      const std::size_t end = at + name.size();
      const bool after = end < code_.size() && (std::isalnum(static_cast<unsigned char>(code_[end])) || code_[end] == '_');
      if (!before && !after) return 1 + int(std::count(code_.begin(), code_.begin() + std::ptrdiff_t(at), '\n'));
    }
    return 0;
  }

  void enterFunction(const glslang::TIntermAggregate& node) {
    std::string name = node.getName().c_str();
    name = name.substr(0, name.find('('));
    function_ = name;
    GlslFunction f{name, typeName(node.getType()), node.getLoc().line};
    // glslang records the ')' closing the parameter list.
    const std::size_t close = text::offsetAt(code_, node.getLoc().line, node.getLoc().column);
    const std::size_t open = close == kNoOffset || code_[close] != ')' ? kNoOffset : text::matchingOpen(code_, close);
    const TextSpan id = open == kNoOffset ? TextSpan{} : text::identifierBefore(code_, open);
    if (id.found() && code_.compare(id.begin, id.end - id.begin, name) == 0) {
      TextSpan start = text::identifierBefore(code_, id.begin);  // the return type
      if (start.found()) {
        const TextSpan precision = text::identifierBefore(code_, start.begin);
        const std::string q = precision.found() ? code_.substr(precision.begin, precision.end - precision.begin) : "";
        if (q == "highp" || q == "mediump" || q == "lowp") start = precision;
        const std::size_t brace = text::skipSpace(code_, close + 1);
        const std::size_t end = brace < code_.size() && code_[brace] == '{' ? text::matchingClose(code_, brace) : kNoOffset;
        if (end != kNoOffset) {
          f.definition = {start.begin, end + 1};
          f.body = {brace, end + 1};
        }
      }
    }
    facts_.functions.push_back(std::move(f));
  }

  std::string hiddenBy() const {
    // path.back() is the operation's parent.
    for (std::size_t i = path.size(); i-- > 0;) {
      if (const auto* a = path[i]->getAsAggregate()) {
        if (const char* name = hidingName(a->getOp())) return name;
      }
      if (!carriesValue(path[i])) return {};
    }
    return {};
  }

  void operation(UndefinedOpKind kind, glslang::TIntermOperator& node) {
    GlslOperation op{kind, function_, node.getLoc().line, typeName(node.getType())};
    op.dead = dead_.count(&node) > 0;
    op.precision = precisionName(node.getType());
    op.hiddenBy = hiddenBy();
    const std::string name = undefinedOpName(kind);
    std::size_t open = kNoOffset;
    if (auto* aggregate = node.getAsAggregate()) {
      for (TIntermNode* arg : aggregate->getSequence()) op.operandTypes.push_back(typeName(arg->getAsTyped()->getType()));
      // A call of two or more arguments is recorded at its ')'.
      const std::size_t close = text::offsetAt(code_, node.getLoc().line, node.getLoc().column);
      if (close != kNoOffset && code_[close] == ')') open = text::matchingOpen(code_, close);
    } else if (auto* unary = node.getAsUnaryNode()) {
      op.operandTypes.push_back(typeName(unary->getOperand()->getType()));
      // One argument: glslang records a point inside it; the call is the nearest enclosing `name(`.
      EarliestLoc earliest;
      earliest.take(node.getLoc());
      unary->getOperand()->traverse(&earliest);
      const std::size_t inside = text::offsetAt(code_, earliest.loc.line, earliest.loc.column);
      const std::size_t last = text::offsetAt(code_, earliest.latest.line, earliest.latest.column);
      if (inside != kNoOffset) open = text::enclosingCall(code_, inside + 1, name);
      // The nearest such call may be one inside the operand (normalize(normalize(a) + b)):
      // this call is the one whose ')' comes after all of its operand.
      while (open != kNoOffset && last != kNoOffset) {
        const std::size_t close = text::matchingClose(code_, open);
        if (close != kNoOffset && close > last) break;
        open = text::enclosingCall(code_, open, name);
      }
    }
    const TextSpan id = open == kNoOffset ? TextSpan{} : text::identifierBefore(code_, open);
    const std::size_t close = open == kNoOffset ? kNoOffset : text::matchingClose(code_, open);
    if (id.found() && close != kNoOffset && code_.compare(id.begin, id.end - id.begin, name) == 0 && id.end - id.begin == name.size()) {
      op.name = id;
      op.operands = {open + 1, close};
    }
    facts_.operations.push_back(std::move(op));
  }

  void division(const glslang::TIntermBinary& node) {
    GlslOperation op{UndefinedOpKind::Division, function_, node.getLoc().line, typeName(node.getType()),
                     {typeName(node.getRight()->getType())}};
    op.precision = precisionName(node.getRight()->getType());
    if (op.precision.empty()) op.precision = precisionName(node.getType());
    op.compoundAssignment = node.getOp() == glslang::EOpDivAssign;
    op.dead = dead_.count(&node) > 0;
    op.hiddenBy = op.compoundAssignment ? std::string() : hiddenBy();
    const std::size_t slash = text::offsetAt(code_, node.getLoc().line, node.getLoc().column);
    const bool assign = slash != kNoOffset && slash + 1 < code_.size() && code_[slash + 1] == '=';
    if (slash != kNoOffset && code_[slash] == '/' && assign == op.compoundAssignment) {
      const std::size_t from = slash + (assign ? 2 : 1);
      std::size_t end = assign ? text::expressionEnd(code_, from) : text::unaryExpressionEnd(code_, from);
      while (end != kNoOffset && end > from && std::isspace(static_cast<unsigned char>(code_[end - 1]))) --end;
      const std::size_t begin = text::skipSpace(code_, from);
      if (end != kNoOffset && begin < end) {
        op.name = {slash, from};
        op.operands = {begin, end};
      }
    }
    facts_.operations.push_back(std::move(op));
  }

  void matrixProduct(const glslang::TIntermBinary& node) {
    GlslMatrixProduct product;
    if (const auto* m = baseSymbol(node.getLeft())) product.matrix = m->getName().c_str();
    TIntermNode* right = node.getRight();
    if (auto* constructor = right->getAsAggregate();
        constructor && constructor->getOp() > glslang::EOpConstructGuardStart && constructor->getOp() < glslang::EOpConstructGuardEnd &&
        !constructor->getSequence().empty())
      right = constructor->getSequence().front();  // vec4(a_Position, 1.0)
    if (const auto* v = baseSymbol(right)) {
      product.vector = v->getName().c_str();
      product.vectorStorage = storageOf(*v);
    }
    product.function = function_;
    product.line = node.getLoc().line;
    facts_.matrixProducts.push_back(std::move(product));
  }

  void noteColourOutput(const glslang::TIntermSymbol& target, TIntermNode* lvalue) {
    if (vertex_ || !facts_.colourOutput.empty()) return;
    const auto& q = target.getQualifier();
    if (q.storage == glslang::EvqFragColor || q.builtIn == glslang::EbvFragColor) {
      facts_.colourOutput = "gl_FragColor";
    } else if (q.builtIn == glslang::EbvFragData) {
      // gl_FragData[0] is the canvas; another index is not.
      const auto* index = lvalue->getAsBinaryNode();
      while (index && index->getLeft() != &target) index = index->getLeft()->getAsBinaryNode();
      const auto* c = index ? index->getRight()->getAsConstantUnion() : nullptr;
      if (c && c->getConstArray()[0].getIConst() == 0) facts_.colourOutput = "gl_FragData[0]";
    } else if (q.storage == glslang::EvqVaryingOut) {
      facts_.colourOutput = target.getName().c_str();
    }
  }

  GlslFacts& facts_;
  const std::string& code_;
  bool vertex_;
  std::set<const TIntermNode*> dead_;  // operations whose result reaches no output
  bool inLinkerObjects_ = false;
  std::string function_;
  std::map<long long, std::size_t> seen_;
};

}  // namespace

GlslFacts collectFacts(const glslang::TIntermediate& intermediate, const std::string& text) {
  GlslFacts facts;
  const std::string code = glsl_text::codeOnly(text);
  DeadValues dead = findDeadValues(intermediate);
  facts.deadLocals = std::move(dead.locals);
  FactsCollector collector(facts, code, intermediate.getStage() == EShLangVertex, std::move(dead.operations));
  TIntermNode* root = intermediate.getTreeRoot();
  if (root == nullptr) return facts;
  // Globals first (the linker-objects node comes last in the tree), then the code in order.
  if (auto* sequence = root->getAsAggregate()) {
    for (TIntermNode* child : sequence->getSequence())
      if (auto* agg = child->getAsAggregate(); agg && agg->getOp() == glslang::EOpLinkerObjects) collector.declareGlobals(agg);
  }
  root->traverse(&collector);
  facts.hiddenLocals = findHiddenLocals(intermediate);
  auto appearances = findLocalAppearances(intermediate);
  facts.unsetReads = std::move(appearances.unsetReads);
  facts.conditionalLocals = std::move(appearances.conditionalLocals);
  return facts;
}

}  // namespace phongcheck::glslang_detail
