// A JavaScript value made only of string literals, as course code writes a
// shader: pieces joined by + (in parentheses or not), a tagged template
// (glsl`…`), or an array of literals joined with .join('\n'). Read from a
// lexer position up to the end of the value (; , ) } or a new statement);
// each line of the text remembers where it starts in the file.
#pragma once

#include "harness/source/js_lexer.h"
#include "harness/source/shader_source.h"

#include <string>
#include <string_view>
#include <vector>

namespace phongcheck {

struct JsStrings {
  std::string text;
  std::vector<SourceLine> origins;  // where each line of `text` starts
  std::string error;                // why the value is not string literals
  int errorLine = 0;
  [[nodiscard]] bool failed() const { return !error.empty(); }
};

// Moves `lex` past the value it reads (past nothing that is not part of it).
[[nodiscard]] JsStrings readJsStrings(JsLexer& lex, std::string_view text, const std::string& file);

}  // namespace phongcheck
