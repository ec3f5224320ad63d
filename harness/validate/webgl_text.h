// What a WebGL 1 browser's compiler (ANGLE) makes of GLSL ES 1.00 text where
// glslang's front end differs, turned into the text glslang is given, with
// every line kept (and every column, but on a line a backslash continues):
// - `#extension` lines: a WebGL extension counts only where the page enables
//   it (the manifest's [webgl] extensions); otherwise, as in the browser,
//   `require` is an error and `enable`/`warn` a warning, the directive is
//   taken out and its macro is undefined, so what the extension adds fails.
//   GL_EXT_draw_buffers, which glslang does not know, is taken out either way.
// - a backslash ending a line joins it to the next (glslang: ES 3.00 only);
// - form feeds and vertical tabs are white space;
// - a macro name holding `__` is a warning, not an error;
// - a decimal literal past 2^32 − 1 is a warning ("integer overflow");
// - `++i` / `--i` as a loop's step (glsl_text::withPostfixLoopSteps).
// The browser's warnings come back as diagnostics at the user's lines.
#pragma once

#include "harness/core/diagnostic.h"
#include "harness/source/shader_source.h"

#include <string>
#include <vector>

namespace phongcheck {

struct GlslangText {
  std::string text;  // what glslang parses
  std::vector<Diagnostic> diagnostics;
  bool invariantAll = false;  // `#pragma STDGL invariant(all)`: every output invariant (glslang does not mark them)
};

// For a GLSL ES 1.00 source; a 3.00 one is given as it is (its pragma read).
[[nodiscard]] GlslangText webglTextForGlslang(const PreparedSource& source, const WebglTarget& target);

// The WebGL name of a GLSL extension the page can enable ("GL_OES_standard_derivatives"
// → "OES_standard_derivatives"), or "" where WebGL 1 has none.
[[nodiscard]] std::string webglExtensionName(const std::string& glslName);

}  // namespace phongcheck
