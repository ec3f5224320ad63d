// Shader text held inside JavaScript or HTML, as course code keeps it:
//
//   var VSHADER_SOURCE =                      ProjC.js:VSHADER_SOURCE
//     'attribute vec4 a_Position;\n' +
//     // a comment between pieces
//     'void main() {\n' + ...;
//   this.VERT_SRC = `...`;   (in VBObox2)     lib.js:VBObox2.VERT_SRC
//   const FS = glsl`...`;                     a tagged template
//   var VS = ['…', '…'].join('\n');           an array of lines
//   function phongFS() { return `…`; }        lib.js:phongFS.return
//   gl.shaderSource(s, `…`);                  lib.js:shaderSource()#1
//   <script id="fs" type="x-shader/x-fragment">  page.html#fs, page.html#fragment,
//                                                page.html#vertex[2] (by type and order)
//
// The JavaScript is read as tokens (js_lexer.h; values: js_strings.h,
// selectors: js_scan.h) and the HTML as a browser's tokenizer would
// (html_scan.h): nothing in a comment, another string or a regular
// expression is taken for a shader. The pieces are joined with their
// escapes resolved; every line of the result remembers where it starts in
// the file, so diagnostics point at the line the user edits. Anything that
// cannot be read as plain string literals (a ${…} substitution, a variable
// in the sum) is an error naming its line: nothing is guessed.
#pragma once

#include "harness/source/shader_source.h"

#include <string>
#include <vector>

namespace phongcheck {

struct ExtractResult {
  ShaderSource source;
  std::string error;  // what is wrong, when nothing was extracted
  int errorLine = 0;  // where, in the file (0: the file as a whole)
};

// Why `selector` cannot name a shader in the .js or .html file `path`, or
// empty: the manifest checks this before anything is read.
[[nodiscard]] std::string selectorProblem(const std::string& path, const std::string& selector);

// `selector`: NAME, OWNER.NAME, OWNER.return or CALLEE(), with #N for the N-th (js_scan.h).
[[nodiscard]] ExtractResult extractFromJavaScript(const std::string& file, const std::string& text, const std::string& selector);
// `selector`: an id, or vertex/fragment (the script type), optionally [N].
[[nodiscard]] ExtractResult extractFromHtml(const std::string& file, const std::string& text, const std::string& selector);

// Every string value in a script that holds a shader (a `void main`), with
// the selector that names it: OWNER.NAME inside a function or class, NAME
// otherwise, OWNER.return, CALLEE()#N; #N where the same selector recurs.
struct FoundShader {
  std::string selector;
  std::string owner;    // the function or class whose stages it pairs with; empty: the file's top level
  ShaderSource source;  // extracted, with its line origins
  int line = 0;
};
[[nodiscard]] std::vector<FoundShader> findShadersInJavaScript(const std::string& file, const std::string& text);
[[nodiscard]] std::vector<FoundShader> findShadersInHtml(const std::string& file, const std::string& text);

}  // namespace phongcheck
