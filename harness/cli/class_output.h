// The class files (report/class_report.h) of `grade` and `merge`, written
// into the output folder whole or not at all. `shard` ("2/4") is recorded
// in class.json of a shard's output only, so that `merge` can tell a set
// complete; a merged or unsharded output holds none.
#pragma once

#include "harness/grade/class_grade.h"

#include <filesystem>
#include <string>

namespace phongcheck {

// False after printing why one could not be written.
[[nodiscard]] bool writeClassFiles(const std::filesystem::path& outFolder, const ClassGrade& grade, const std::string& shard);
// "K/N" → {K, N} with 1 ≤ K ≤ N ≤ 1000; {0, 0} when it is not that.
[[nodiscard]] std::pair<int, int> parseShard(const std::string& text);

}  // namespace phongcheck
