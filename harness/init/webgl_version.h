// Which WebGL context a project's page makes, as init reads it from the
// shaders: GLSL ES 3.00 compiles only in a WebGL 2 context, so a project
// whose shaders are 3.00 has one, and init's manifest says so
// (`[webgl] version = 2`). Otherwise WebGL 1, the manifest's default.
// And the device's limits: a pair that links in the student's browser
// links for init, whatever WebGL's guaranteed minimums (two lamp structs
// and a material pass 16 fragment uniform vectors); what the shaders use
// past the minimums goes into the manifest as a guess (webglLimitsNeeded).
#pragma once

#include "harness/validate/validator.h"

namespace phongcheck {

[[nodiscard]] bool isGlslEs300(const ShaderSource& source);

// No limit a device could have: the pair links or not by its interface.
inline constexpr WebglLimits kNoWebglLimits{1 << 20, 1 << 20, 1 << 20, 1 << 20};

// Validates each pair for the context its shaders need, at no limit.
class ContextOfTheShaders final : public Validator {
 public:
  explicit ContextOfTheShaders(Validator& inner) : inner_(inner) {}
  [[nodiscard]] ValidationResult validate(const ShaderPair& pair) override;

 private:
  Validator& inner_;
};

}  // namespace phongcheck
