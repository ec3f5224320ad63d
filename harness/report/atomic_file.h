// Reports are written whole or not at all: into a temporary file beside the
// target, flushed, then renamed over it (rename is atomic on one file system).
#pragma once

#include <filesystem>
#include <string>

namespace phongcheck {

// Empty on success, else what went wrong (the target is left untouched).
[[nodiscard]] std::string writeFileAtomically(const std::filesystem::path& target, const std::string& contents);

}  // namespace phongcheck
