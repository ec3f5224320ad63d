// Front-end validation of a shader pair, the way a WebGL browser would judge
// it: every error (not just the first) at the user's line, and the active
// attributes and uniforms with their declared types. The harness sees this
// interface only; glslang stays inside glslang_*.cpp.
#pragma once

#include "harness/core/diagnostic.h"
#include "harness/core/glsl_type.h"
#include "harness/validate/glsl_facts.h"
#include "harness/source/shader_source.h"

#include <memory>
#include <string>
#include <vector>

namespace phongcheck {

struct ActiveVariable {
  std::string name;  // as GL names it: "u_Kd", "u_LampSet[0].pos", "u_light[1]"
  GlslType type = GlslType::Other;
};

struct ProgramInterface {
  std::vector<ActiveVariable> attributes;
  std::vector<ActiveVariable> uniforms;  // arrays expanded to one entry per element
  [[nodiscard]] const ActiveVariable* findAttribute(const std::string& name) const;
  [[nodiscard]] const ActiveVariable* findUniform(const std::string& name) const;
};

struct ValidationResult {
  std::vector<Diagnostic> diagnostics;
  ProgramInterface interface;
  PreparedSource vertex;    // what the compilers get, with the line map
  PreparedSource fragment;
  // False when the fragment shader assigns no colour output anywhere: the
  // canvas would show an undefined value (llvmpipe's differed run to run).
  bool writesColour = true;
  // Why the renderer here cannot draw the pair as a browser would (a loop
  // past llvmpipe's budget), or "": then no image of it is a verdict.
  std::string undrawable;
  // Varyings the fragment shader reads and the vertex shader declares but
  // never writes: WebGL links the pair, and what they hold is undefined.
  std::vector<std::string> unwrittenVaryings;
  // The least WebGL limits at which the pair links, counted as a browser
  // counts (varying rows packed, uniform vectors, attribute slots); zero
  // where it did not link.
  WebglLimits uses{0, 0, 0, 0};
  // What each stage's text is made of (glsl_facts.h), in the prepared text's coordinates.
  GlslFacts vertexFacts;
  GlslFacts fragmentFacts;
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

class Validator {
 public:
  virtual ~Validator() = default;
  [[nodiscard]] virtual ValidationResult validate(const ShaderPair& pair) = 0;
};

[[nodiscard]] std::unique_ptr<Validator> makeGlslangValidator();

// Makes glslang's built-in symbol tables now (otherwise on first use, ~10 ms
// a process) by validating a minimal pair of each GLSL ES version: a process
// that forks workers (serve) calls it once, and they inherit the tables made.
void makeValidatorBuiltInsNow();

}  // namespace phongcheck
