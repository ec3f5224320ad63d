#include "harness/source/script_extract.h"

#include <cctype>
#include <functional>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <vector>

namespace phongcheck {
namespace {

bool identChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '$'; }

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

// A cursor over the file that knows its line and column.
struct Cursor {
  std::reference_wrapper<const std::string> text;  // assignable, so a probe can be copied back
  std::size_t i = 0;
  int line = 1, column = 1;
  [[nodiscard]] const std::string& s() const { return text.get(); }
  [[nodiscard]] bool done() const { return i >= s().size(); }
  [[nodiscard]] char peek(std::size_t ahead = 0) const { return i + ahead < s().size() ? s()[i + ahead] : '\0'; }
  char next() {
    const char c = s()[i++];
    if (c == '\n') ++line, column = 1;
    else ++column;
    return c;
  }
  // White space and comments; false at an unterminated /* comment.
  bool skipBlank() {
    while (!done()) {
      if (std::isspace(static_cast<unsigned char>(peek()))) next();
      else if (peek() == '/' && peek(1) == '/') while (!done() && peek() != '\n') next();
      else if (peek() == '/' && peek(1) == '*') {
        next(), next();
        while (!done() && !(peek() == '*' && peek(1) == '/')) next();
        if (done()) return false;
        next(), next();
      } else break;
    }
    return true;
  }
};

// An error found at a line: kept as "line|message" until finish() splits it.
std::string at(const std::string& /*file*/, int line, const std::string& message) {
  return std::to_string(line) + "|" + message;
}

ExtractResult failed(const std::string& located) {
  ExtractResult r;
  const auto bar = located.find('|');
  if (bar == std::string::npos || located.find_first_not_of("0123456789") != bar) {
    r.error = located;
  } else {
    r.errorLine = std::stoi(located.substr(0, bar));
    r.error = located.substr(bar + 1);
  }
  return r;
}

// One string literal at the cursor ('…', "…" or `…`), appended to `out`.
// When only skipping past it (`evaluate` false), a template's ${…} is
// stepped over rather than refused.
std::string readLiteral(Cursor& c, Builder& out, bool evaluate = true) {
  const char quote = c.next();
  const int startLine = c.line;
  while (!c.done()) {
    const int line = c.line, column = c.column;
    char ch = c.next();
    if (ch == quote) return {};
    if (ch == '\n' && quote != '`') return at(out.file, startLine, "this string is not closed on its line (a missing quote?)");
    if (quote == '`' && ch == '$' && c.peek() == '{') {
      if (evaluate) return at(out.file, line, "the template uses a ${…} substitution, which phongcheck cannot evaluate; write the text out");
      for (int depth = 0; !c.done();) {
        const char inner = c.next();
        if (inner == '{') ++depth;
        if (inner == '}' && --depth == 0) break;
      }
      continue;
    }
    if (ch == '\\') {
      if (c.done()) break;
      const char e = c.next();
      switch (e) {
        case 'n': ch = '\n'; break;
        case 't': ch = '\t'; break;
        case 'r': continue;
        case '\n': continue;  // a line continuation
        case '0': ch = '\0'; break;
        default: ch = e; break;  // \' \" \\ \` and the rest stand for themselves
      }
    }
    out.put(ch, line, column);
  }
  return at(out.file, startLine, "this string is never closed");
}

// The value after NAME = or NAME: — string literals joined by +, a tagged
// template allowed — up to the end of the statement or property.
std::string readValue(Cursor& c, Builder& out) {
  bool expectPiece = true;
  while (true) {
    if (!c.skipBlank()) return at(out.file, c.line, "a /* comment is never closed");
    if (c.done()) break;
    const char ch = c.peek();
    if (expectPiece) {
      if (ch == '(') { c.next(); continue; }
      if (ch == '\'' || ch == '"' || ch == '`') {
        if (auto e = readLiteral(c, out); !e.empty()) return e;
        expectPiece = false;
        continue;
      }
      if (identChar(ch)) {  // a tag (glsl`…`), or a variable we cannot evaluate
        const int line = c.line;
        std::string word;
        while (identChar(c.peek())) word += c.next();
        if (c.peek() == '`') continue;
        return at(out.file, line, "the shader text uses '" + word + "', which phongcheck cannot evaluate; make it string literals");
      }
      return at(out.file, c.line, "expected a string here");
    }
    if (ch == '+') { c.next(); expectPiece = true; continue; }
    if (ch == ')') { c.next(); continue; }
    if (ch == '.' && c.s().compare(c.i, 5, ".join") == 0) return at(out.file, c.line, "an array joined with .join() is not read yet; use + between strings");
    break;  // ; , } or a new statement
  }
  if (out.text.empty()) return at(out.file, c.line, "the shader text is empty");
  return {};
}

struct Selector {
  std::string owner, name;
  int occurrence = 1;
};

std::optional<Selector> parseSelector(const std::string& text) {
  static const std::regex form(R"(^(?:([A-Za-z_$][\w$]*)\.)?([A-Za-z_$][\w$]*)(?:#(\d+))?$)");
  std::smatch m;
  if (!std::regex_match(text, m, form)) return std::nullopt;
  return Selector{m[1], m[2], m[3].matched ? std::stoi(m[3]) : 1};
}

// Where the owner's body begins: "function OWNER", "class OWNER",
// "OWNER = function", "OWNER.prototype".
std::optional<std::size_t> ownerStart(const std::string& text, const std::string& owner) {
  const std::regex pattern("(function\\s+" + owner + "\\b|class\\s+" + owner + "\\b|\\b" + owner + "\\s*=\\s*function\\b)");
  std::smatch m;
  if (!std::regex_search(text, m, pattern)) return std::nullopt;
  return std::size_t(m.position(0));
}

// Walks the file as tokens (skipping strings and comments) and stops after
// the `occurrence`-th "NAME =" or "NAME:" at or after `from`.
bool findAssignment(Cursor& c, const Selector& sel, std::size_t from) {
  int seen = 0;
  while (c.skipBlank() && !c.done()) {
    const char ch = c.peek();
    if (ch == '\'' || ch == '"' || ch == '`') {
      Builder ignored;
      (void)readLiteral(c, ignored, false);  // a broken string elsewhere is not this one's problem
      continue;
    }
    if (!identChar(ch)) { c.next(); continue; }
    const bool wordStart = c.i == 0 || !identChar(c.s()[c.i - 1]);
    const std::size_t start = c.i;
    std::string word;
    while (identChar(c.peek())) word += c.next();
    if (!wordStart || word != sel.name || start < from) continue;
    if (!c.skipBlank()) return false;
    const bool assigns = (c.peek() == '=' && c.peek(1) != '=') || c.peek() == ':';
    if (assigns && ++seen == sel.occurrence) {
      c.next();
      return true;
    }
  }
  return false;
}

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

ExtractResult finish(Builder& b, const std::string& file, const std::string& text) {
  ExtractResult r;
  r.source.file = file;
  r.source.text = std::move(b.text);
  r.source.lineOrigins = std::move(b.origins);
  r.source.fileLines = linesOf(text);
  return r;
}

}  // namespace

