#include "harness/source/shader_source.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <sstream>

namespace phongcheck {
namespace {

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

// The first preprocessor token, skipping white space and comments: a
// `#version` must come before anything else.
std::string firstDirective(const std::string& text, std::size_t& at) {
  std::size_t i = 0;
  while (i < text.size()) {
    if (std::isspace(static_cast<unsigned char>(text[i]))) { ++i; continue; }
    if (text.compare(i, 2, "//") == 0) { i = text.find('\n', i); if (i == std::string::npos) break; continue; }
    if (text.compare(i, 2, "/*") == 0) { i = text.find("*/", i + 2); if (i == std::string::npos) break; i += 2; continue; }
    break;
  }
  at = i;
  if (i >= text.size() || text[i] != '#') return {};
  std::size_t j = i + 1;
  while (j < text.size() && (text[j] == ' ' || text[j] == '\t')) ++j;
  std::size_t k = j;
  while (k < text.size() && std::isalpha(static_cast<unsigned char>(text[k]))) ++k;
  return text.substr(j, k - j);
}

// The number a `#version` line states: "#version 100 // not 300 es" is 100
// (the line was searched for "300", which switched WebGL 1's rules off).
long versionNumber(const std::string& line) {
  std::size_t i = line.find("version");
  if (i == std::string::npos) return 0;
  i += 7;
  while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
  long n = 0;
  for (; i < line.size() && std::isdigit(static_cast<unsigned char>(line[i])) && n < 100000; ++i) n = n * 10 + (line[i] - '0');
  return n;
}

}  // namespace

const char* stageName(Stage stage) { return stage == Stage::Vertex ? "vertex" : "fragment"; }

SourceLine PreparedSource::map(int compilerLine) const {
  if (origin.empty()) return {};
  if (compilerLine < 1) return origin.front();
  if (std::size_t(compilerLine) > origin.size()) return origin.back();
  return origin[std::size_t(compilerLine) - 1];
}

std::string PreparedSource::userLine(int line) const {
  return userLines && line >= 1 && std::size_t(line) <= userLines->size() ? (*userLines)[std::size_t(line) - 1] : std::string();
}

namespace {

// Where the `#version` directive starts, if the text has one.
std::optional<std::size_t> versionDirective(const std::string& text) {
  std::size_t directiveAt = 0;
  if (firstDirective(text, directiveAt) != "version") return std::nullopt;
  return directiveAt;
}

int versionAt(const std::string& text, std::size_t directiveAt) {
  const std::size_t eol = text.find('\n', directiveAt);
  return versionNumber(text.substr(directiveAt, eol == std::string::npos ? std::string::npos : eol - directiveAt)) == 300 ? 300 : 100;
}

}  // namespace

int glslEsVersion(const std::string& text) {
  const auto at = versionDirective(text);
  return at ? versionAt(text, *at) : 100;
}

PreparedSource prepareForCompile(const ShaderSource& source) {
  PreparedSource prepared;
  const bool extracted = !source.lineOrigins.empty();
  prepared.userLines = extracted && source.fileLines ? source.fileLines
                                                    : std::make_shared<const std::vector<std::string>>(splitLines(source.text));
  if (const auto directiveAt = versionDirective(source.text)) {
    prepared.esVersion = versionAt(source.text, *directiveAt);
    prepared.versionLine = 1 + int(std::count(source.text.begin(), source.text.begin() + std::ptrdiff_t(*directiveAt), '\n'));
    prepared.text = source.text;
  } else {
    // One inserted line; its diagnostics (if any) belong to the user's line 1.
    prepared.versionInserted = true;
    prepared.text = "#version 100\n" + source.text;
    prepared.origin.push_back(extracted ? source.lineOrigins.front() : SourceLine{source.file, 1});
  }
  if (extracted) {
    prepared.origin.insert(prepared.origin.end(), source.lineOrigins.begin(), source.lineOrigins.end());
    prepared.origin.push_back(source.lineOrigins.back());  // a diagnostic past the end
    return prepared;
  }
  const std::size_t lines = std::max<std::size_t>(prepared.userLines->size(), 1);
  for (std::size_t i = 1; i <= lines + 1; ++i) prepared.origin.push_back({source.file, int(i)});
  return prepared;
}

UserText userTextOf(const ShaderSource& source) {
  if (source.lineOrigins.empty() || !source.fileLines) return {1, splitLines(source.text)};
  int first = source.lineOrigins.front().line, last = first;
  for (const auto& o : source.lineOrigins) first = std::min(first, o.line), last = std::max(last, o.line);
  UserText out{std::max(first, 1), {}};
  for (int line = out.firstLine; line <= last && std::size_t(line) <= source.fileLines->size(); ++line)
    out.lines.push_back((*source.fileLines)[std::size_t(line) - 1]);
  return out;
}

ShaderSource withDefines(const ShaderSource& source, const std::vector<Define>& defines) {
  if (defines.empty()) return source;
  ShaderSource out = source;
  if (out.lineOrigins.empty()) {  // a plain file: its lines get origins, so that inserted ones can have theirs
    auto lines = std::make_shared<const std::vector<std::string>>(splitLines(source.text));
    for (std::size_t i = 0; i < std::max<std::size_t>(lines->size(), 1); ++i) out.lineOrigins.push_back({source.file, int(i) + 1});
    out.fileLines = std::move(lines);
  }
  std::size_t at = 0, line = 0;  // where the defines go: a byte offset, and the line index there
  if (std::size_t directiveAt = 0; firstDirective(source.text, directiveAt) == "version") {
    const std::size_t eol = source.text.find('\n', directiveAt);
    at = eol == std::string::npos ? source.text.size() : eol + 1;
    line = std::size_t(std::count(source.text.begin(), source.text.begin() + std::ptrdiff_t(at), '\n'));
  }
  std::string inserted;
  if (at == source.text.size() && at > 0 && source.text.back() != '\n') {  // the #version line ends the text
    inserted += '\n';
    ++line;
  }
  for (const auto& d : defines) inserted += "#define " + d.name + " " + d.value + "\n";
  out.text.insert(at, inserted);
  const SourceLine owner = out.lineOrigins[std::min(line > 0 ? line - 1 : 0, out.lineOrigins.size() - 1)];
  out.lineOrigins.insert(out.lineOrigins.begin() + std::ptrdiff_t(std::min(line, out.lineOrigins.size())), defines.size(), owner);
  return out;
}

}  // namespace phongcheck
