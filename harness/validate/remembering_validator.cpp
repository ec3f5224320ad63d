#include "harness/validate/remembering_validator.h"

namespace phongcheck {
namespace {

void appendKey(std::string& key, const ShaderSource& s) {
  key += s.file + '\0' + std::to_string(s.text.size()) + '\0' + s.text;
  for (const auto& o : s.lineOrigins) key += o.file + ':' + std::to_string(o.line) + ':' + std::to_string(o.columnOffset) + '\0';
  key += '\1';
}

}  // namespace

ValidationResult RememberingValidator::validate(const ShaderPair& pair) {
  std::string key;
  appendKey(key, pair.vertex);
  appendKey(key, pair.fragment);
  key += pair.target.key();
  if (const auto it = seen_.find(key); it != seen_.end()) return it->second;
  return seen_.emplace(std::move(key), inner_.validate(pair)).first->second;
}

}  // namespace phongcheck
