// Reading a user's shader file with a clear refusal for what cannot be a
// shader: missing, unreadable, too large, binary.
#pragma once

#include "harness/core/diagnostic.h"
#include "harness/source/shader_source.h"

#include <filesystem>
#include <string>

namespace phongcheck {

struct SourceOrError {
  ShaderSource source;
  std::string error;  // why it cannot be used; "file: why" unless errorFile is set
  std::string errorFile;  // with errorLine: where, and `error` is the message alone
  int errorLine = 0;
  [[nodiscard]] Diagnostic diagnostic() const;
};

inline constexpr std::size_t kMaxSourceBytes = 1 << 20;

// Why `path` cannot be read as a shader file (missing, a folder, a pipe), or empty.
[[nodiscard]] std::string notAShaderFile(const std::filesystem::path& path);
[[nodiscard]] SourceOrError readShaderFile(const std::filesystem::path& path);

// "shader.frag", "ProjC.js:VSHADER_SOURCE", "lib.js:VBObox1.VERT_SRC",
// "page.html#fs" (or "page.html:fs"): a file, and what to take out of it.
struct SourceRefText {
  std::string path;
  std::string selector;  // empty for a plain shader file
};
[[nodiscard]] SourceRefText splitSourceRef(const std::string& text);

// Reads the file and, with a selector, extracts the shader from its
// JavaScript or HTML; diagnostics then name `shownFile` and its lines.
[[nodiscard]] SourceOrError readShaderRef(const std::filesystem::path& path, const std::string& selector,
                                          const std::string& shownFile);

}  // namespace phongcheck
