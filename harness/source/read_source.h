// Reading a user's shader file with a clear refusal for what cannot be a
// shader: missing, unreadable, too large, binary.
#pragma once

#include "harness/source/shader_source.h"

#include <filesystem>
#include <string>

namespace phongcheck {

struct SourceOrError {
  ShaderSource source;
  std::string error;  // "file: why", when it could not be read
};

inline constexpr std::size_t kMaxSourceBytes = 1 << 20;

[[nodiscard]] SourceOrError readShaderFile(const std::filesystem::path& path);

}  // namespace phongcheck
