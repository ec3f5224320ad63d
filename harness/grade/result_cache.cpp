#include "harness/grade/result_cache.h"

#include "harness/core/plugin_path.h"
#include "harness/core/sha256.h"
#include "harness/core/version.h"
#include "harness/pipeline/step_result_json.h"
#include "harness/report/json_text.h"
#include "harness/report/output_file.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>
#include <vector>

namespace phongcheck {
namespace {

namespace fs = std::filesystem;

constexpr std::uintmax_t kLargestEntry = std::uintmax_t(64) << 20;

std::string fileBytes(const fs::path& file) {
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (ec || size > kLargestEntry) return {};
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A file's identity without reading it: a rebuild changes its size or time.
std::string stamp(const fs::path& file) {
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  const auto time = fs::last_write_time(file, ec);
  if (ec) return "absent";
  return std::to_string(size) + "@" + std::to_string(time.time_since_epoch().count());
}

// phongcheck's version and build (the executable and its renderer plug-in),
// and every file of the suite's folder (the ladder, its scenes, its shaders).
std::string saltFor(const Suite& suite) {
  Sha256 h;
  h.field(kVersion).field(stamp("/proc/self/exe")).field(stamp(pluginPath("PHONGCHECK_RENDER_PLUGIN", "libphongcheck_render.so")));
  std::vector<fs::path> files;
  std::error_code ec;
  const fs::path folder = suite.file.parent_path().empty() ? fs::path(".") : suite.file.parent_path();
  for (const auto& entry : fs::directory_iterator(folder, ec))
    if (entry.is_regular_file(ec)) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) h.field(f.filename().string()).field(fileBytes(f));
  return h.hex();
}

}  // namespace

ResultCache::ResultCache(fs::path folder, const Suite& suite) : folder_(std::move(folder)), salt_(saltFor(suite)) {}

std::string ResultCache::digestOf(const std::string& programKey) const { return Sha256().field(salt_).field(programKey).hex(); }

fs::path ResultCache::imagesFolder(const std::string& digest) const { return folder_ / "steps" / digest; }

bool ResultCache::keeps(Status status) {
  return status == Status::Pass || status == Status::Fail || status == Status::Invalid || status == Status::Skipped;
}

std::optional<CachedStep> ResultCache::find(const std::string& digest) const {
  const std::string text = fileBytes(folder_ / "steps" / (digest + ".json"));
  if (text.empty()) return std::nullopt;
  try {
    const auto j = nlohmann::json::parse(text);
    if (j.at("version").get<std::string>() != kVersion || j.at("digest").get<std::string>() != digest) return std::nullopt;
    CachedStep found{stepFromJson(j.at("step")), j.at("renderer").get<std::string>()};
    if (!keeps(found.step.status)) return std::nullopt;
    for (auto& scene : found.step.scenes)
      for (auto& file : scene.artifacts) {
        file = (imagesFolder(digest) / fs::path(file).filename()).string();
        std::error_code ec;
        if (!fs::is_regular_file(file, ec)) return std::nullopt;  // an image gone: check again
      }
    return found;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

std::string ResultCache::store(const std::string& digest, const StepResult& step, const std::string& renderer) const {
  if (!keeps(step.status)) return {};
  StepResult kept = step;
  for (auto& scene : kept.scenes)
    for (auto& file : scene.artifacts) file = fs::path(file).filename().string();  // the folder may move with OUT
  nlohmann::ordered_json j = {{"version", kVersion}, {"digest", digest}, {"renderer", renderer}, {"step", stepToJson(kept)}};
  std::error_code ec;
  fs::create_directories(folder_ / "steps", ec);
  return writeOutputFile(folder_ / "steps" / (digest + ".json"), jsonText(j, -1));
}

}  // namespace phongcheck
