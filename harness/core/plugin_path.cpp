#include "harness/core/plugin_path.h"

#include <cstdlib>

namespace phongcheck {

std::filesystem::path pluginPath(const char* environmentVariable, const char* fileName) {
  if (const char* env = std::getenv(environmentVariable); env && *env) return env;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return exe.parent_path() / fileName;
}

}  // namespace phongcheck
