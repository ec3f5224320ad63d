#include "harness/source/script_extract.h"

#include <gtest/gtest.h>

namespace {

using phongcheck::extractFromHtml;
using phongcheck::extractFromJavaScript;

TEST(JavaScript, ConcatenationWithCommentsBetweenPieces) {
  const std::string js =
      "var VSHADER_SOURCE =\n"
      "  'attribute vec4 a;\\n' +  // the position\n"
      "  /* a block comment */\n"
      "  \"void main() {\\n\" +\n"
      "  '}\\n';\n";
  const auto r = extractFromJavaScript("p.js", js, "VSHADER_SOURCE");
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.source.text, "attribute vec4 a;\nvoid main() {\n}\n");
  ASSERT_EQ(r.source.lineOrigins.size(), 3u);
  EXPECT_EQ(r.source.lineOrigins[0].line, 2);  // each shader line starts on its own .js line
  EXPECT_EQ(r.source.lineOrigins[1].line, 4);
  EXPECT_EQ(r.source.lineOrigins[2].line, 5);
  EXPECT_EQ(r.source.lineOrigins[0].columnOffset, 3);  // after "  '"
}

TEST(JavaScript, EscapesAndLineContinuation) {
  const std::string js = "var S = 'a\\tb \\'q\\' \\\"d\\\" \\\\ c\\\ncontinued';\n";
  const auto r = extractFromJavaScript("p.js", js, "S");
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.source.text, "a\tb 'q' \"d\" \\ ccontinued");
}

TEST(JavaScript, PiecesWithoutNewlineShareALine) {
  const auto r = extractFromJavaScript("p.js", "var S =\n 'float a;' +\n 'float b;\\n';\n", "S");
  ASSERT_TRUE(r.error.empty());
  EXPECT_EQ(r.source.text, "float a;float b;\n");
  ASSERT_EQ(r.source.lineOrigins.size(), 1u);
  EXPECT_EQ(r.source.lineOrigins[0].line, 2);
}

TEST(JavaScript, TemplateAndTaggedTemplate) {
  const std::string js = "const A = `line1\nline2`;\nconst B = glsl`x\ny`;\n";
  auto a = extractFromJavaScript("p.js", js, "A");
  ASSERT_TRUE(a.error.empty());
  EXPECT_EQ(a.source.text, "line1\nline2");
  EXPECT_EQ(a.source.lineOrigins[1].line, 2);
  auto b = extractFromJavaScript("p.js", js, "B");
  ASSERT_TRUE(b.error.empty()) << b.error;
  EXPECT_EQ(b.source.text, "x\ny");
}

TEST(JavaScript, OwnerPropertyAndOccurrence) {
  const std::string js =
      "function VBObox1() { this.VERT_SRC = 'one'; }\n"
      "function VBObox2() { this.VERT_SRC = 'two'; }\n"
      "var progs = { VERT_SRC: 'three' };\n";
  EXPECT_EQ(extractFromJavaScript("p.js", js, "VBObox2.VERT_SRC").source.text, "two");
  EXPECT_EQ(extractFromJavaScript("p.js", js, "VERT_SRC").source.text, "one");
  EXPECT_EQ(extractFromJavaScript("p.js", js, "VERT_SRC#3").source.text, "three");
  EXPECT_NE(extractFromJavaScript("p.js", js, "VERT_SRC#4").error.find("no assignment"), std::string::npos);
  EXPECT_NE(extractFromJavaScript("p.js", js, "VBObox9.VERT_SRC").error.find("no function or class named 'VBObox9'"), std::string::npos);
}

TEST(JavaScript, ComparisonIsNotAssignment) {
  const auto r = extractFromJavaScript("p.js", "if (S == 'x') {}\nvar S = 'real';\n", "S");
  EXPECT_EQ(r.source.text, "real");
}

TEST(JavaScript, WhatCannotBeEvaluatedIsAnErrorAtItsLine) {
  const auto sub = extractFromJavaScript("p.js", "var S =\n`a ${b} c`;\n", "S");
  EXPECT_EQ(sub.errorLine, 2);
  EXPECT_NE(sub.error.find("${…}"), std::string::npos);
  const auto variable = extractFromJavaScript("p.js", "var S = 'a' +\n  SHARED;\n", "S");
  EXPECT_EQ(variable.errorLine, 2);
  EXPECT_NE(variable.error.find("'SHARED'"), std::string::npos);
  const auto open = extractFromJavaScript("p.js", "var S = 'never closed\n;", "S");
  EXPECT_EQ(open.errorLine, 1);
  EXPECT_TRUE(open.source.text.empty());
}

