#include "harness/validate/webgl_names.h"

#include "harness/validate/glsl_text.h"
#include "harness/validate/source_place.h"

#include <fmt/format.h>

#include <cctype>
#include <string_view>

namespace phongcheck {
namespace {

using glsl_text::identifierChar;

bool identifierStart(char c) { return identifierChar(c) && !std::isdigit(static_cast<unsigned char>(c)); }

}  // namespace

std::vector<Diagnostic> checkWebglNames(const PreparedSource& source, const WebglTarget& target) {
  std::vector<Diagnostic> out;
  const std::string code = glsl_text::codeOnly(source.text);
  // With the page's draw-buffers extension more outputs exist.
  const bool drawBuffers = target.enables("WEBGL_draw_buffers");
  SourcePlace place{source};
  for (std::size_t i = 0; i < code.size();) {
    // A number's digits and suffixes (1.0e5, 0x1F) are no identifier.
    if (std::isdigit(static_cast<unsigned char>(code[i])) || (code[i] == '.' && i + 1 < code.size() && std::isdigit(static_cast<unsigned char>(code[i + 1])))) {
      while (i < code.size() && (identifierChar(code[i]) || code[i] == '.')) ++i;
      continue;
    }
    if (!identifierStart(code[i])) {
      ++i;
      continue;
    }
    const std::size_t begin = i;
    while (i < code.size() && identifierChar(code[i])) ++i;
    const std::string_view name = std::string_view(code).substr(begin, i - begin);
    if (name.size() > kWebglMaxIdentifierLength) {
      out.push_back(place.at(begin, fmt::format("this identifier is {} characters long; WebGL allows at most {}", name.size(),
                                                kWebglMaxIdentifierLength)));
    } else if (name.starts_with("webgl_") || name.starts_with("_webgl_")) {
      out.push_back(place.at(begin, "'" + std::string(name) + "': WebGL reserves identifiers that start with webgl_ or _webgl_; rename it"));
    } else if (name == "gl_FragData" && !drawBuffers) {
      const std::size_t open = glsl_text::skipSpace(code, i);
      if (open < code.size() && code[open] == '[') {
        const std::size_t digits = glsl_text::skipSpace(code, open + 1);
        std::size_t end = digits;
        while (end < code.size() && std::isdigit(static_cast<unsigned char>(code[end]))) ++end;
        const std::string_view index = std::string_view(code).substr(digits, end - digits);
        if (!index.empty() && index.find_first_not_of('0') != std::string_view::npos && glsl_text::skipSpace(code, end) < code.size() &&
            code[glsl_text::skipSpace(code, end)] == ']')
          out.push_back(place.at(begin, "gl_FragData[" + std::string(index) +
                                            "]: WebGL 1 has only gl_FragData[0] unless the page enables WEBGL_draw_buffers; write gl_FragColor, or, if the page enables it, "
                                            "add it to phongcheck.toml: [webgl] extensions = [\"WEBGL_draw_buffers\"]"));
      }
    }
  }
  return out;
}

}  // namespace phongcheck