ExtractResult extractFromJavaScript(const std::string& file, const std::string& text, const std::string& selectorText) {
  const auto sel = parseSelector(selectorText);
  if (!sel) return failed("'" + selectorText + "' is not a variable name (NAME, OWNER.NAME, or NAME#2 for the second)");
  std::size_t from = 0;
  if (!sel->owner.empty()) {
    const auto start = ownerStart(text, sel->owner);
    if (!start) return failed("no function or class named '" + sel->owner + "'");
    from = *start;
  }
  Cursor c{text};
  if (!findAssignment(c, *sel, from)) {
    return failed("no assignment to '" + selectorText + "' (looked for " + sel->name + " = … or " + sel->name + ": …" +
                  (sel->owner.empty() ? "" : " after " + sel->owner) + ")");
  }
  Builder b{file};
  if (auto e = readValue(c, b); !e.empty()) return failed(e);
  return finish(b, file, text);
}

std::vector<FoundShader> findShadersInJavaScript(const std::string& file, const std::string& text) {
  std::vector<FoundShader> found;
  std::map<std::string, int> seen;
  std::string owner, previousWord;
  Cursor c{text};
  while (c.skipBlank() && !c.done()) {
    const char ch = c.peek();
    if (ch == '\'' || ch == '"' || ch == '`') {
      Builder ignored;
      (void)readLiteral(c, ignored, false);
      continue;
    }
    if (!identChar(ch)) { c.next(); continue; }
    std::string word;
    while (identChar(c.peek())) word += c.next();
    if (previousWord == "function" || previousWord == "class") owner = word;
    previousWord = word;
    Cursor probe = c;
    if (!probe.skipBlank()) break;
    const bool assigns = (probe.peek() == '=' && probe.peek(1) != '=') || probe.peek() == ':';
    if (!assigns) continue;
    probe.next();
    const int line = probe.line;
    Builder value{file};
    if (!readValue(probe, value).empty() || value.text.find("void main") == std::string::npos) continue;
    std::string selector = owner.empty() ? word : owner + "." + word;
    const int n = ++seen[selector];
    if (n > 1) selector += "#" + std::to_string(n);
    found.push_back({selector, finish(value, file, text).source, line});
    c = probe;
  }
  return found;
}

