#include "harness/source/read_source.h"

#include "harness/source/script_extract.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace phongcheck {
namespace {

// The 1-based line of the first byte that is not UTF-8, or 0.
int firstNonUtf8Line(const std::string& text) {
  int line = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
    if (extra < 0 || i + std::size_t(extra) >= text.size() + (extra == 0 ? 1 : 0)) return line;
    for (int k = 1; k <= extra; ++k)
      if ((static_cast<unsigned char>(text[i + std::size_t(k)]) >> 6) != 0x2) return line;
    if (c == '\n') ++line;
    i += std::size_t(extra) + 1;
  }
  return 0;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool isScript(const std::string& path) { return endsWith(path, ".js") || endsWith(path, ".mjs"); }
bool isHtml(const std::string& path) { return endsWith(path, ".html") || endsWith(path, ".htm"); }

}  // namespace

std::string notAShaderFile(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto type = fs::status(path, ec).type();
  if (type == fs::file_type::regular) return {};
  if (type == fs::file_type::not_found) return "no such file (give the path of a vertex or fragment shader)";
  if (type == fs::file_type::directory) return "a folder, not a shader file";
  if (ec) return ec.message();
  return "not a regular file (a pipe or a device?); give a shader file";
}

SourceOrError readShaderFile(const std::filesystem::path& path) {
  SourceOrError out;
  out.source.file = path.string();
  if (auto problem = notAShaderFile(path); !problem.empty()) {
    out.error = path.string() + ": " + problem;
    return out;
  }
  std::error_code ec;
  if (std::filesystem::file_size(path, ec) > kMaxSourceBytes) {
    out.error = path.string() + ": larger than 1 MiB; phongcheck reads no file that large (shaders, and scripts holding them, are far smaller: a minified bundle?)";
    return out;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    out.error = path.string() + ": cannot open: " + std::strerror(errno);
    return out;
  }
  std::ostringstream text;
  text << in.rdbuf();
  out.source.text = text.str();
  if (out.source.text.find('\0') != std::string::npos) {
    out.error = path.string() + ": holds NUL bytes; a shader is text";
  } else if (const int line = firstNonUtf8Line(out.source.text); line > 0) {
    out.errorFile = path.string();
    out.errorLine = line;
    out.error = "not UTF-8 text; save the file as UTF-8";
  }
  return out;
}

SourceRefText splitSourceRef(const std::string& text) {
  for (const char mark : {'#', ':'}) {
    const auto at = text.rfind(mark);
    if (at == std::string::npos || at == 0) continue;
    const std::string path = text.substr(0, at);
    if ((mark == '#' && isHtml(path)) || (mark == ':' && (isScript(path) || isHtml(path)))) return {path, text.substr(at + 1)};
  }
  return {text, ""};
}

SourceOrError readShaderRef(const std::filesystem::path& path, const std::string& selector, const std::string& shownFile) {
  SourceOrError read = readShaderFile(path);
  if (!read.error.empty()) return read;
  read.source.file = shownFile;
  if (selector.empty()) return read;
  const std::string p = path.string();
  ExtractResult extracted;
  if (isScript(p)) extracted = extractFromJavaScript(shownFile, read.source.text, selector);
  else if (isHtml(p)) extracted = extractFromHtml(shownFile, read.source.text, selector);
  else extracted.error = "only .js and .html files hold shaders to select ('" + selector + "')";
  SourceOrError out{std::move(extracted.source), std::move(extracted.error), {}, extracted.errorLine};
  if (!out.error.empty()) out.errorFile = shownFile;
  return out;
}

Diagnostic SourceOrError::diagnostic() const {
  if (errorFile.empty()) return {"", 0, 0, Severity::Error, error, "phongcheck"};
  return {errorFile, errorLine, 0, Severity::Error, error, "phongcheck"};
}

}  // namespace phongcheck
