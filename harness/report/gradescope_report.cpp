#include "harness/report/gradescope_report.h"

#include "harness/report/terminal_report.h"

#include <cmath>

namespace phongcheck {
namespace {

// Markdown for the student: the status, why, the best findings and the
// errors at their lines. Text from the submission goes in code spans or
// blocks where it could hold Markdown of its own.
std::string stepOutput(const StepResult& step) {
  std::string out = "**" + std::string(statusName(step.status)) + "**";
  if (!step.vertexSource.empty()) out += ": checked `" + step.vertexSource + "` + `" + step.fragmentSource + "`";
  out += "\n";
  if (!step.reason.empty()) out += "\n" + step.reason + "\n";
  for (const auto& s : step.scenes)
    if (s.status != Status::Pass && s.status != Status::Skipped && !s.reason.empty())
      out += "\n- scene " + s.name + " (" + std::string(statusName(s.status)) + "): " + s.reason;
  constexpr std::size_t kFindings = 3;
  for (std::size_t i = 0; i < step.findings.size() && i < kFindings; ++i) out += "\n- " + findingLine(step.findings[i]);
  std::string errors;
  for (const auto& d : step.diagnostics)
    if (d.severity == Severity::Error) errors += formatDiagnostic(d) + "\n";
  if (!errors.empty()) out += "\n\n```\n" + errors + "```";
  return out + "\n";
}

}  // namespace

nlohmann::ordered_json toGradescope(const RunResult& run, double executionSeconds, const CoursePoints& coursePoints) {
  using ojson = nlohmann::ordered_json;
  auto tests = ojson::array();
  double score = 0.0;
  for (const auto& step : run.steps) {
    const bool passedIt = step.status == Status::Pass;
    const double points = coursePoints.earned(step);
    score += points;
    tests.push_back({{"name", step.id},
                     {"score", points},
                     {"max_score", coursePoints.of(step.id)},
                     {"status", passedIt ? "passed" : "failed"},
                     {"output", stepOutput(step)},
                     {"output_format", "md"},
                     {"visibility", "visible"}});
  }
  return {{"score", score},
          {"execution_time", std::lround(executionSeconds)},
          {"output", summaryLine(run) + (run.renderer.empty() ? "" : "\n\nrenderer: " + run.renderer)},
          {"output_format", "md"},
          {"visibility", "visible"},
          {"stdout_visibility", "hidden"},
          {"tests", tests}};
}

}  // namespace phongcheck
