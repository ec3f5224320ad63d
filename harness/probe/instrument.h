// Instrumenting a copy of the student's shaders so that an expression is
// written out as floats instead of the colour: at the end of main(), or
// just after a given line of main or of a helper (the user's own line
// number). Nothing inserted starts a new line, so any error still points
// at the student's line.
// A vertex-shader value travels to the fragment shader in a varying.
#pragma once

#include "harness/source/shader_source.h"

#include <optional>
#include <string>
#include <vector>

namespace phongcheck {

// What a probe in a helper function writes where its line never ran (the
// helper not called at that pixel): a value no quantity has.
inline constexpr float kProbeNotReached = -10000.0f;

struct ProbeSite {
  Stage stage = Stage::Fragment;
  std::string expression;
  std::optional<int> afterLine;  // the user's line; empty: the end of main()
};

// `glslType` is what the expression evaluates to (float, vec2, vec3, vec4,
// int, bool). Empty result and `error` set when the shader's shape cannot
// be found (no main, unbalanced braces, no such line).
[[nodiscard]] std::optional<ShaderPair> instrumentForProbe(const ShaderPair& pair, const ProbeSite& site,
                                                           const std::string& glslType, std::string& error);

// The lines inside main(), each with the user's line number (through the
// line origins of a shader taken out of JavaScript or HTML) and its code
// without a // comment: what the NaN search and the divergence probe scan.
struct MainLine {
  int userLine = 0;
  std::string code;
};
[[nodiscard]] std::vector<MainLine> linesOfMain(const ShaderSource& source);

// Each function other than main with the lines of its body, the same way:
// where a probe may also go (it keeps the line's first pass).
struct HelperLines {
  std::string name;
  std::vector<MainLine> lines;
};
[[nodiscard]] std::vector<HelperLines> linesOfHelpers(const ShaderSource& source);

// The same place with only `TYPE pc_probe_type = (EXPR);`, to learn the
// expression's type from the validator.
[[nodiscard]] std::optional<ShaderPair> instrumentForTypeQuery(const ShaderPair& pair, const ProbeSite& site,
                                                               const std::string& glslType, std::string& error);

}  // namespace phongcheck
