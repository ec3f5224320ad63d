#include "harness/source/js_strings.h"

#include <optional>
#include <tuple>

namespace phongcheck {
namespace {

using Builder = LineOriginWriter;

bool isPunctuator(const JsLexer& lex, const JsToken& t, std::string_view p) {
  return t.kind == JsTokenKind::Punctuator && lex.text(t) == p;
}

bool isLiteral(const JsToken& t) { return t.kind == JsTokenKind::String || t.kind == JsTokenKind::Template; }

struct Failure {
  std::string message;
  int line = 0;
};

std::optional<Failure> decode(std::string_view text, const JsToken& t, Builder& b) {
  int errorLine = t.line;
  const std::string e = decodeJsLiteral(text, t, [&](char c, int line, int column) { b.put(c, line, column); }, errorLine);
  if (e.empty()) return std::nullopt;
  return Failure{e, errorLine};
}

// After `[`: string literals separated by commas, `]`, then .join(SEP) —
// SEP a string literal, or nothing for JavaScript's ",". The separator's
// characters are put with the position of the separator itself.
std::optional<Failure> readJoinedArray(JsLexer& lex, std::string_view text, Builder& b) {
  std::vector<JsToken> items;
  while (true) {
    const JsToken t = lex.next();
    if (isPunctuator(lex, t, "]")) break;
    if (t.kind == JsTokenKind::Unclosed) return Failure{"this string is not closed on its line (a missing quote?)", t.line};
    if (!isLiteral(t)) return Failure{"this array holds something other than string literals, which phongcheck cannot evaluate", t.line};
    items.push_back(t);
    const JsToken after = lex.next();
    if (isPunctuator(lex, after, "]")) break;
    if (!isPunctuator(lex, after, ",")) return Failure{"expected , or ] after this string", after.line};
  }
  const JsToken dot = lex.next();
  const JsToken join = lex.next();
  const JsToken open = lex.next();
  if (!isPunctuator(lex, dot, ".") || join.kind != JsTokenKind::Identifier || lex.text(join) != "join" || !isPunctuator(lex, open, "("))
    return Failure{"an array of strings is read only when joined with .join(…)", dot.line};
  JsToken separator = lex.next();
  std::vector<std::tuple<char, int, int>> joiner;
  if (isLiteral(separator)) {
    int errorLine = separator.line;
    const std::string e = decodeJsLiteral(text, separator, [&](char c, int line, int column) { joiner.emplace_back(c, line, column); }, errorLine);
    if (!e.empty()) return Failure{e, errorLine};
    separator = lex.next();
  } else {
    joiner.emplace_back(',', open.line, open.column);
  }
  if (!isPunctuator(lex, separator, ")")) return Failure{"expected ) after the separator of .join(…)", separator.line};
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0)
      for (const auto& [c, line, column] : joiner) b.put(c, line, column);
    if (auto f = decode(text, items[i], b)) return f;
  }
  return std::nullopt;
}

}  // namespace

JsStrings readJsStrings(JsLexer& lex, std::string_view text, const std::string& file) {
  JsStrings out;
  Builder b{file, out.text, out.origins};
  auto fail = [&](std::string message, int line) {
    out = JsStrings{};
    out.error = std::move(message);
    out.errorLine = line;
    return out;
  };
  bool expectPiece = true;
  int depth = 0;  // parentheses opened inside the value
  while (true) {
    JsLexer ahead = lex;  // a token is taken (lex = ahead) only once it belongs to the value
    const JsToken t = ahead.next();
    if (t.kind == JsTokenKind::End) {
      if (expectPiece && !ahead.error().empty()) return fail(ahead.error(), ahead.errorLine());
      break;
    }
    if (expectPiece) {
      if (t.kind == JsTokenKind::Unclosed) return fail("this string is not closed on its line (a missing quote?)", t.line);
      lex = ahead;
      if (isPunctuator(lex, t, "(")) {
        ++depth;
        continue;
      }
      if (isLiteral(t)) {
        if (auto f = decode(text, t, b)) return fail(f->message, f->line);
      } else if (isPunctuator(lex, t, "[")) {
        if (auto f = readJoinedArray(lex, text, b)) return fail(f->message, f->line);
      } else if (t.kind == JsTokenKind::Identifier && lex.peek().kind == JsTokenKind::Template) {
        continue;  // a tag: glsl`…`
      } else if (t.kind == JsTokenKind::Identifier) {
        return fail("the shader text uses '" + std::string(lex.text(t)) + "', which phongcheck cannot evaluate; make it string literals", t.line);
      } else {
        return fail("expected a string here", t.line);
      }
      expectPiece = false;
      continue;
    }
    if (isPunctuator(lex, t, "+")) {
      lex = ahead;
      expectPiece = true;
      continue;
    }
    if (isPunctuator(lex, t, ")") && depth > 0) {
      lex = ahead;
      --depth;
      continue;
    }
    break;  // ; , ) } or a new statement
  }
  if (out.text.empty()) return fail("the shader text is empty", lex.position().line);
  return out;
}

}  // namespace phongcheck
