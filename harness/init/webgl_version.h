// Which WebGL context a project's page makes, as init reads it from the
// shaders: GLSL ES 3.00 compiles only in a WebGL 2 context, so a project
// whose shaders are 3.00 has one, and init's manifest says so
// (`[webgl] version = 2`). Otherwise WebGL 1, the manifest's default.
#pragma once

#include "harness/validate/validator.h"

namespace phongcheck {

[[nodiscard]] bool isGlslEs300(const ShaderSource& source);

// Validates each pair for the context its shaders need.
class ContextOfTheShaders final : public Validator {
 public:
  explicit ContextOfTheShaders(Validator& inner) : inner_(inner) {}
  [[nodiscard]] ValidationResult validate(const ShaderPair& pair) override;

 private:
  Validator& inner_;
};

}  // namespace phongcheck