TEST(JavaScript, AStringElsewhereMayHoldAnything) {
  // Skipping past other literals (with ${…} or comment-like text) must not
  // lose track of where code is.
  const std::string js = "var T = `x ${a + `n`} y`; var U = '// not a comment';\nvar S = 'found';\n";
  EXPECT_EQ(extractFromJavaScript("p.js", js, "S").source.text, "found");
}

TEST(JavaScript, ARegexLiteralWithAQuoteHidesNothingAfterIt) {
  // A bundle's /'/g or /`/ read as the start of a string hid every shader after it.
  const std::string js =
      "var q = s.replace(/'/g, \"\\\\'\"), t = /[/`]/.test(x) ? 1 : 2 / 3 / 4;\n"
      "if (a) /\"/.exec(b);\n"
      "var S = 'void main() {}';\n";
  const auto r = extractFromJavaScript("p.js", js, "S");
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.source.text, "void main() {}");
  EXPECT_EQ(r.source.lineOrigins[0].line, 3);
  ASSERT_EQ(phongcheck::findShadersInJavaScript("p.js", js).size(), 1u);
}

TEST(JavaScript, EveryFoundShaderIsExtractedAgainByItsSelector) {
  // The first VERT_SRC in VBObox1 is no string literal: the shader found is
  // the second assignment, and its selector must say #2 (found by the fuzzer).
  const std::string js =
      "function VBObox1() {\n  this.VERT_SRC = SHARED;\n  this.VERT_SRC = 'void main() {}';\n}\n"
      "function VBObox2() { this.VERT_SRC = 'void main() { }'; }\n";
  const auto found = phongcheck::findShadersInJavaScript("p.js", js);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].selector, "VBObox1.VERT_SRC#2");
  EXPECT_EQ(found[1].selector, "VBObox2.VERT_SRC");
  for (const auto& f : found) EXPECT_EQ(extractFromJavaScript("p.js", js, f.selector).source.text, f.source.text) << f.selector;
}

TEST(JavaScript, DivisionIsNotARegex) {
  const std::string js = "var half = w / 2, third = (h) / 3; var S = 'x' + /* c */ 'y';\n";
  EXPECT_EQ(extractFromJavaScript("p.js", js, "S").source.text, "xy");
}

TEST(JavaScript, EveryEscapeIsDecoded) {
  // \xHH and \uHHHH were read as the letters x and u.
  const std::string js = R"(var S = '\x41\u0042\u{43} \b\f\v \101 \0';)";
  const auto r = extractFromJavaScript("p.js", js, "S");
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.source.text, std::string("ABC \b\f\v A ") + '\0');
  EXPECT_NE(extractFromJavaScript("p.js", R"(var S = '\xZZ';)", "S").error.find("two hex digits"), std::string::npos);
}

TEST(JavaScript, LongRunsAreReadInLinearTimeWithoutRecursion) {
  // std::regex recursed per character here and overflowed the stack.
  std::string js = "function" + std::string(200000, ' ') + "VBObox1() { this.VERT_SRC = 'void main() {}'; }\n";
  EXPECT_EQ(extractFromJavaScript("p.js", js, "VBObox1.VERT_SRC").source.text, "void main() {}");
  const std::string unclosed = "var S = `" + std::string(300000, 'a');
  EXPECT_NE(extractFromJavaScript("p.js", unclosed, "S").error.find("never closed"), std::string::npos);
}

TEST(JavaScript, AnUnclosedCommentIsSaidAtItsLineNotAsAMissingAssignment) {
  // The shader after it is commented out: what the student did, said so.
  const std::string js = "var VSHADER = 'void main() {}';\n/* off while debugging\nvar FSHADER = 'void main() {}';\n";
  const auto r = extractFromJavaScript("p.js", js, "FSHADER");
  EXPECT_NE(r.error.find("a /* comment is never closed"), std::string::npos) << r.error;
  EXPECT_EQ(r.error.find("no assignment"), std::string::npos) << r.error;
  EXPECT_EQ(extractFromJavaScript("p.js", js, "VSHADER").source.text, "void main() {}");
}

TEST(JavaScript, SelectorsOutOfRangeAreRefusedNotThrown) {
  EXPECT_NE(phongcheck::selectorProblem("a.js", "V#99999999999").find("N from 1 to 100000"), std::string::npos);
  EXPECT_NE(phongcheck::selectorProblem("a.js", "V#0"), "");
  EXPECT_NE(phongcheck::selectorProblem("a.js", "1V"), "");
  EXPECT_EQ(phongcheck::selectorProblem("a.js", "VBObox2.VERT_SRC#2"), "");
  EXPECT_NE(phongcheck::selectorProblem("p.html", "vertex[99999999999]"), "");
  EXPECT_EQ(phongcheck::selectorProblem("p.html", "fragment[2]"), "");
  EXPECT_NE(extractFromJavaScript("p.js", "var V = 'x';", "V#99999999999").error.find("N from 1"), std::string::npos);
}