std::vector<FoundShader> findShadersInHtml(const std::string& file, const std::string& text) {
  std::vector<FoundShader> found;
  static const std::regex tag(R"(<script\b([^>]*)>)", std::regex::icase);
  static const std::regex idAttr(R"(\bid\s*=\s*["']([^"']*)["'])", std::regex::icase);
  static const std::regex typeAttr(R"(\btype\s*=\s*["']x-shader/x-(vertex|fragment)["'])", std::regex::icase);
  std::map<std::string, int> perType;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), tag); it != std::sregex_iterator(); ++it) {
    const std::string attributes = (*it)[1];
    std::smatch id, type;
    if (!std::regex_search(attributes, type, typeAttr)) continue;
    const int n = ++perType[type[1]];
    const std::string selector = std::regex_search(attributes, id, idAttr) ? id[1].str() : type[1].str() + "[" + std::to_string(n) + "]";
    const auto extracted = extractFromHtml(file, text, selector);
    if (extracted.error.empty()) {
      const int line = extracted.source.lineOrigins.front().line;
      found.push_back({selector, std::move(extracted.source), line});
    }
  }
  return found;
}

ExtractResult extractFromHtml(const std::string& file, const std::string& text, const std::string& selector) {
  static const std::regex tag(R"(<script\b([^>]*)>)", std::regex::icase);
  static const std::regex idAttr(R"(\bid\s*=\s*["']([^"']*)["'])", std::regex::icase);
  static const std::regex typeAttr(R"(\btype\s*=\s*["']([^"']*)["'])", std::regex::icase);
  static const std::regex byType(R"(^(vertex|fragment)(?:\[(\d+)\])?$)");
  std::smatch kind;
  const bool wantType = std::regex_match(selector, kind, byType);
  int wanted = wantType && kind[2].matched ? std::stoi(kind[2]) : 1, seen = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), tag); it != std::sregex_iterator(); ++it) {
    const std::string attributes = (*it)[1];
    std::smatch id, type;
    const bool hasId = std::regex_search(attributes, id, idAttr);
    const bool hasType = std::regex_search(attributes, type, typeAttr);
    const bool match = wantType ? hasType && type[1].str().find("x-shader/x-" + kind[1].str()) != std::string::npos
                                : hasId && id[1] == selector;
    if (!match || (wantType && ++seen != wanted)) continue;
    const std::size_t begin = std::size_t(it->position(0) + it->length(0));
    const std::size_t end = text.find("</script", begin);
    Cursor c{text};
    while (c.i < begin) c.next();
    const int tagLine = c.line;
    if (end == std::string::npos) return failed(at(file, tagLine, "this <script> is never closed"));
    Builder b{file};
    while (c.i < end) {
      const int line = c.line, column = c.column;
      b.put(c.next(), line, column);
    }
    if (b.text.find_first_not_of(" \t\r\n") == std::string::npos) return failed(at(file, tagLine, "this <script> is empty"));
    return finish(b, file, text);
  }
  return failed("no <script> " + (wantType ? "of type x-shader/x-" + kind[1].str() + " number " + std::to_string(wanted)
                                          : "with id \"" + selector + "\""));
}

}  // namespace phongcheck
