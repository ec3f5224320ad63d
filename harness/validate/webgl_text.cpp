#include "harness/validate/webgl_text.h"

#include "harness/validate/glsl_text.h"
#include "harness/validate/source_place.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string_view>
#include <utility>

namespace phongcheck {
namespace {

using glsl_text::identifierChar;

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v' || c == '\r'; }

// Where each preprocessor directive starts (its '#') and ends (its line
// break), outside comments.
std::vector<std::pair<std::size_t, std::size_t>> directives(const std::string& text) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  bool inBlock = false, lineStart = true;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inBlock) {
      if (c == '*' && i + 1 < text.size() && text[i + 1] == '/') inBlock = false, ++i;
      else if (c == '\n') lineStart = true;
      continue;
    }
    if (c == '\n') {
      lineStart = true;
    } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      inBlock = true, lineStart = false, ++i;
    } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if (c == '#' && lineStart) {
      std::size_t end = text.find('\n', i);
      out.emplace_back(i, end == std::string::npos ? text.size() : end);
      i = out.back().second - 1;
      lineStart = false;
    } else if (!isSpace(c)) {
      lineStart = false;
    }
  }
  return out;
}

struct Token {
  std::size_t begin = 0, end = 0;
  [[nodiscard]] bool found() const { return end > begin; }
};

// The next word of a directive at or after `from`, before `end`.
Token wordAt(const std::string& text, std::size_t from, std::size_t end) {
  while (from < end && isSpace(text[from])) ++from;
  std::size_t to = from;
  while (to < end && identifierChar(text[to])) ++to;
  return {from, to};
}

// The directive's name (`extension` in `#extension …`) and where it ends.
std::pair<std::string_view, std::size_t> directiveName(const std::string& text, std::size_t hash, std::size_t end) {
  const Token name = wordAt(text, hash + 1, end);
  return {std::string_view(text).substr(name.begin, name.end - name.begin), name.end};
}

void replaceToken(std::string& text, const std::string& from, const std::string& to, std::size_t begin, std::size_t end) {
  for (std::size_t at = text.find(from, begin); at != std::string::npos && at + from.size() <= end; at = text.find(from, at + from.size())) {
    const bool starts = at == 0 || !identifierChar(text[at - 1]);
    const bool ends = at + from.size() >= text.size() || !identifierChar(text[at + from.size()]);
    if (starts && ends) text.replace(at, from.size(), to);
  }
}

std::string extensionAdvice(const std::string& webgl) {
  return "if the page calls gl.getExtension('" + webgl + "'), add it to phongcheck.toml: [webgl] extensions = [\"" + webgl +
         "\"] (`check --extension " + webgl + "`)";
}

// The #extension directives, judged against what the page enables.
void gateExtensions(std::string& text, const std::vector<std::pair<std::size_t, std::size_t>>& lines, const WebglTarget& target,
                    SourcePlace& place, std::vector<Diagnostic>& out) {
  std::vector<std::string> undefined;  // GL_ macros of extensions the page leaves off
  for (const auto& [hash, end] : lines) {
    const auto [directive, afterName] = directiveName(text, hash, end);
    if (directive != "extension") continue;
    const Token name = wordAt(text, afterName, end);
    std::size_t colon = name.end;
    while (colon < end && isSpace(text[colon])) ++colon;
    const Token behaviour = wordAt(text, colon < end && text[colon] == ':' ? colon + 1 : end, end);
    if (!name.found() || !behaviour.found()) continue;  // glslang says what is malformed
    const std::string glslName = text.substr(name.begin, name.end - name.begin);
    const std::string how = text.substr(behaviour.begin, behaviour.end - behaviour.begin);
    if (glslName == "all") continue;
    const std::string webgl = webglExtensionName(glslName);
    const bool enabled = !webgl.empty() && target.enables(webgl);
    if (enabled && glslName != "GL_EXT_draw_buffers") continue;
    if (!enabled && how != "disable") {
      const Severity severity = how == "require" ? Severity::Error : Severity::Warning;
      std::string message = "#extension " + glslName + ": ";
      if (webgl.empty()) {
        message += "not a WebGL 1 extension; the browser " +
                   std::string(severity == Severity::Error ? "refuses to compile a shader that requires it" : "warns and ignores this line");
      } else {
        // What the page enables only the manifest says: the claim is conditional on it.
        message += "[webgl] extensions does not list " + webgl + ", so this is checked as if the page has not enabled " + webgl +
                   "; a browser then " +
                   (severity == Severity::Error ? "refuses this `require`" : "ignores this line, and what the extension adds is missing") +
                   "; " + extensionAdvice(webgl);
      }
      out.push_back(place.at(name.begin, std::move(message), severity));
    }
    if (!enabled && !webgl.empty()) undefined.push_back(glslName);
    for (std::size_t i = hash; i < end; ++i) text[i] = ' ';  // the browser's compiler goes on without it
  }
  // Its macro is defined only where the page enables it (XL_… has the same length and is defined nowhere).
  for (const auto& macro : undefined)
    for (const auto& [hash, end] : lines) replaceToken(text, macro, "X" + macro.substr(1), hash, end);
}

