#include "harness/validate/glsl_facts.h"

namespace phongcheck {

const char* undefinedOpName(UndefinedOpKind kind) {
  switch (kind) {
    case UndefinedOpKind::Normalize: return "normalize";
    case UndefinedOpKind::Pow: return "pow";
    case UndefinedOpKind::Sqrt: return "sqrt";
    case UndefinedOpKind::InverseSqrt: return "inversesqrt";
    case UndefinedOpKind::Log: return "log";
    case UndefinedOpKind::Log2: return "log2";
    case UndefinedOpKind::Division: return "/";
  }
  return "?";
}

const GlslFunction* GlslFacts::function(const std::string& name) const {
  for (const auto& f : functions)
    if (f.name == name) return &f;
  return nullptr;
}

std::vector<const GlslVariable*> GlslFacts::uniforms() const {
  std::vector<const GlslVariable*> out;
  for (const auto& v : variables)
    if (v.storage == VariableStorage::Uniform) out.push_back(&v);
  return out;
}

}  // namespace phongcheck
