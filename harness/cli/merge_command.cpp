// `phongcheck merge SHARD… --out OUT`: the outputs of `grade --shard K/N`
// (one per CI job) made into the output one unsharded `grade` writes: the
// class files from the shards' class.json, each submission's reports
// copied. Refuses a set that is not whole (a shard missing or given twice),
// shards of different ladders or phongcheck versions, and a submission in two.
#include "harness/cli/class_output.h"
#include "harness/cli/command_support.h"
#include "harness/cli/commands.h"
#include "harness/core/natural_order.h"
#include "harness/core/version.h"
#include "harness/report/class_report.h"

#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

namespace phongcheck {
namespace {

namespace fs = std::filesystem;

constexpr std::uintmax_t kLargestClassJson = std::uintmax_t(256) << 20;

}  // namespace

int runMerge(const MergeCommand& command) {
  if (command.shardFolders.empty()) return usageError("merge: name the output folders of `grade --shard K/N`");
  ClassGrade merged;
  std::set<int> shardsSeen;
  int shardCount = 0;
  std::set<std::string> names;
  std::vector<std::pair<std::string, fs::path>> copies;  // submission → its shard's folder
  for (const auto& folder : command.shardFolders) {
    const fs::path file = fs::path(folder) / "class.json";
    std::error_code ec;
    const auto size = fs::file_size(file, ec);
    if (ec || size > kLargestClassJson) return usageError(file.string() + ": " + (ec ? "not there (is this a `grade` output folder?)" : "too large"));
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    ClassGrade part;
    std::string shard;
    try {
      const auto j = nlohmann::json::parse(text.str());
      if (j.at("version").get<std::string>() != kVersion)
        return usageError(file.string() + ": written by phongcheck " + j.at("version").get<std::string>() + ", not " + kVersion + "; grade it again");
      shard = j.value("shard", std::string());
      part = classFromJson(j);
    } catch (const nlohmann::json::exception& e) {
      return usageError(file.string() + ": not a class.json that `grade` writes (" + e.what() + ")");
    }
    const auto [k, n] = parseShard(shard);
    if (n == 0) return usageError(file.string() + ": not a shard's output (grade it with --shard K/N)");
    if (shardCount != 0 && n != shardCount) return usageError(fmt::format("{}: shard {} of {}, but another is of {}", folder, k, n, shardCount));
    shardCount = n;
    if (!shardsSeen.insert(k).second) return usageError(fmt::format("shard {}/{} is given twice", k, n));
    if (!merged.stepIds.empty() && part.stepIds != merged.stepIds) return usageError(folder + ": its steps are not the other shards' (another --suite or --steps?)");
    merged.stepIds = part.stepIds;
    for (auto& s : part.submissions) {
      // A name is one folder's, as grade lists them: never a path that leaves the output.
      if (s.name.empty() || s.name == "." || s.name == ".." || s.name.find('/') != std::string::npos || s.name.find('\0') != std::string::npos)
        return usageError(file.string() + ": '" + s.name + "' is not a submission folder's name; was this file edited?");
      if (!names.insert(s.name).second) return usageError(s.name + " is in two shards");
      copies.emplace_back(s.name, fs::path(folder) / submissionFolder(s.name));
      merged.submissions.push_back(std::move(s));
    }
  }
  if (int(shardsSeen.size()) != shardCount) {
    std::string missing;
    for (int k = 1; k <= shardCount; ++k)
      if (!shardsSeen.count(k)) missing += (missing.empty() ? "" : ", ") + fmt::format("{}/{}", k, shardCount);
    return usageError("shard " + missing + " is missing: merge takes all " + std::to_string(shardCount));
  }
  std::stable_sort(merged.submissions.begin(), merged.submissions.end(),
                   [](const GradedSubmission& a, const GradedSubmission& b) { return naturalLess(a.name, b.name); });

  const fs::path out(command.outFolder);
  std::error_code ec;
  fs::create_directories(out / "submissions", ec);
  if (ec) return usageError("--out " + command.outFolder + ": " + ec.message());
  for (const auto& [name, from] : copies) {
    const fs::path to = out / submissionFolder(name);
    if (fs::equivalent(from, to, ec)) continue;
    fs::remove_all(to, ec);
    fs::copy(from, to, fs::copy_options::recursive, ec);
    if (ec) {
      std::cerr << "phongcheck: error: " << from.string() << " could not be copied to " << to.string() << ": " << ec.message() << "\n";
      return int(ExitCode::InternalError);
    }
  }
  if (!writeClassFiles(out, merged, "")) return int(ExitCode::InternalError);
  std::cout << fmt::format("merged {} shards: {} submissions; wrote {}, class.json, class.html\n", shardCount, merged.submissions.size(),
                           (out / "class.csv").string());
  printClassSummary(std::cout, merged);
  return 0;
}

}  // namespace phongcheck
