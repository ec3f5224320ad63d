#include "harness/probe/instrument.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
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

// Every function definition at the top level: its name, where its return
// type begins, where its name is, and its closing brace. Scanned by hand,
// not with std::regex (which recurses per character of a long text).
struct FunctionShape {
  std::string name;
  std::size_t start = 0, nameAt = 0, close = 0;
};

std::vector<FunctionShape> findFunctions(const std::string& text) {
  std::vector<FunctionShape> out;
  auto word = [&](std::size_t end) {  // the identifier ending just before `end`, after spaces
    while (end > 0 && std::isspace(static_cast<unsigned char>(text[end - 1]))) --end;
    std::size_t begin = end;
    while (begin > 0 && (std::isalnum(static_cast<unsigned char>(text[begin - 1])) || text[begin - 1] == '_')) --begin;
    return std::pair{begin, end};
  };
  int depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '}') --depth;
    if (text[i] != '{' || depth++ != 0) continue;
    std::size_t back = i;
    while (back > 0 && std::isspace(static_cast<unsigned char>(text[back - 1]))) --back;
    if (back == 0 || text[back - 1] != ')') continue;  // a struct or a block, not a function
    const std::size_t open = text.rfind('(', back - 1);
    if (open == std::string::npos) continue;
    const auto [nameBegin, nameEnd] = word(open);
    const auto [typeBegin, typeEnd] = word(nameBegin);
    if (nameBegin == nameEnd || typeBegin == typeEnd) continue;
    FunctionShape f{text.substr(nameBegin, nameEnd - nameBegin), typeBegin, nameBegin, 0};
    int inner = 0;
    for (std::size_t j = i; j < text.size(); ++j) {
      if (text[j] == '{') ++inner;
      if (text[j] == '}' && --inner == 0) {
        f.close = j;
        break;
      }
    }
    if (f.close == 0) break;
    out.push_back(std::move(f));
  }
  return out;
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
std::optional<std::size_t> siteAfter(const ShaderSource& source, int line);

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
    const auto after = siteAfter(source, *afterLine);
    if (!eol || !after || *eol <= shape->start || *eol >= shape->close || *after >= shape->close) {
      error = source.file + ":" + std::to_string(*afterLine) + ": not a line inside main(); give a line of main's body";
      return false;
    }
    site = *after;
  }
  source.text.insert(site, " " + statement + " ");
  source.text.insert(shape->start, declaration);
  return true;
}

// Where a probe goes after the user's line `line`: just after the ';' that
// ends the statement the line begins, where it goes on over more lines
// (`vec3 c = u_Ke` then `+ …;`), or else the end of that line, before a //
// comment on it (or the probe would be commented out). A '{' or '}' met
// first (`if (…) {`) keeps the line's end.
std::optional<std::size_t> siteAfter(const ShaderSource& source, int line) {
  const auto eol = endOfUserLine(source, line);
  if (!eol) return std::nullopt;
  const std::string& text = source.text;
  const std::size_t lineStart = text.rfind('\n', *eol == 0 ? 0 : *eol - 1);
  const std::size_t from = lineStart == std::string::npos ? 0 : lineStart + 1;
  std::size_t site = *eol;
  if (const auto comment = text.find("//", from); comment != std::string::npos && comment < site) site = comment;
  int depth = 0;
  for (std::size_t i = from; i < text.size(); ++i) {
    if (text.compare(i, 2, "//") == 0) {
      i = text.find('\n', i);
      if (i == std::string::npos) break;
      continue;
    }
    if (text.compare(i, 2, "/*") == 0) {
      i = text.find("*/", i + 2);
      if (i == std::string::npos) break;
      ++i;
      continue;
    }
    const char c = text[i];
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (depth == 0 && (c == '{' || c == '}')) break;
    if (depth == 0 && c == ';') return i < *eol ? site : i + 1;
  }
  return site;
}

// The function other than main whose body holds the user's line `line`.
std::optional<FunctionShape> helperHolding(const ShaderSource& source, int line) {
  const auto eol = endOfUserLine(source, line);
  if (!eol) return std::nullopt;
  for (const auto& f : findFunctions(source.text))
    if (f.name != "main" && *eol > f.start && *eol < f.close) return f;
  return std::nullopt;
}