TEST(Html, CommentsAndScriptTextHoldNoElements) {
  // A <script id="fs"> inside <!-- --> or inside a JavaScript string is not an element.
  const std::string html =
      "<!-- <script id=\"fs\" type=\"x-shader/x-fragment\">old</script> -->\n"
      "<script>var s = '<script id=\"fs\">in a string';</script>\n"
      "<SCRIPT ID=fs TYPE=\"X-Shader/X-Fragment\">\nreal\n</SCRIPT >\n";
  const auto r = extractFromHtml("p.html", html, "fs");
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.source.text, "\nreal\n");
  EXPECT_EQ(r.source.lineOrigins[1].line, 4);
  EXPECT_EQ(extractFromHtml("p.html", html, "fragment").source.text, "\nreal\n");
  const auto found = phongcheck::findShadersInHtml("p.html", html);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].selector, "fs");
}

TEST(Html, ARepeatedOrAmbiguousIdIsNotASelector) {
  // Found by the fuzzer: an id that repeats, or reads as a type selector,
  // made extraction by it take another script.
  const std::string html =
      "<script id=\"s\" type=\"x-shader/x-vertex\">A</script>\n"
      "<script id=\"s\" type=\"x-shader/x-vertex\">B</script>\n"
      "<script id=\"fragment\" type=\"x-shader/x-vertex\">C</script>\n"
      "<script id=\"fs\" type=\"x-shader/x-fragment\">D</script>\n";
  const auto found = phongcheck::findShadersInHtml("p.html", html);
  ASSERT_EQ(found.size(), 4u);
  EXPECT_EQ(found[0].selector, "vertex[1]");
  EXPECT_EQ(found[1].selector, "vertex[2]");
  EXPECT_EQ(found[2].selector, "vertex[3]");
  EXPECT_EQ(found[3].selector, "fs");
  for (const auto& f : found) EXPECT_EQ(extractFromHtml("p.html", html, f.selector).source.text, f.source.text) << f.selector;
}

TEST(Html, ATagThatNeverEndsIsReadInLinearTime) {
  const std::string html = "<script" + std::string(300000, ' ') + "id=a";
  EXPECT_FALSE(extractFromHtml("p.html", html, "a").error.empty());
  std::string many;
  for (int i = 0; i < 3000; ++i) many += "<script type=\"x-shader/x-vertex\">void main(){}</script>\n";
  EXPECT_EQ(phongcheck::findShadersInHtml("p.html", many).size(), 3000u);
}

TEST(Html, ByIdAndByTypeAndOrder) {
  const std::string html =
      "<html>\n"
      "<script id=\"a\" type=\"x-shader/x-vertex\">\nV1\n</script>\n"
      "<script type='x-shader/x-vertex'>\nV2\n</script>\n"
      "<script type=\"x-shader/x-fragment\">\nF1\n</script>\n";
  const auto byId = extractFromHtml("p.html", html, "a");
  ASSERT_TRUE(byId.error.empty());
  EXPECT_EQ(byId.source.text, "\nV1\n");
  EXPECT_EQ(byId.source.lineOrigins[1].line, 3);
  EXPECT_EQ(extractFromHtml("p.html", html, "vertex[2]").source.text, "\nV2\n");
  EXPECT_EQ(extractFromHtml("p.html", html, "fragment").source.text, "\nF1\n");
  EXPECT_FALSE(extractFromHtml("p.html", html, "fragment[2]").error.empty());
}

TEST(Html, EmptyOrOpenScriptIsAnError) {
  const auto empty = extractFromHtml("p.html", "<script id=\"s\">\n  \n</script>", "s");
  EXPECT_NE(empty.error.find("empty"), std::string::npos);
  EXPECT_EQ(empty.errorLine, 1);
  EXPECT_NE(extractFromHtml("p.html", "<script id=\"s\">void main(){}", "s").error.find("never closed"), std::string::npos);
}

}  // namespace

