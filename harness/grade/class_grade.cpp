#include "harness/grade/class_grade.h"

namespace phongcheck {

const char* manifestOriginName(ManifestOrigin origin) {
  switch (origin) {
    case ManifestOrigin::Own: return "own";
    case ManifestOrigin::Init: return "init";
    case ManifestOrigin::None: return "none";
  }
  return "none";
}

ManifestOrigin manifestOriginFrom(const std::string& name) {
  return name == "own" ? ManifestOrigin::Own : name == "init" ? ManifestOrigin::Init : ManifestOrigin::None;
}

double GradedSubmission::total() const {
  double sum = 0.0;
  for (const auto& s : steps) sum += s.points;
  return sum;
}

double GradedSubmission::outOf() const {
  double sum = 0.0;
  for (const auto& s : steps) sum += s.outOf;
  return sum;
}

GradedSubmission gradedSubmission(std::string name, ManifestOrigin manifest, std::string note, const RunResult& run,
                                  const CoursePoints& points) {
  GradedSubmission g{std::move(name), manifest, std::move(note), {}};
  for (const auto& step : run.steps) {
    GradedStep s{step.id, step.status, step.reason, {}, points.earned(step), points.of(step.id)};
    for (std::size_t i = 0; i < step.findings.size() && i < kClassFindingsPerStep; ++i) {
      const Finding& f = step.findings[i];
      // What a class summary groups and shows; the values and pixels stay in the submission's report.
      s.findings.push_back({f.kind, f.claim, f.subject, f.certainty, f.scene, f.file, f.line, 0, 0, {}});
    }
    g.steps.push_back(std::move(s));
  }
  return g;
}

}  // namespace phongcheck
