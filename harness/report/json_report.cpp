#include "harness/report/json_report.h"

#include "harness/core/version.h"

#include <cmath>

namespace phongcheck {
namespace {

using json = nlohmann::ordered_json;

// NaN is written as null (JSON has no NaN).
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json rgb(const std::array<double, 3>& c) { return json::array({number(c[0]), number(c[1]), number(c[2])}); }

json diagnosticJson(const Diagnostic& d) {
  return {{"file", d.file}, {"line", d.line}, {"column", d.column}, {"severity", severityName(d.severity)},
          {"message", d.message}, {"origin", d.origin}};
}

json sceneJson(const SceneResult& s) {
  json j{{"name", s.name}, {"status", statusName(s.status)}};
  if (!s.reason.empty()) j["reason"] = s.reason;
  if (const auto& c = s.comparison) {
    j["max_error"] = number(c->maxError);
    j["rmse"] = number(c->rmse);
    j["tolerance"] = s.tolerance;
    j["failing_pixels"] = c->failingPixels;
    j["compared_pixels"] = c->comparedPixels;
    j["edge_pixels"] = c->edgePixels;
    j["nan_pixels"] = c->nanPixels;
    j["inf_pixels"] = c->infPixels;
    j["out_of_range_pixels"] = c->outOfRangePixels;
    if (c->worst) {
      j["worst"] = {{"x", c->worst->x}, {"y", c->worst->y}, {"expected", rgb(c->worst->expected)}, {"actual", rgb(c->worst->actual)}};
    }
    if (c->firstNan) j["first_nan"] = {{"x", c->firstNan->x}, {"y", c->firstNan->y}};
  }
  j["timings_ms"] = {{"draw", s.drawMs}, {"readback", s.readbackMs}, {"reference", s.referenceMs}, {"compare", s.compareMs}};
  return j;
}

}  // namespace

nlohmann::ordered_json toJson(const RunResult& run) {
  json counts = json::object();
  for (Status s : kAllStatuses) counts[std::string(statusName(s))] = 0;
  json steps = json::array();
  for (const auto& step : run.steps) {
    counts[std::string(statusName(step.status))] = counts[std::string(statusName(step.status))].get<int>() + 1;
    json j{{"id", step.id}, {"status", statusName(step.status)}};
    if (!step.reason.empty()) j["reason"] = step.reason;
    j["diagnostics"] = json::array();
    for (const auto& d : step.diagnostics) j["diagnostics"].push_back(diagnosticJson(d));
    j["warnings"] = step.warnings;
    j["timings_ms"] = {{"validate", step.timings.validateMs}, {"compile", step.timings.compileMs},
                       {"first_draw", step.timings.firstDrawMs}};
    j["scenes"] = json::array();
    for (const auto& s : step.scenes) j["scenes"].push_back(sceneJson(s));
    steps.push_back(std::move(j));
  }
  return {{"tool", "phongcheck"},
          {"version", kVersion},
          {"renderer", run.renderer},
          {"summary", {{"status", statusName(run.status)}, {"steps", run.steps.size()}, {"counts", counts}}},
          {"steps", steps}};
}

}  // namespace phongcheck
