#include "harness/report/json_report.h"

#include "harness/core/version.h"
#include "harness/pipeline/step_result_json.h"

namespace phongcheck {

nlohmann::ordered_json toJson(const RunResult& run) {
  using json = nlohmann::ordered_json;
  json counts = json::object();
  for (Status s : kAllStatuses) counts[std::string(statusName(s))] = 0;
  json steps = json::array();
  for (const auto& step : run.steps) {
    auto& count = counts[std::string(statusName(step.status))];
    count = count.get<int>() + 1;
    auto j = stepToJson(step);
    j.erase("checked_sources");  // the HTML report's; a JSON reader has the files
    j.erase("inputs_declared");  // for the run's check of the manifest's names
    steps.push_back(std::move(j));
  }
  json out{{"tool", "phongcheck"},
           {"version", kVersion},
           {"renderer", run.renderer},
           {"summary", {{"status", statusName(run.status)}, {"steps", run.steps.size()}, {"counts", counts}}},
           {"steps", steps}};
  if (!run.warnings.empty()) {
    out["warnings"] = json::array();
    for (const auto& d : run.warnings) out["warnings"].push_back({{"file", d.file}, {"line", d.line}, {"message", d.message}});
  }
  return out;
}

}  // namespace phongcheck