TEST(JavaScript, AnArrayOfLinesJoined) {
  const std::string js =
      "var VS = [\n"
      "  'attribute vec4 a;',\n"
      "  \"void main() {\",\n"
      "  '}'\n"
      "].join('\\n');\n"
      "var C = ['a', 'b'].join();\n"
      "var E = ['a', 'b'].join('');\n";
  const auto r = extractFromJavaScript("p.js", js, "VS");
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.source.text, "attribute vec4 a;\nvoid main() {\n}");
  ASSERT_EQ(r.source.lineOrigins.size(), 3u);
  EXPECT_EQ(r.source.lineOrigins[0].line, 2);  // each element is its own line in the file
  EXPECT_EQ(r.source.lineOrigins[1].line, 3);
  EXPECT_EQ(r.source.lineOrigins[2].line, 4);
  EXPECT_EQ(r.source.lineOrigins[1].columnOffset, 3);
  EXPECT_EQ(extractFromJavaScript("p.js", js, "C").source.text, "a,b");  // JavaScript's default separator
  EXPECT_EQ(extractFromJavaScript("p.js", js, "E").source.text, "ab");
}

TEST(JavaScript, AnArrayThatIsNotStringLiteralsIsAnErrorAtItsLine) {
  const auto variable = extractFromJavaScript("p.js", "var S = [\n  'a',\n  PIECE\n].join('\\n');\n", "S");
  EXPECT_EQ(variable.errorLine, 3);
  EXPECT_NE(variable.error.find("other than string literals"), std::string::npos);
  const auto notJoined = extractFromJavaScript("p.js", "var S = ['a', 'b'];\n", "S");
  EXPECT_NE(notJoined.error.find(".join"), std::string::npos);
}

TEST(JavaScript, WhatAFunctionReturns) {
  const std::string js =
      "function phongFS() {\n  if (x) return 'first';\n  return `second`;\n}\n"
      "function other() { return 'third'; }\n";
  EXPECT_EQ(extractFromJavaScript("p.js", js, "phongFS.return").source.text, "first");
  EXPECT_EQ(extractFromJavaScript("p.js", js, "phongFS.return#2").source.text, "second");
  EXPECT_EQ(extractFromJavaScript("p.js", js, "other.return").source.text, "third");
  EXPECT_NE(extractFromJavaScript("p.js", js, "other.return#2").error.find("no return number 2"), std::string::npos);
  EXPECT_NE(phongcheck::selectorProblem("p.js", "return"), "");  // a return is named by its function
}

TEST(JavaScript, AStringPassedToACall) {
  const std::string js =
      "function add(id, type, text) { document.head.appendChild(document.createTextNode(text)); }\n"
      "add('vs', 'x-shader/x-vertex', `void main() { gl_Position = vec4(0.0); }`);\n"
      "gl.shaderSource(fs, FS_TEXT);\n"  // no string argument: not counted
      "add('fs', 'x-shader/x-fragment', ['void main() {', '}'].join('\\n'));\n"
      "if ('x' == y) {}\n";  // if (…) is no call
  EXPECT_EQ(extractFromJavaScript("p.js", js, "add()#1").source.text, "void main() { gl_Position = vec4(0.0); }");
  EXPECT_EQ(extractFromJavaScript("p.js", js, "add()").source.text, "void main() { gl_Position = vec4(0.0); }");
  EXPECT_EQ(extractFromJavaScript("p.js", js, "add()#2").source.text, "void main() {\n}");  // the longest argument
  EXPECT_NE(extractFromJavaScript("p.js", js, "shaderSource()").error.find("no call number 1"), std::string::npos);
  EXPECT_NE(extractFromJavaScript("p.js", js, "if()").error, "");
  const auto found = phongcheck::findShadersInJavaScript("p.js", js);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].selector, "add()#1");
  EXPECT_EQ(found[1].selector, "add()#2");
}

TEST(JavaScript, AnOwnerIsTheFunctionWhoseBodyHoldsTheValue) {
  // After a function's body closes, a value is the file's again.
  const std::string js =
      "function helper() { var unused = 1; }\n"
      "var VS = 'void main() { gl_Position = vec4(0.0); }';\n"
      "class Box { constructor() { this.FRAG = 'void main() {}'; } }\n"
      "function fs() { return 'void main() { }'; }\n";
  const auto found = phongcheck::findShadersInJavaScript("p.js", js);
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0].selector, "VS");
  EXPECT_EQ(found[0].owner, "");
  EXPECT_EQ(found[1].selector, "Box.FRAG");
  EXPECT_EQ(found[1].owner, "Box");
  EXPECT_EQ(found[2].selector, "fs.return");
  EXPECT_EQ(found[2].owner, "");  // a returned stage pairs at the file's level
  for (const auto& f : found) EXPECT_EQ(extractFromJavaScript("p.js", js, f.selector).source.text, f.source.text) << f.selector;
}
