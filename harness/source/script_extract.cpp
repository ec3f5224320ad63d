#include "harness/source/script_extract.h"

#include "harness/source/html_scan.h"
#include "harness/source/js_lexer.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

namespace phongcheck {
namespace {

// The text being built, with the file position of each of its lines.
struct Builder {
  std::string file;
  std::string text;
  std::vector<SourceLine> origins;
  bool atLineStart = true;
  void put(char c, int line, int column) {
    if (atLineStart) origins.push_back({file, line, column - 1});
    atLineStart = c == '\n';
    text += c;
  }
};

struct Located {
  std::string message;
  int line = 0;
  [[nodiscard]] bool failed() const { return !message.empty(); }
};

ExtractResult failed(Located why) {
  ExtractResult r;
  r.error = std::move(why.message);
  r.errorLine = why.line;
  return r;
}

bool isPunctuator(const JsLexer& lex, const JsToken& t, std::string_view p) {
  return t.kind == JsTokenKind::Punctuator && lex.text(t) == p;
}

// The value after NAME = or NAME: — string literals joined by +, in
// parentheses or not, a tagged template allowed — up to the end of the
// statement or property.
Located readValue(JsLexer& lex, std::string_view text, Builder& out) {
  bool expectPiece = true;
  while (true) {
    JsLexer ahead = lex;  // a token is taken (lex = ahead) only once it belongs to the value
    const JsToken t = ahead.next();
    if (t.kind == JsTokenKind::End) {
      if (expectPiece && !ahead.error().empty()) return {ahead.error(), ahead.errorLine()};
      break;
    }
    if (expectPiece) {
      if (t.kind == JsTokenKind::Unclosed) return {"this string is not closed on its line (a missing quote?)", t.line};
      if (isPunctuator(lex, t, "(")) {
        lex = ahead;
        continue;
      }
      if (t.kind == JsTokenKind::String || t.kind == JsTokenKind::Template) {
        lex = ahead;
        int errorLine = t.line;
        const std::string e = decodeJsLiteral(text, t, [&](char c, int line, int column) { out.put(c, line, column); }, errorLine);
        if (!e.empty()) return {e, errorLine};
        expectPiece = false;
        continue;
      }
      if (t.kind == JsTokenKind::Identifier) {  // a tag (glsl`…`), or a variable we cannot evaluate
        lex = ahead;
        if (lex.peek().kind == JsTokenKind::Template) continue;
        return {"the shader text uses '" + std::string(lex.text(t)) + "', which phongcheck cannot evaluate; make it string literals", t.line};
      }
      return {"expected a string here", t.line};
    }
    if (isPunctuator(lex, t, "+")) {
      lex = ahead;
      expectPiece = true;
      continue;
    }
    if (isPunctuator(lex, t, ")")) {
      lex = ahead;
      continue;
    }
    if (isPunctuator(lex, t, ".")) {
      const JsToken method = ahead.next();
      if (method.kind == JsTokenKind::Identifier && ahead.text(method) == "join")
        return {"an array joined with .join() is not read yet; use + between strings", t.line};
    }
    break;  // ; , } or a new statement
  }
  if (out.text.empty()) return {"the shader text is empty", lex.position().line};
  return {};
}

struct Selector {
  std::string owner, name;
  int occurrence = 1;
};

constexpr int kMaxOccurrence = 100000;

bool identifier(std::string_view s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (const char c : s)
    if (!isJsIdentifierChar(c)) return false;
  return true;
}

// "N" → N in [1, kMaxOccurrence], read without a conversion that can throw.
std::optional<int> occurrenceOf(std::string_view digits) {
  if (digits.empty() || digits.size() > 6) return std::nullopt;
  int n = 0;
  for (const char c : digits) {
    if (c < '0' || c > '9') return std::nullopt;
    n = n * 10 + (c - '0');
  }
  if (n < 1 || n > kMaxOccurrence) return std::nullopt;
  return n;
}

std::optional<Selector> parseSelector(std::string_view text) {
  Selector s;
  if (const auto hash = text.find('#'); hash != std::string_view::npos) {
    const auto n = occurrenceOf(text.substr(hash + 1));
    if (!n) return std::nullopt;
    s.occurrence = *n;
    text = text.substr(0, hash);
  }
  if (const auto dot = text.find('.'); dot != std::string_view::npos) {
    s.owner = std::string(text.substr(0, dot));
    text = text.substr(dot + 1);
    if (!identifier(s.owner)) return std::nullopt;
  }
  if (!identifier(text)) return std::nullopt;
  s.name = std::string(text);
  return s;
}

// Where each owner's body begins: its first "function OWNER", "class
// OWNER" or "OWNER = function". Extraction and discovery both count
// occurrences from there, so a selector discovery writes names the same
// assignment when extracted.
std::map<std::string, std::size_t, std::less<>> ownerStarts(std::string_view text) {
  std::map<std::string, std::size_t, std::less<>> starts;
  JsLexer lex(text);
  JsToken before, previous;
  for (JsToken t = lex.next(); t.kind != JsTokenKind::End; before = previous, previous = t, t = lex.next()) {
    if (t.kind != JsTokenKind::Identifier) continue;
    if (previous.kind == JsTokenKind::Identifier && (lex.text(previous) == "function" || lex.text(previous) == "class"))
      starts.try_emplace(std::string(lex.text(t)), previous.begin);
    else if (lex.text(t) == "function" && isPunctuator(lex, previous, "=") && before.kind == JsTokenKind::Identifier)
      starts.try_emplace(std::string(lex.text(before)), before.begin);
  }
  return starts;
}

bool assigns(const JsLexer& lex) {
  const JsToken t = lex.peek();
  return isPunctuator(lex, t, "=") || isPunctuator(lex, t, ":");
}

// Leaves `lex` after the `occurrence`-th "NAME =" or "NAME:" at or after `from`.
bool findAssignment(JsLexer& lex, const Selector& sel, std::size_t from) {
  int seen = 0;
  for (JsToken t = lex.next(); t.kind != JsTokenKind::End; t = lex.next()) {
    if (t.kind != JsTokenKind::Identifier || t.begin < from || lex.text(t) != sel.name || !assigns(lex)) continue;
    if (++seen == sel.occurrence) {
      lex.next();  // = or :
      return true;
    }
  }
  return false;
}

std::shared_ptr<const std::vector<std::string>> linesOf(std::string_view text) {
  auto lines = std::make_shared<std::vector<std::string>>();
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    lines->emplace_back(text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return lines;
}

ShaderSource finish(Builder& b, const std::string& file, std::shared_ptr<const std::vector<std::string>> lines) {
  ShaderSource s;
  s.file = file;
  s.text = std::move(b.text);
  s.lineOrigins = std::move(b.origins);
  s.fileLines = std::move(lines);
  return s;
}

// "vertex", "fragment[2]": a script by type and order; anything else an id.
struct HtmlSelector {
  std::string type;  // "vertex" or "fragment"; empty: by id
  std::string id;
  int occurrence = 1;
};

std::optional<HtmlSelector> parseHtmlSelector(std::string_view text) {
  for (const std::string_view type : {"vertex", "fragment"}) {
    if (text.substr(0, type.size()) != type) continue;
    const std::string_view rest = text.substr(type.size());
    if (rest.empty()) return HtmlSelector{std::string(type), "", 1};
    if (rest.front() == '[' && rest.back() == ']') {
      const auto n = occurrenceOf(rest.substr(1, rest.size() - 2));
      if (!n) return std::nullopt;
      return HtmlSelector{std::string(type), "", *n};
    }
  }
  if (text.empty()) return std::nullopt;
  return HtmlSelector{"", std::string(text), 1};
}

// "vertex" or "fragment" from type="x-shader/x-vertex" (any case), else empty.
std::string shaderTypeOf(const HtmlScript& script) {
  std::string type = script.attribute("type");
  for (char& c : type) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (type.find("x-shader/x-vertex") != std::string::npos) return "vertex";
  if (type.find("x-shader/x-fragment") != std::string::npos) return "fragment";
  return {};
}

ExtractResult scriptText(const std::string& file, std::string_view text, const HtmlScript& script,
                         std::shared_ptr<const std::vector<std::string>> lines) {
  if (!script.closed) return failed({"this <script> is never closed", script.tagLine});
  Builder b{file};
  int line = script.textLine, column = script.textColumn;
  for (std::size_t i = script.textBegin; i < script.textEnd; ++i) {
    b.put(text[i], line, column);
    if (text[i] == '\n') ++line, column = 1;
    else ++column;
  }
  if (b.text.find_first_not_of(" \t\r\n") == std::string::npos) return failed({"this <script> is empty", script.tagLine});
  ExtractResult r;
  r.source = finish(b, file, std::move(lines));
  return r;
}

}  // namespace

std::string selectorProblem(const std::string& path, const std::string& selector) {
  const bool html = path.size() >= 4 && (path.ends_with(".html") || path.ends_with(".htm"));
  if (html ? parseHtmlSelector(selector).has_value() : parseSelector(selector).has_value()) return {};
  if (html) return "'" + selector + "' is not a <script> id, vertex, fragment, or vertex[N] with N from 1 to " + std::to_string(kMaxOccurrence);
  return "'" + selector + "' is not a variable name (NAME, OWNER.NAME, or NAME#N for the N-th, N from 1 to " +
         std::to_string(kMaxOccurrence) + ")";
}

ExtractResult extractFromJavaScript(const std::string& file, const std::string& text, const std::string& selectorText) {
  const auto sel = parseSelector(selectorText);
  if (!sel) return failed({selectorProblem(file, selectorText), 0});
  std::size_t from = 0;
  if (!sel->owner.empty()) {
    const auto starts = ownerStarts(text);
    const auto start = starts.find(sel->owner);
    if (start == starts.end()) return failed({"no function or class named '" + sel->owner + "'", 0});
    from = start->second;
  }
  JsLexer lex(text);
  if (!findAssignment(lex, *sel, from)) {
    if (!lex.error().empty()) return failed({lex.error() + "; the script cannot be read past it", lex.errorLine()});
    return failed({"no assignment to '" + selectorText + "' (looked for " + sel->name + " = … or " + sel->name + ": …" +
                       (sel->owner.empty() ? "" : " after " + sel->owner) + ")",
                   0});
  }
  Builder b{file};
  if (auto e = readValue(lex, text, b); e.failed()) return failed(e);
  ExtractResult r;
  r.source = finish(b, file, linesOf(text));
  return r;
}

std::vector<FoundShader> findShadersInJavaScript(const std::string& file, const std::string& text) {
  std::vector<FoundShader> found;
  std::map<std::string, std::vector<std::size_t>> assignments;  // where each name is assigned, in order
  const auto starts = ownerStarts(text);
  std::string owner;
  const auto lines = linesOf(text);
  JsLexer lex(text);
  JsToken previous;
  for (JsToken t = lex.next(); t.kind != JsTokenKind::End; previous = t, t = lex.next()) {
    if (t.kind != JsTokenKind::Identifier) continue;
    const std::string word(lex.text(t));
    if (previous.kind == JsTokenKind::Identifier && (lex.text(previous) == "function" || lex.text(previous) == "class")) owner = word;
    if (!assigns(lex)) continue;
    auto& at = assignments[word];
    at.push_back(t.begin);
    JsLexer probe = lex;
    const int line = probe.next().line;
    Builder value{file};
    if (readValue(probe, text, value).failed() || value.text.find("void main") == std::string::npos) continue;
    // The occurrence as extraction counts it: assignments to the name from the owner's start on.
    const auto start = owner.empty() ? starts.end() : starts.find(owner);
    const std::size_t from = start == starts.end() ? 0 : start->second;
    const auto n = at.end() - std::lower_bound(at.begin(), at.end(), from);
    std::string selector = owner.empty() ? word : owner + "." + word;
    if (n > 1) selector += "#" + std::to_string(n);
    found.push_back({selector, finish(value, file, lines), line});
    lex = probe;
    t = JsToken{};  // the value's last token is not a word that names an owner
  }
  return found;
}

std::vector<FoundShader> findShadersInHtml(const std::string& file, const std::string& text) {
  std::vector<FoundShader> found;
  std::map<std::string, int> perType, perId;
  const auto lines = linesOf(text);
  const auto scripts = scriptsOf(text);
  for (const auto& script : scripts) ++perId[script.attribute("id")];
  for (const auto& script : scripts) {
    const std::string type = shaderTypeOf(script);
    if (type.empty()) continue;
    const int n = ++perType[type];
    auto extracted = scriptText(file, text, script, lines);
    if (!extracted.error.empty()) continue;
    // By id only where the id names this script alone: a repeated id, or one
    // that reads as a type selector ("vertex", "fragment[2]"), would make
    // extraction take another script. Otherwise by type and order.
    const std::string id = script.attribute("id");
    const auto asSelector = parseHtmlSelector(id);
    const bool byId = !id.empty() && perId[id] == 1 && asSelector && asSelector->type.empty();
    found.push_back({byId ? id : type + "[" + std::to_string(n) + "]", std::move(extracted.source), script.textLine});
  }
  return found;
}

ExtractResult extractFromHtml(const std::string& file, const std::string& text, const std::string& selectorText) {
  const auto sel = parseHtmlSelector(selectorText);
  if (!sel) return failed({selectorProblem(file, selectorText), 0});
  int seen = 0;
  for (const auto& script : scriptsOf(text)) {
    const bool match = sel->type.empty() ? script.attributes.count("id") && script.attribute("id") == sel->id
                                         : shaderTypeOf(script) == sel->type && ++seen == sel->occurrence;
    if (match) return scriptText(file, text, script, linesOf(text));
  }
  return failed({"no <script> " + (sel->type.empty() ? "with id \"" + sel->id + "\""
                                                     : "of type x-shader/x-" + sel->type + " number " + std::to_string(sel->occurrence)),
                 0});
}

}  // namespace phongcheck
