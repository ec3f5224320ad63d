#include "harness/validate/glsl_text.h"

#include <cctype>

namespace phongcheck::glsl_text {

bool identifierChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

namespace {

bool space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

}  // namespace

std::string codeOnly(const std::string& text) {
  std::string code = text;
  bool lineStart = true;  // only white space so far on this line
  for (std::size_t i = 0; i < code.size();) {
    const char c = code[i];
    if (c == '\n') { lineStart = true; ++i; continue; }
    if (code.compare(i, 2, "//") == 0) {
      while (i < code.size() && code[i] != '\n') code[i++] = ' ';
      continue;
    }
    if (code.compare(i, 2, "/*") == 0) {
      const std::size_t end = code.find("*/", i + 2);
      const std::size_t stop = end == std::string::npos ? code.size() : end + 2;
      for (; i < stop; ++i)
        if (code[i] != '\n') code[i] = ' ';
      continue;
    }
    if (c == '#' && lineStart) {
      // A directive runs to the end of the line, and on past a trailing backslash.
      while (i < code.size() && code[i] != '\n') {
        if (code[i] == '\\' && i + 1 < code.size() && code[i + 1] == '\n') { code[i] = ' '; i += 2; continue; }
        code[i++] = ' ';
      }
      continue;
    }
    if (!space(c)) lineStart = false;
    ++i;
  }
  return code;
}

std::size_t offsetAt(const std::string& text, int line, int column) {
  if (line < 1 || column < 1) return kNoOffset;
  std::size_t at = 0;
  for (int l = 1; l < line; ++l) {
    at = text.find('\n', at);
    if (at == std::string::npos) return kNoOffset;
    ++at;
  }
  const std::size_t eol = text.find('\n', at);
  const std::size_t offset = at + std::size_t(column) - 1;
  if (offset >= (eol == std::string::npos ? text.size() : eol)) return kNoOffset;
  return offset;
}

std::size_t matchingClose(const std::string& code, std::size_t open) {
  if (open >= code.size()) return kNoOffset;
  const char o = code[open];
  const char c = o == '(' ? ')' : o == '[' ? ']' : o == '{' ? '}' : 0;
  if (c == 0) return kNoOffset;
  int depth = 0;
  for (std::size_t i = open; i < code.size(); ++i) {
    if (code[i] == o) ++depth;
    else if (code[i] == c && --depth == 0) return i;
  }
  return kNoOffset;
}

std::size_t matchingOpen(const std::string& code, std::size_t close) {
  if (close >= code.size()) return kNoOffset;
  const char c = code[close];
  const char o = c == ')' ? '(' : c == ']' ? '[' : c == '}' ? '{' : 0;
  if (o == 0) return kNoOffset;
  int depth = 0;
  for (std::size_t i = close + 1; i-- > 0;) {
    if (code[i] == c) ++depth;
    else if (code[i] == o && --depth == 0) return i;
  }
  return kNoOffset;
}

TextSpan identifierBefore(const std::string& code, std::size_t at) {
  std::size_t end = std::min(at, code.size());
  while (end > 0 && space(code[end - 1])) --end;
  std::size_t begin = end;
  while (begin > 0 && identifierChar(code[begin - 1])) --begin;
  if (begin == end || std::isdigit(static_cast<unsigned char>(code[begin]))) return {};
  return {begin, end};
}

std::size_t enclosingCall(const std::string& code, std::size_t at, const std::string& name) {
  int depth = 0;  // closers passed on the way out
  for (std::size_t i = std::min(at, code.size()); i-- > 0;) {
    const char c = code[i];
    if (c == ')' || c == ']' || c == '}') ++depth;
    else if (c == '(' || c == '[' || c == '{') {
      if (depth > 0) { --depth; continue; }
      if (c == '{') return kNoOffset;  // out of the statement: no such call
      if (c == '(') {
        const TextSpan id = identifierBefore(code, i);
        if (id.found() && code.compare(id.begin, id.end - id.begin, name) == 0 && id.end - id.begin == name.size()) return i;
      }
    } else if (c == ';' && depth == 0) {
      return kNoOffset;
    }
  }
  return kNoOffset;
}

std::size_t skipSpace(const std::string& code, std::size_t from) {
  while (from < code.size() && space(code[from])) ++from;
  return from;
}

std::size_t unaryExpressionEnd(const std::string& code, std::size_t from) {
  std::size_t i = skipSpace(code, from);
  // Prefix operators.
  for (;;) {
    if (code.compare(i, 2, "++") == 0 || code.compare(i, 2, "--") == 0) i = skipSpace(code, i + 2);
    else if (i < code.size() && (code[i] == '-' || code[i] == '+' || code[i] == '!' || code[i] == '~')) i = skipSpace(code, i + 1);
    else break;
  }
  if (i >= code.size()) return kNoOffset;
  // The primary: a bracketed expression, a number, or a name (a call or constructor when '(' follows).
  if (code[i] == '(') {
    i = matchingClose(code, i);
    if (i == kNoOffset) return kNoOffset;
    ++i;
  } else if (std::isdigit(static_cast<unsigned char>(code[i])) || code[i] == '.') {
    while (i < code.size() && (identifierChar(code[i]) || code[i] == '.' ||
                               ((code[i] == '+' || code[i] == '-') && (code[i - 1] == 'e' || code[i - 1] == 'E'))))
      ++i;
  } else if (identifierChar(code[i])) {
    while (i < code.size() && identifierChar(code[i])) ++i;
    const std::size_t next = skipSpace(code, i);
    if (next < code.size() && code[next] == '(') {
      i = matchingClose(code, next);
      if (i == kNoOffset) return kNoOffset;
      ++i;
    }
  } else {
    return kNoOffset;
  }
  // Postfix: .field, [index], ++ and --.
  for (;;) {
    const std::size_t next = skipSpace(code, i);
    if (next < code.size() && code[next] == '.' && next + 1 < code.size() && identifierChar(code[skipSpace(code, next + 1)])) {
      i = skipSpace(code, next + 1);
      while (i < code.size() && identifierChar(code[i])) ++i;
    } else if (next < code.size() && code[next] == '[') {
      i = matchingClose(code, next);
      if (i == kNoOffset) return kNoOffset;
      ++i;
    } else if (code.compare(next, 2, "++") == 0 || code.compare(next, 2, "--") == 0) {
      i = next + 2;
    } else {
      return i;
    }
  }
}

std::size_t expressionEnd(const std::string& code, std::size_t from) {
  int depth = 0;
  for (std::size_t i = from; i < code.size(); ++i) {
    const char c = code[i];
    if (c == '(' || c == '[' || c == '{') ++depth;
    else if (c == ')' || c == ']' || c == '}') {
      if (depth == 0) return i;
      --depth;
    } else if ((c == ';' || c == ',') && depth == 0) {
      return i;
    }
  }
  return kNoOffset;
}

std::string withPostfixLoopSteps(const std::string& text) {
  const std::string code = codeOnly(text);
  std::string out = text;
  for (std::size_t at = code.find("for"); at != std::string::npos; at = code.find("for", at + 3)) {
    if ((at > 0 && identifierChar(code[at - 1])) || (at + 3 < code.size() && identifierChar(code[at + 3]))) continue;
    const std::size_t open = skipSpace(code, at + 3);
    if (open >= code.size() || code[open] != '(') continue;
    const std::size_t close = matchingClose(code, open);
    if (close == kNoOffset) continue;
    // The step: after the header's second ';' at depth 0.
    std::size_t semicolons = 0, step = kNoOffset;
    int depth = 0;
    for (std::size_t i = open + 1; i < close && step == kNoOffset; ++i) {
      if (code[i] == '(' || code[i] == '[') ++depth;
      else if (code[i] == ')' || code[i] == ']') --depth;
      else if (code[i] == ';' && depth == 0 && ++semicolons == 2) step = i + 1;
    }
    if (step == kNoOffset) continue;
    const std::size_t op = skipSpace(code, step);
    if (op + 2 >= close || !(code.compare(op, 2, "++") == 0 || code.compare(op, 2, "--") == 0)) continue;
    std::size_t name = skipSpace(code, op + 2), end = name;
    while (end < close && identifierChar(code[end])) ++end;
    if (end == name || skipSpace(code, end) != close) continue;  // more than a name: left alone
    // "++i" → "i++", "++ i" → " i++", "++\n  i" → "\n  i++": the white space
    // first, as it was, then the name, then the operator, so the name and
    // every newline stay on their lines, two columns earlier at most.
    out.replace(op, end - op, text.substr(op + 2, name - op - 2) + text.substr(name, end - name) + text.substr(op, 2));
  }
  return out;
}

}  // namespace phongcheck::glsl_text