// A probe in a helper function cannot return from main: it keeps the first
// pass through the line (lamp 0 of a lamp loop, as the return in main does)
// in a global, written out at the end, or kProbeNotReached where the line
// never ran. In the fragment shader a new main runs the student's (renamed)
// and then writes the colour; in the vertex shader main's end hands the
// global on in the varying `declarations` declares. Insertions at offsets,
// made from the last so that the earlier ones stay where they are.
bool instrumentHelperSite(ShaderSource& source, Stage stage, int line, const std::string& value, const std::string& colour,
                          const std::string& declarations, std::string& error) {
  const auto functions = findFunctions(source.text);
  const auto main = std::find_if(functions.begin(), functions.end(), [](const FunctionShape& f) { return f.name == "main"; });
  const auto site = siteAfter(source, line);
  if (main == functions.end() || !site) {
    error = source.file + ":" + std::to_string(line) + ": no main() and helper with balanced braces found";
    return false;
  }
  const std::string notReached = fmt::format("vec4({:.1f})", double(kProbeNotReached));
  std::vector<std::pair<std::size_t, std::string>> inserts{
      {functions.front().start, declarations},
      {*site, " if (!pc_probed) { pc_probe = " + value + "; pc_probed = true; } "},
  };
  if (stage == Stage::Fragment) {
    inserts.push_back({main->nameAt, "pc_user_"});
    inserts.push_back({main->close + 1, " void main() { pc_user_main(); " + colour + " = pc_probed ? pc_probe : " + notReached + "; }"});
  } else {
    inserts.push_back({main->close, " if (!pc_probed) pc_probe = " + notReached + "; "});
  }
  std::stable_sort(inserts.begin(), inserts.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& [at, text] : inserts) source.text.insert(at, text);
  return true;
}

}  // namespace

std::optional<ShaderPair> instrumentForTypeQuery(const ShaderPair& pair, const ProbeSite& site, const std::string& glslType,
                                                 std::string& error) {
  ShaderPair out = pair;
  out.target = withoutLimits(pair.target);
  ShaderSource& target = site.stage == Stage::Vertex ? out.vertex : out.fragment;
  const std::string statement = glslType + " pc_probe_type = (" + site.expression + ");";
  if (site.afterLine && helperHolding(target, *site.afterLine)) {  // a helper's line: only the statement, there
    const auto at = siteAfter(target, *site.afterLine);
    target.text.insert(*at, " " + statement + " ");
    return out;
  }
  if (!insertAt(target, site.afterLine, statement, "", error)) return std::nullopt;
  return out;
}

std::optional<ShaderPair> instrumentForProbe(const ShaderPair& pair, const ProbeSite& site, const std::string& glslType,
                                             std::string& error) {
  ShaderPair out = pair;
  out.target = withoutLimits(pair.target);
  const std::string value = asVec4(glslType, site.expression);
  const std::string colour = colourOutput(out.fragment.text);
  if (site.stage == Stage::Fragment && site.afterLine && helperHolding(out.fragment, *site.afterLine)) {
    if (!instrumentHelperSite(out.fragment, Stage::Fragment, *site.afterLine, value, colour,
                              "vec4 pc_probe = vec4(0.0); bool pc_probed = false; ", error))
      return std::nullopt;
    return out;
  }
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
  const bool inHelper = site.afterLine && helperHolding(out.vertex, *site.afterLine);
  if (!(inHelper ? instrumentHelperSite(out.vertex, Stage::Vertex, *site.afterLine, value, colour, declarations, error)
                 : insertAt(out.vertex, site.afterLine, statement, declarations, error)) ||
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

std::vector<HelperLines> linesOfHelpers(const ShaderSource& source) {
  std::vector<std::string> lines;
  std::istringstream in(source.text);
  for (std::string text; std::getline(in, text);) lines.push_back(std::move(text));
  auto lineOf = [&](std::size_t offset) { return int(std::count(source.text.begin(), source.text.begin() + std::ptrdiff_t(offset), '\n')); };
  std::vector<HelperLines> out;
  for (const auto& f : findFunctions(source.text)) {
    if (f.name == "main") continue;
    HelperLines helper{f.name, {}};
    // The lines after the signature's, up to the one before the closing brace (0-based indices).
    for (int i = lineOf(f.nameAt) + 1; i < lineOf(f.close) && i < int(lines.size()); ++i) {
      const int userLine = source.lineOrigins.empty() ? i + 1 : i < int(source.lineOrigins.size()) ? source.lineOrigins[std::size_t(i)].line : 0;
      helper.lines.push_back({userLine, lines[std::size_t(i)].substr(0, lines[std::size_t(i)].find("//"))});
    }
    out.push_back(std::move(helper));
  }
  return out;
}

}  // namespace phongcheck
