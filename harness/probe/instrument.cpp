#include "harness/probe/instrument.h"

#include <regex>
#include <sstream>

namespace phongcheck {
namespace {

struct MainShape {
  std::size_t start = 0;  // where "void main" begins (declarations go here)
  std::size_t close = 0;  // main's closing brace
};

std::optional<MainShape> findMain(const std::string& text) {
  static const std::regex signature(R"(\bvoid\s+main\s*\(\s*(void)?\s*\)\s*\{)");
  std::smatch m;
  if (!std::regex_search(text, m, signature)) return std::nullopt;
  MainShape shape{std::size_t(m.position(0)), 0};
  int depth = 0;
  for (std::size_t i = std::size_t(m.position(0) + m.length(0)) - 1; i < text.size(); ++i) {
    if (text[i] == '{') ++depth;
    if (text[i] == '}' && --depth == 0) {
      shape.close = i;
      return shape;
    }
  }
  return std::nullopt;
}

// The end of the text's line that is the user's line `line` (through the
// line origins for a shader taken out of JavaScript or HTML).
std::optional<std::size_t> endOfUserLine(const ShaderSource& source, int line) {
  std::size_t at = 0;
  for (int i = 1;; ++i) {
    const int userLine = source.lineOrigins.empty() ? i : i <= int(source.lineOrigins.size()) ? source.lineOrigins[std::size_t(i) - 1].line : -1;
    const std::size_t eol = source.text.find('\n', at);
    if (userLine == line) return eol == std::string::npos ? source.text.size() : eol;
    if (eol == std::string::npos || userLine < 0) return std::nullopt;
    at = eol + 1;
  }
}

std::string asVec4(const std::string& type, const std::string& e) {
  if (type == "vec4") return "vec4(" + e + ")";
  if (type == "vec3") return "vec4(" + e + ", 0.0)";
  if (type == "vec2") return "vec4(" + e + ", 0.0, 0.0)";
  return "vec4(float(" + e + "), 0.0, 0.0, 0.0)";
}

bool es300(const std::string& text) {
  static const std::regex version300(R"(#\s*version\s+300)");
  return std::regex_search(text, version300);
}

// The fragment shader's colour output: gl_FragColor, or its `out vec4`.
std::string colourOutput(const std::string& fragment) {
  std::smatch m;
  static const std::regex output(R"(\bout\s+(?:\w+\s+)?vec4\s+(\w+)\s*;)");
  if (es300(fragment) && std::regex_search(fragment, m, output)) return m[1];
  return "gl_FragColor";
}

// Inserts `statement` at the probe site of `source` (no new line), and
// `declaration` where main begins.
bool insertAt(ShaderSource& source, std::optional<int> afterLine, const std::string& statement,
              const std::string& declaration, std::string& error) {
  const auto shape = findMain(source.text);
  if (!shape) {
    error = source.file + ": no void main() { … } with balanced braces found";
    return false;
  }
  std::size_t site = shape->close;
  if (afterLine) {
    const auto eol = endOfUserLine(source, *afterLine);
    if (!eol || *eol <= shape->start || *eol >= shape->close) {
      error = source.file + ":" + std::to_string(*afterLine) + ": not a line inside main(); give a line of main's body";
      return false;
    }
    site = *eol;
    // Before a // comment on that line, or the probe would be commented out.
    const std::size_t lineStart = source.text.rfind('\n', site == 0 ? 0 : site - 1);
    const std::size_t from = lineStart == std::string::npos ? 0 : lineStart + 1;
    if (const auto comment = source.text.find("//", from); comment != std::string::npos && comment < site) site = comment;
  }
  source.text.insert(site, " " + statement + " ");
  source.text.insert(shape->start, declaration);
  return true;
}

}  // namespace

std::optional<ShaderPair> instrumentForTypeQuery(const ShaderPair& pair, const ProbeSite& site, const std::string& glslType,
                                                 std::string& error) {
  ShaderPair out = pair;
  out.target = withoutLimits(pair.target);
  ShaderSource& target = site.stage == Stage::Vertex ? out.vertex : out.fragment;
  if (!insertAt(target, site.afterLine, glslType + " pc_probe_type = (" + site.expression + ");", "", error)) return std::nullopt;
  return out;
}

std::optional<ShaderPair> instrumentForProbe(const ShaderPair& pair, const ProbeSite& site, const std::string& glslType,
                                             std::string& error) {
  ShaderPair out = pair;
  out.target = withoutLimits(pair.target);
  const std::string value = asVec4(glslType, site.expression);
  const std::string colour = colourOutput(out.fragment.text);
  if (site.stage == Stage::Fragment) {
    // After the line, return: nothing later may overwrite the probe.
    const std::string statement = colour + " = " + value + ";" + (site.afterLine ? " return;" : "");
    if (!insertAt(out.fragment, site.afterLine, statement, "", error)) return std::nullopt;
    return out;
  }
  const bool modern = es300(out.vertex.text);
  // The vertex shader cannot return before gl_Position is written, so the
  // first pass through the line is kept: in a lamp loop that is lamp 0, as
  // the fragment probe's return keeps it.
  const std::string statement = "if (!pc_probed) { pc_probe = " + value + "; pc_probed = true; }";
  const std::string declarations = std::string(modern ? "out highp vec4 pc_probe; " : "varying highp vec4 pc_probe; ") + "bool pc_probed = false; ";
  if (!insertAt(out.vertex, site.afterLine, statement, declarations, error) ||
      !insertAt(out.fragment, std::nullopt, colour + " = pc_probe;", es300(out.fragment.text) ? "in highp vec4 pc_probe; " : "varying highp vec4 pc_probe; ", error)) {
    return std::nullopt;
  }
  return out;
}

std::vector<MainLine> linesOfMain(const ShaderSource& source) {
  static const std::regex mainSignature(R"(\bvoid\s+main\s*\()");
  std::vector<MainLine> out;
  std::istringstream in(source.text);
  std::string text;
  bool inMain = false;
  for (int i = 1; std::getline(in, text); ++i) {
    const int userLine = source.lineOrigins.empty() ? i : i <= int(source.lineOrigins.size()) ? source.lineOrigins[std::size_t(i) - 1].line : 0;
    if (std::regex_search(text, mainSignature)) {
      inMain = true;
      continue;
    }
    if (inMain) out.push_back({userLine, text.substr(0, text.find("//"))});
  }
  return out;
}

}  // namespace phongcheck
