#include "harness/cli/class_output.h"

#include "harness/report/class_report.h"
#include "harness/report/json_text.h"
#include "harness/report/output_file.h"

#include <charconv>
#include <iostream>

namespace phongcheck {

bool writeClassFiles(const std::filesystem::path& outFolder, const ClassGrade& grade, const std::string& shard) {
  auto json = classJson(grade);
  if (!shard.empty()) json["shard"] = shard;
  bool ok = true;
  for (const auto& [name, contents] : {std::pair{"class.csv", classCsv(grade)}, std::pair{"class.json", jsonText(json, 2)},
                                       std::pair{"class.html", classHtml(grade)}}) {
    if (auto error = writeOutputFile(outFolder / name, contents); !error.empty()) {
      std::cerr << "phongcheck: error: " << error << "\n";
      ok = false;
    }
  }
  return ok;
}

std::pair<int, int> parseShard(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) return {0, 0};
  int k = 0, n = 0;
  const char* begin = text.data();
  const auto a = std::from_chars(begin, begin + slash, k);
  const auto b = std::from_chars(begin + slash + 1, begin + text.size(), n);
  if (a.ec != std::errc() || a.ptr != begin + slash || b.ec != std::errc() || b.ptr != begin + text.size()) return {0, 0};
  if (k < 1 || n < 1 || k > n || n > 1000) return {0, 0};
  return {k, n};
}

}  // namespace phongcheck
