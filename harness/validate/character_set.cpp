#include "harness/validate/character_set.h"

#include <fmt/format.h>

#include <string_view>

namespace phongcheck {
namespace {

// The code point of the UTF-8 sequence at text[i] and its length; a byte
// that starts no valid sequence counts as itself, length 1.
std::pair<unsigned, std::size_t> codePointAt(std::string_view text, std::size_t i) {
  const auto lead = static_cast<unsigned char>(text[i]);
  const std::size_t length = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC0 ? 2 : 1;
  if (length == 1 || i + length > text.size()) return {lead, 1};
  unsigned cp = lead & (0x7F >> length);
  for (std::size_t k = 1; k < length; ++k) {
    const auto b = static_cast<unsigned char>(text[i + k]);
    if ((b & 0xC0) != 0x80) return {lead, 1};
    cp = (cp << 6) | (b & 0x3F);
  }
  return {cp, length};
}

bool inCharacterSet(unsigned char c) {
  if (c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r') return true;
  // Printable ASCII; quotes, '$', '@' and '`' are left to glslang, which
  // names them as the tokens they are. A backslash continues a line, as
  // browsers accept.
  return c >= 0x21 && c <= 0x7E;
}

std::string describe(unsigned cp, std::string_view bytes) {
  const std::size_t length = bytes.size();
  if (cp == 0xFEFF) return "a byte-order mark (U+FEFF); save the file as UTF-8 without a BOM";
  if (length == 1 && cp >= 0x80) return fmt::format("the byte 0x{:02X}", cp);
  if (cp < 0x20 || cp == 0x7F) return fmt::format("the control character U+{:04X}", cp);
  const std::string shown = cp >= 0xA0 ? "'" + std::string(bytes) + "' " : "";
  return fmt::format("{}(U+{:04X}); write identifiers in ASCII letters, digits and _", shown, cp);
}

}  // namespace

std::vector<Diagnostic> checkCharacterSet(const PreparedSource& source) {
  std::vector<Diagnostic> out;
  const std::string_view text = source.text;
  int line = 1;
  std::size_t lineStart = 0;
  bool flaggedThisLine = false;
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (c == '\n') {
      ++line, ++i, lineStart = i, flaggedThisLine = false;
      continue;
    }
    if (text.compare(i, 2, "//") == 0) {  // to the end of the line, any characters
      while (i < text.size() && text[i] != '\n') ++i;
      continue;
    }
    if (text.compare(i, 2, "/*") == 0) {
      const std::size_t end = text.find("*/", i + 2);
      const std::size_t stop = end == std::string_view::npos ? text.size() : end + 2;
      for (; i < stop; ++i)
        if (text[i] == '\n') ++line, lineStart = i + 1, flaggedThisLine = false;
      continue;
    }
    if (inCharacterSet(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    const auto [cp, length] = codePointAt(text, i);
    if (!flaggedThisLine) {
      const SourceLine where = source.map(line);
      const int column = int(i - lineStart) + 1 + where.columnOffset;
      out.push_back({where.file, where.line, column, Severity::Error,
                     "outside a comment, WebGL accepts only the GLSL ES character set (ASCII), not " + describe(cp, text.substr(i, length)),
                     "phongcheck"});
      flaggedThisLine = true;
    }
    i += length;
  }
  return out;
}

}  // namespace phongcheck
