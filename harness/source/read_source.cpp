#include "harness/source/read_source.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace phongcheck {

SourceOrError readShaderFile(const std::filesystem::path& path) {
  SourceOrError out;
  out.source.file = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    out.error = path.string() + ": no such file (give the path of a vertex or fragment shader)";
    return out;
  }
  if (std::filesystem::file_size(path, ec) > kMaxSourceBytes) {
    out.error = path.string() + ": larger than 1 MiB; that is not a shader";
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
  }
  return out;
}

}  // namespace phongcheck