// What the browser's preprocessor warns about and glslang says nothing of:
// an unknown #pragma, and #extension after the code has begun.
void directiveWarnings(const std::string& text, const std::string& code, const std::vector<std::pair<std::size_t, std::size_t>>& lines,
                       SourcePlace& place, std::vector<Diagnostic>& out) {
  const std::size_t firstCode = code.find_first_not_of(" \t\r\n\f\v");
  for (const auto& [hash, end] : lines) {
    const auto [word, afterName] = directiveName(text, hash, end);
    if (word == "pragma") {
      const Token name = wordAt(text, afterName, end);
      const std::string pragma = text.substr(name.begin, name.end - name.begin);
      if (pragma != "optimize" && pragma != "debug" && pragma != "STDGL")
        out.push_back(place.at(name.found() ? name.begin : hash, "#pragma " + pragma + " is not one GLSL ES knows; the browser warns and ignores it",
                               Severity::Warning));
    } else if (word == "extension" && firstCode != std::string::npos && firstCode < hash) {
      out.push_back(place.at(hash, "#extension after the shader's first declaration; the browser warns: put every #extension line at the top",
                             Severity::Warning));
    }
  }
}

// A macro name with `__` is reserved: ANGLE warns, glslang's ES 1.00 refuses.
// The name is spelled with `_0` for glslang, everywhere, at the same length.
void renameDoubleUnderscoreMacros(std::string& text, const std::vector<std::pair<std::size_t, std::size_t>>& lines, SourcePlace& place,
                                  std::vector<Diagnostic>& out) {
  std::vector<std::pair<std::string, std::size_t>> names;
  for (const auto& [hash, end] : lines) {
    const auto [directive, afterName] = directiveName(text, hash, end);
    if (directive != "define") continue;
    const Token name = wordAt(text, afterName, end);
    const std::string macro = text.substr(name.begin, name.end - name.begin);
    if (macro.find("__") == std::string::npos || macro.starts_with("GL_") || macro == "__LINE__" || macro == "__FILE__" ||
        macro == "__VERSION__")
      continue;  // glslang and the browser both refuse to define those
    names.emplace_back(macro, name.begin);
  }
  for (const auto& [macro, at] : names) {
    out.push_back(place.at(at, "macro name " + macro + " holds two underscores in a row, which GLSL reserves; the browser warns and goes on",
                           Severity::Warning));
    std::string spelled = macro;
    for (std::size_t u = spelled.find("__"); u != std::string::npos; u = spelled.find("__", u + 2)) spelled[u + 1] = '0';
    replaceToken(text, macro, spelled, 0, text.size());
  }
}

