// Where a plug-in the executable loads with dlopen lives: beside the
// executable, unless an environment variable names the file (tests, an
// install that keeps libraries elsewhere). The one rule for both plug-ins.
#pragma once

#include <filesystem>

namespace phongcheck {

[[nodiscard]] std::filesystem::path pluginPath(const char* environmentVariable, const char* fileName);

}  // namespace phongcheck
