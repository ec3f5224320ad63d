// JavaScript read as tokens, the way a browser's scanner reads it, so that
// nothing inside a string, template, regular-expression literal or comment
// is taken for code (a `/'/g` in a bundle once hid every shader after it).
// Linear in the text: no backtracking, no recursion deeper than the nesting
// of templates inside `${…}`, which is bounded.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace phongcheck {

// Unclosed: a '…' or "…" string that its line ends; the lexer goes on at
// the next line (a broken string elsewhere is not the one being read).
enum class JsTokenKind { Identifier, String, Template, Regex, Number, Punctuator, Unclosed, End };

struct JsToken {
  JsTokenKind kind = JsTokenKind::End;
  std::size_t begin = 0, end = 0;  // byte range in the text
  int line = 1, column = 1;        // where it begins (1-based)
};

// A place in the text with its line and column.
struct JsPosition {
  std::size_t offset = 0;
  int line = 1, column = 1;
};

class JsLexer {
 public:
  explicit JsLexer(std::string_view text) : text_(text) {}

  // The next token; End at the end of the text, or where the text cannot be
  // read on (an unterminated comment, string or template: error() says so).
  JsToken next();
  // The token after the current position, without moving.
  [[nodiscard]] JsToken peek() const;

  [[nodiscard]] std::string_view text(const JsToken& t) const { return text_.substr(t.begin, t.end - t.begin); }
  [[nodiscard]] const std::string& error() const { return error_; }
  [[nodiscard]] int errorLine() const { return errorLine_; }
  [[nodiscard]] JsPosition position() const { return at_; }

 private:
  [[nodiscard]] bool done() const { return at_.offset >= text_.size(); }
  [[nodiscard]] char peekChar(std::size_t ahead = 0) const {
    return at_.offset + ahead < text_.size() ? text_[at_.offset + ahead] : '\0';
  }
  char advance();
  bool skipBlank();
  void fail(int line, std::string message);
  bool skipQuoted(char quote);
  bool skipTemplate(int depth);
  bool skipRegex();
  [[nodiscard]] bool regexAllowed() const;

  std::string_view text_;
  JsPosition at_;
  JsTokenKind lastKind_ = JsTokenKind::End;  // for / as division or regex
  std::string_view lastText_;
  std::string error_;
  int errorLine_ = 0;
};

[[nodiscard]] bool isJsIdentifierChar(char c);

// Decodes a string or template literal's body, every escape of the
// language resolved (\n \t \b \f \v \0, \xHH, \uHHHH, \u{H…}, octal, line
// continuations), calling put(byte, line, column) for each byte of its value
// with the position of the character that gave it. A template's ${…} is an
// error (nothing is evaluated). Returns the error, or empty; `errorLine`
// then says where.
template <typename Put>
std::string decodeJsLiteral(std::string_view text, const JsToken& literal, Put&& put, int& errorLine);

}  // namespace phongcheck

#include "harness/source/js_literal.inl"
