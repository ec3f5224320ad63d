// A validator that answers a pair it has seen from memory: init validates
// one program while pairing, at every (setting, step) it draws, and again
// for the manifest. A pair is the same when both stages' file names, texts
// and line origins are (diagnostics point at the same lines).
#pragma once

#include "harness/validate/validator.h"

#include <map>
#include <string>

namespace phongcheck {

class RememberingValidator final : public Validator {
 public:
  explicit RememberingValidator(Validator& inner) : inner_(inner) {}
  [[nodiscard]] ValidationResult validate(const ShaderPair& pair) override;

 private:
  Validator& inner_;
  std::map<std::string, ValidationResult> seen_;
};

}  // namespace phongcheck