// A decimal integer literal past 2^32 − 1: ANGLE warns "Integer overflow",
// glslang refuses it. glslang gets 00…01 (octal, the same length). A float
// literal past the largest float: ANGLE warns "Float overflow", glslang says nothing.
void literalWarnings(std::string& text, const std::string& code, SourcePlace& place, std::vector<Diagnostic>& out) {
  for (std::size_t i = 0; i < code.size(); ++i) {
    const bool digit = std::isdigit(static_cast<unsigned char>(code[i]));
    const bool point = code[i] == '.' && i + 1 < code.size() && std::isdigit(static_cast<unsigned char>(code[i + 1]));
    if (!digit && !point) continue;
    if (i > 0 && identifierChar(code[i - 1])) {  // the digits of a name: a_2
      while (i < code.size() && identifierChar(code[i])) ++i;
      continue;
    }
    std::size_t end = i;
    while (end < code.size() && std::isdigit(static_cast<unsigned char>(code[end]))) ++end;
    const bool fraction = end < code.size() && (code[end] == '.' || identifierChar(code[end]));
    if (fraction) {
      // 1.5e40: digits, a point, digits, an exponent with its sign.
      std::size_t literalEnd = end;
      if (literalEnd < code.size() && code[literalEnd] == '.') ++literalEnd;
      while (literalEnd < code.size() && std::isdigit(static_cast<unsigned char>(code[literalEnd]))) ++literalEnd;
      if (literalEnd < code.size() && (code[literalEnd] == 'e' || code[literalEnd] == 'E')) {
        ++literalEnd;
        if (literalEnd < code.size() && (code[literalEnd] == '+' || code[literalEnd] == '-')) ++literalEnd;
        while (literalEnd < code.size() && std::isdigit(static_cast<unsigned char>(code[literalEnd]))) ++literalEnd;
      }
      const std::string literal = code.substr(i, literalEnd - i);
      const double value = std::strtod(literal.c_str(), nullptr);
      if (!std::isfinite(value) || value > double(std::numeric_limits<float>::max()))
        out.push_back(place.at(i, "float literal " + literal + " is past the largest float (about 3.4e38); the browser warns (\"Float overflow\")",
                               Severity::Warning));
      i = std::max(literalEnd, i + 1) - 1;
      while (i + 1 < code.size() && identifierChar(code[i + 1])) ++i;  // a suffix or a hex literal's letters
      continue;
    }
    const std::string digits = code.substr(i, end - i);
    if (digits[0] != '0' && (digits.size() > 10 || (digits.size() == 10 && digits > "4294967295"))) {
      out.push_back(place.at(i, "integer literal " + digits + " is past 4294967295; the browser warns (\"Integer overflow\") and goes on",
                             Severity::Warning));
      text.replace(i, digits.size(), std::string(digits.size() - 1, '0') + "1");
    }
    i = end;
  }
}

// A backslash ending a line (outside comments) joins it to the next, as in
// ANGLE's preprocessor; the joined line is followed by as many empty lines
// as it took in, so every later line keeps its number.
std::string joinContinuedLines(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  bool inBlock = false, inLine = false;
  int owed = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inBlock) {
      if (c == '*' && i + 1 < text.size() && text[i + 1] == '/') inBlock = false, out += "*/", ++i;
      else out += c;
      continue;
    }
    if (!inLine && c == '/' && i + 1 < text.size() && (text[i + 1] == '*' || text[i + 1] == '/')) {
      (text[i + 1] == '*' ? inBlock : inLine) = true;
      out += c;
      out += text[++i];
      continue;
    }
    if (!inLine && c == '\\') {
      const std::size_t next = i + 1 < text.size() && text[i + 1] == '\r' ? i + 2 : i + 1;
      if (next < text.size() && text[next] == '\n') {
        ++owed;
        i = next;
        continue;
      }
    }
    if (c == '\n') {
      inLine = false;
      out += '\n';
      out.append(std::size_t(owed), '\n');
      owed = 0;
      continue;
    }
    out += c;
  }
  out.append(std::size_t(owed), '\n');
  return out;
}

// `#pragma STDGL invariant(all)` among the directives.
bool pragmaInvariantAll(const std::string& text, const std::vector<std::pair<std::size_t, std::size_t>>& lines) {
  for (const auto& [hash, end] : lines) {
    std::size_t at = hash + 1;
    std::vector<std::string_view> words;
    while (at < end && words.size() < 4) {
      const Token word = wordAt(text, at, end);
      if (word.found()) words.push_back(std::string_view(text).substr(word.begin, word.end - word.begin)), at = word.end;
      else ++at;  // '(' and ')'
    }
    if (words == std::vector<std::string_view>{"pragma", "STDGL", "invariant", "all"}) return true;
  }
  return false;
}

}  // namespace

std::string webglExtensionName(const std::string& glslName) {
  for (const auto& e : kShaderExtensions)
    if (glslName == e.glsl) return e.webgl;
  return "";
}

GlslangText webglTextForGlslang(const PreparedSource& source, const WebglTarget& target) {
  GlslangText out{source.text, {}, false};
  const auto lines = directives(source.text);
  out.invariantAll = pragmaInvariantAll(source.text, lines);
  if (source.esVersion != 100) return out;
  for (char& c : out.text)
    if (c == '\f' || c == '\v') c = ' ';  // white space in GLSL ES; glslang stops at them
  // Every rewrite below keeps the offsets (so one code-only copy serves them all) until the lines are joined.
  const std::string code = glsl_text::codeOnly(source.text);
  SourcePlace place{source};
  gateExtensions(out.text, lines, target, place, out.diagnostics);
  directiveWarnings(source.text, code, lines, place, out.diagnostics);
  renameDoubleUnderscoreMacros(out.text, lines, place, out.diagnostics);
  literalWarnings(out.text, code, place, out.diagnostics);
  out.text = glsl_text::withPostfixLoopSteps(joinContinuedLines(out.text));
  return out;
}

}  // namespace phongcheck
