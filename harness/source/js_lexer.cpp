#include "harness/source/js_lexer.h"

#include <array>
#include <cctype>

namespace phongcheck {
namespace {

// After these words an expression starts, so a `/` begins a regular expression.
constexpr std::array<std::string_view, 14> kBeforeExpression = {
    "return", "typeof", "instanceof", "in", "of", "new", "delete", "void", "throw", "case", "do", "else", "yield", "await"};

// Templates nest through ${ `…` }; deeper than this is not course code.
constexpr int kMaxTemplateDepth = 64;

}  // namespace

bool isJsIdentifierChar(char c) {
  // Bytes of non-ASCII letters count too: an identifier may hold them.
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '$' || static_cast<unsigned char>(c) >= 0x80;
}

char JsLexer::advance() {
  const char c = text_[at_.offset++];
  if (c == '\n') ++at_.line, at_.column = 1;
  else ++at_.column;
  return c;
}

void JsLexer::fail(int line, std::string message) {
  if (error_.empty()) error_ = std::move(message), errorLine_ = line;
  at_.offset = text_.size();
}

bool JsLexer::skipBlank() {
  while (!done()) {
    const char c = peekChar();
    if (std::isspace(static_cast<unsigned char>(c))) {
      advance();
    } else if (c == '/' && peekChar(1) == '/') {
      while (!done() && peekChar() != '\n') advance();
    } else if (c == '/' && peekChar(1) == '*') {
      const int line = at_.line;
      advance(), advance();
      while (!done() && !(peekChar() == '*' && peekChar(1) == '/')) advance();
      if (done()) {
        fail(line, "a /* comment is never closed");
        return false;
      }
      advance(), advance();
    } else if (c == '<' && peekChar(1) == '!' && peekChar(2) == '-' && peekChar(3) == '-') {
      while (!done() && peekChar() != '\n') advance();  // an HTML-like comment, as browsers read scripts
    } else {
      return true;
    }
  }
  return true;
}

// False when the line (or the text) ends before the closing quote; the
// position is then after that line's end.
bool JsLexer::skipQuoted(char quote) {
  advance();
  while (!done()) {
    const char c = advance();
    if (c == quote) return true;
    if (c == '\\') {
      if (!done()) advance();
      continue;
    }
    if (c == '\n') return false;
  }
  return false;
}

bool JsLexer::skipTemplate(int depth) {
  const int line = at_.line;
  if (depth > kMaxTemplateDepth) {
    fail(line, "templates nested more than " + std::to_string(kMaxTemplateDepth) + " deep");
    return false;
  }
  advance();  // the backtick
  while (!done()) {
    const char c = advance();
    if (c == '`') return true;
    if (c == '\\') {
      if (!done()) advance();
      continue;
    }
    if (c == '$' && peekChar() == '{') {
      advance();
      // The substitution is code: read it as tokens up to its closing brace.
      lastKind_ = JsTokenKind::Punctuator, lastText_ = "{";
      for (int braces = 0;;) {
        if (!skipBlank() || done()) break;
        const char d = peekChar();
        if (d == '}' && braces == 0) {
          advance();
          break;
        }
        if (d == '`') {
          if (!skipTemplate(depth + 1)) return false;
          lastKind_ = JsTokenKind::Template;
          continue;
        }
        const JsToken inner = next();
        if (inner.kind == JsTokenKind::End) break;
        const auto t = text(inner);
        if (t == "{") ++braces;
        if (t == "}") --braces;
      }
    }
  }
  fail(line, "this template is never closed");
  return false;
}

bool JsLexer::regexAllowed() const {
  switch (lastKind_) {
    case JsTokenKind::Number:
    case JsTokenKind::String:
    case JsTokenKind::Template:
    case JsTokenKind::Regex:
    case JsTokenKind::Unclosed: return false;
    case JsTokenKind::Identifier:
      for (const auto word : kBeforeExpression)
        if (lastText_ == word) return true;
      return false;
    case JsTokenKind::Punctuator: return lastText_ != ")" && lastText_ != "]" && lastText_ != "}";
    case JsTokenKind::End: return true;
  }
  return true;
}

// A regular-expression literal: to the first / outside a class and not
// escaped, on one line; then its flags. False (nothing consumed) when the
// line ends first: then the / was division after all.
bool JsLexer::skipRegex() {
  const JsPosition start = at_;
  advance();
  bool inClass = false;
  while (!done()) {
    const char c = peekChar();
    if (c == '\n') break;
    advance();
    if (c == '\\') {
      if (!done() && peekChar() != '\n') advance();
    } else if (c == '[') {
      inClass = true;
    } else if (c == ']') {
      inClass = false;
    } else if (c == '/' && !inClass) {
      while (!done() && isJsIdentifierChar(peekChar())) advance();
      return true;
    }
  }
  at_ = start;
  return false;
}

JsToken JsLexer::next() {
  JsToken t;
  if (!skipBlank() || done()) {
    t.begin = t.end = at_.offset;
    t.line = at_.line, t.column = at_.column;
    return t;
  }
  t.begin = at_.offset, t.line = at_.line, t.column = at_.column;
  const char c = peekChar();
  if (c == '\'' || c == '"') {
    t.kind = skipQuoted(c) ? JsTokenKind::String : JsTokenKind::Unclosed;
  } else if (c == '`') {
    t.kind = skipTemplate(0) ? JsTokenKind::Template : JsTokenKind::End;
  } else if (std::isdigit(static_cast<unsigned char>(c)) || (c == '.' && std::isdigit(static_cast<unsigned char>(peekChar(1))))) {
    t.kind = JsTokenKind::Number;
    while (!done() && (isJsIdentifierChar(peekChar()) || peekChar() == '.')) advance();
  } else if (isJsIdentifierChar(c)) {
    t.kind = JsTokenKind::Identifier;
    while (!done() && isJsIdentifierChar(peekChar())) advance();
  } else if (c == '/' && regexAllowed() && skipRegex()) {
    t.kind = JsTokenKind::Regex;
  } else {
    t.kind = JsTokenKind::Punctuator;
    // Only the punctuators whose length matters here: == and === are not assignments, => is not one either.
    if ((c == '=' || c == '!') && peekChar(1) == '=') {
      advance(), advance();
      if (peekChar() == '=') advance();
    } else if (c == '=' && peekChar(1) == '>') {
      advance(), advance();
    } else {
      advance();
    }
  }
  t.end = at_.offset;
  if (t.kind == JsTokenKind::End) t.begin = t.end;
  lastKind_ = t.kind;
  lastText_ = text(t);
  return t;
}

JsToken JsLexer::peek() const {
  JsLexer copy = *this;
  return copy.next();
}

}  // namespace phongcheck
