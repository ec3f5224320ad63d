// decodeJsLiteral, a template so that callers keep their own builders.
#pragma once

namespace phongcheck {
namespace js_detail {

inline int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// UTF-8 of a code point; a lone surrogate (as \uD800 gives) becomes U+FFFD.
inline std::string utf8Of(unsigned long cp) {
  if ((cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF) cp = 0xFFFD;
  std::string out;
  if (cp < 0x80) out += char(cp);
  else if (cp < 0x800) out += char(0xC0 | (cp >> 6)), out += char(0x80 | (cp & 0x3F));
  else if (cp < 0x10000) out += char(0xE0 | (cp >> 12)), out += char(0x80 | ((cp >> 6) & 0x3F)), out += char(0x80 | (cp & 0x3F));
  else
    out += char(0xF0 | (cp >> 18)), out += char(0x80 | ((cp >> 12) & 0x3F)), out += char(0x80 | ((cp >> 6) & 0x3F)),
        out += char(0x80 | (cp & 0x3F));
  return out;
}

}  // namespace js_detail

template <typename Put>
std::string decodeJsLiteral(std::string_view text, const JsToken& literal, Put&& put, int& errorLine) {
  const char quote = text[literal.begin];
  std::size_t i = literal.begin + 1;
  const std::size_t end = literal.end - 1;  // the closing quote
  int line = literal.line, column = literal.column + 1;
  auto step = [&]() {
    if (text[i] == '\n') ++line, column = 1;
    else ++column;
    ++i;
  };
  auto hexRun = [&](std::size_t from, std::size_t count, unsigned long& value) {
    value = 0;
    for (std::size_t k = 0; k < count; ++k) {
      const int h = from + k < end ? js_detail::hexValue(text[from + k]) : -1;
      if (h < 0) return false;
      value = value * 16 + unsigned(h);
    }
    return true;
  };
  while (i < end) {
    const int l = line, c = column;
    const char ch = text[i];
    errorLine = line;
    if (quote == '`' && ch == '$' && i + 1 < end && text[i + 1] == '{')
      return "the template uses a ${…} substitution, which phongcheck cannot evaluate; write the text out";
    if (ch != '\\') {
      put(ch == '\r' && quote == '`' ? '\n' : ch, l, c);  // a template's CR LF reads as LF
      if (ch == '\r' && quote == '`' && i + 1 < end && text[i + 1] == '\n') step();
      step();
      continue;
    }
    step();  // the backslash
    if (i >= end) break;
    const char e = text[i];
    std::string value;
    unsigned long cp = 0;
    switch (e) {
      case 'n': value = "\n"; break;
      case 't': value = "\t"; break;
      case 'b': value = "\b"; break;
      case 'f': value = "\f"; break;
      case 'v': value = "\v"; break;
      case 'r': break;  // a CR in shader text only moves columns; dropped
      case '\r':
        if (i + 1 < end && text[i + 1] == '\n') step();
        break;  // a line continuation
      case '\n': break;
      case 'x':
        if (!hexRun(i + 1, 2, cp)) return "a \\x escape needs two hex digits";
        value = js_detail::utf8Of(cp);
        step(), step();
        break;
      case 'u':
        if (i + 1 < end && text[i + 1] == '{') {
          std::size_t close = i + 2;
          while (close < end && text[close] != '}') ++close;
          if (close == end || close == i + 2 || close - (i + 2) > 6 || !hexRun(i + 2, close - (i + 2), cp))
            return "a \\u{…} escape needs 1 to 6 hex digits";
          while (i < close) step();
        } else {
          if (!hexRun(i + 1, 4, cp)) return "a \\u escape needs four hex digits";
          for (int k = 0; k < 4; ++k) step();
        }
        value = js_detail::utf8Of(cp);
        break;
      default:
        if (e >= '0' && e <= '7') {  // \0, or a legacy octal escape of up to three digits
          cp = unsigned(e - '0');
          for (int k = 0; k < 2 && i + 1 < end && text[i + 1] >= '0' && text[i + 1] <= '7' && cp * 8 + unsigned(text[i + 1] - '0') <= 0377; ++k) {
            step();
            cp = cp * 8 + unsigned(text[i] - '0');
          }
          value = js_detail::utf8Of(cp);
        } else {
          value = std::string(1, e);  // \' \" \\ \` and the rest stand for themselves
        }
    }
    step();
    for (const char v : value) put(v, l, c);
  }
  return {};
}

}  // namespace phongcheck
