// Scanning GLSL text around positions the AST gives: glslang records one
// point per node (a call's closing parenthesis, an operator, an
// identifier), not its extent, so the extent is found in the text, on a
// copy whose comments and preprocessor lines are blanked (same offsets).
// Every scan returns kNoOffset rather than guess.
#pragma once

#include "harness/validate/glsl_facts.h"

#include <string>

namespace phongcheck::glsl_text {

// A letter, digit or _: what GLSL identifiers are made of.
[[nodiscard]] bool identifierChar(char c);

// The text with comments and preprocessor lines turned into spaces; line
// breaks and every other offset stay where they were.
[[nodiscard]] std::string codeOnly(const std::string& text);

// The offset of a 1-based line and column (glslang's TSourceLoc).
[[nodiscard]] std::size_t offsetAt(const std::string& text, int line, int column);

// The bracket that closes the one at `open` ('(', '[', '{'), or opens the one at `close`.
[[nodiscard]] std::size_t matchingClose(const std::string& code, std::size_t open);
[[nodiscard]] std::size_t matchingOpen(const std::string& code, std::size_t close);

// The identifier that ends just before `at` (white space between allowed).
[[nodiscard]] TextSpan identifierBefore(const std::string& code, std::size_t at);

// The innermost '(' that encloses `at` and follows the identifier `name`:
// where the call to `name` whose argument holds `at` opens.
[[nodiscard]] std::size_t enclosingCall(const std::string& code, std::size_t at, const std::string& name);

// The end (one past) of the unary expression starting at or after `from`:
// the divisor of `a / b`, which binds tighter than * and /.
[[nodiscard]] std::size_t unaryExpressionEnd(const std::string& code, std::size_t from);

// The end of the expression starting at `from`: the next ';' or ',' or
// unmatched closing bracket at depth 0.
[[nodiscard]] std::size_t expressionEnd(const std::string& code, std::size_t from);

[[nodiscard]] std::size_t skipSpace(const std::string& code, std::size_t from);

// `text` with each for-loop step written `++i` or `--i` turned into `i++`
// or `i--`, the same length, so every line stays and a column moves two
// places at most (the name's, when it stood after the operator). WebGL
// browsers accept the prefix form (ANGLE's loop rules do); glslang's
// GLSL ES 1.00 Appendix A check takes only the postfix one, and the two
// mean the same as a loop's step.
[[nodiscard]] std::string withPostfixLoopSteps(const std::string& text);

}  // namespace phongcheck::glsl_text
