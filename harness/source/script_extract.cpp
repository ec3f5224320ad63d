#include "harness/source/script_extract.h"

#include "harness/source/html_scan.h"
#include "harness/source/js_scan.h"

#include <cctype>
#include <map>
#include <memory>
#include <optional>

namespace phongcheck {
namespace {

struct Located {
  std::string message;
  int line = 0;
};

ExtractResult failed(Located why) {
  ExtractResult r;
  r.error = std::move(why.message);
  r.errorLine = why.line;
  return r;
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

ShaderSource finish(std::string text, std::vector<SourceLine> origins, const std::string& file,
                    std::shared_ptr<const std::vector<std::string>> lines) {
  ShaderSource s;
  s.file = file;
  s.text = std::move(text);
  s.lineOrigins = std::move(origins);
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
  std::string body;
  std::vector<SourceLine> origins;
  LineOriginWriter b{file, body, origins};
  int line = script.textLine, column = script.textColumn;
  for (std::size_t i = script.textBegin; i < script.textEnd; ++i) {
    b.put(text[i], line, column);
    if (text[i] == '\n') ++line, column = 1;
    else ++column;
  }
  if (body.find_first_not_of(" \t\r\n") == std::string::npos) return failed({"this <script> is empty", script.tagLine});
  ExtractResult r;
  r.source = finish(std::move(body), std::move(origins), file, std::move(lines));
  return r;
}

}  // namespace

std::string selectorProblem(const std::string& path, const std::string& selector) {
  const bool html = path.size() >= 4 && (path.ends_with(".html") || path.ends_with(".htm"));
  if (html ? parseHtmlSelector(selector).has_value() : parseJsSelector(selector).has_value()) return {};
  if (html) return "'" + selector + "' is not a <script> id, vertex, fragment, or vertex[N] with N from 1 to " + std::to_string(kMaxOccurrence);
  return "'" + selector + "' names no value (NAME, OWNER.NAME, OWNER.return, or CALLEE() for a call's string argument; " +
         "#N for the N-th, N from 1 to " + std::to_string(kMaxOccurrence) + ")";
}

ExtractResult extractFromJavaScript(const std::string& file, const std::string& text, const std::string& selectorText) {
  const auto sel = parseJsSelector(selectorText);
  if (!sel) return failed({selectorProblem(file, selectorText), 0});
  auto value = jsValueOf(text, file, *sel);
  if (value.failed()) return failed({std::move(value.error), value.errorLine});
  ExtractResult r;
  r.source = finish(std::move(value.text), std::move(value.origins), file, linesOf(text));
  return r;
}

std::vector<FoundShader> findShadersInJavaScript(const std::string& file, const std::string& text) {
  std::vector<FoundShader> found;
  const auto lines = linesOf(text);
  for (auto& v : scanJsValues(text, file)) {
    if (v.strings.failed() || v.strings.text.find("void main") == std::string::npos) continue;
    found.push_back({selectorText(v.selector), v.owner, finish(std::move(v.strings.text), std::move(v.strings.origins), file, lines), v.line});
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
    found.push_back({byId ? id : type + "[" + std::to_string(n) + "]", "", std::move(extracted.source), script.textLine});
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
