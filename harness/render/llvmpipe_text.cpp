#include "harness/render/llvmpipe_text.h"

#include <cctype>
#include <string_view>

namespace phongcheck {
namespace {

bool wordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

bool intType(std::string_view word) { return word == "int" || word == "ivec2" || word == "ivec3" || word == "ivec4"; }

}  // namespace

std::string withHighpInts(const std::string& fragmentText) {
  const std::string& t = fragmentText;
  std::string out;
  out.reserve(t.size() + 24);
  bool inserted = false, lineStart = true;
  for (std::size_t i = 0; i < t.size();) {
    const char c = t[i];
    if (t.compare(i, 2, "//") == 0 || t.compare(i, 2, "/*") == 0) {  // comments as they are
      const bool block = t[i + 1] == '*';
      const std::size_t end = block ? t.find("*/", i + 2) : t.find('\n', i);
      const std::size_t stop = end == std::string::npos ? t.size() : end + (block ? 2 : 0);
      out.append(t, i, stop - i);
      i = stop;
      continue;
    }
    if (c == '\n') lineStart = true;
    if (c == '#' && lineStart) {  // a directive (#version, #extension …) as it is, to its line's end
      const std::size_t end = t.find('\n', i);
      const std::size_t stop = end == std::string::npos ? t.size() : end;
      out.append(t, i, stop - i);
      i = stop;
      continue;
    }
    if (!wordChar(c) || (i > 0 && wordChar(t[i - 1]))) {
      if (c != ' ' && c != '\t' && c != '\r' && c != '\n') lineStart = false;
      out += c;
      ++i;
      continue;
    }
    lineStart = false;
    // The default goes before the first declaration, on its line: every line keeps its number.
    if (!inserted) out += "precision highp int; ", inserted = true;
    std::size_t end = i;
    while (end < t.size() && wordChar(t[end])) ++end;
    const std::string_view word(t.data() + i, end - i);
    if (word == "mediump" || word == "lowp") {
      std::size_t next = end;
      while (next < t.size() && (t[next] == ' ' || t[next] == '\t')) ++next;
      std::size_t typeEnd = next;
      while (typeEnd < t.size() && wordChar(t[typeEnd])) ++typeEnd;
      if (intType(std::string_view(t.data() + next, typeEnd - next))) {
        out += "highp";
        i = end;
        continue;
      }
    }
    out.append(word);
    i = end;
  }
  return out;
}

}  // namespace phongcheck
