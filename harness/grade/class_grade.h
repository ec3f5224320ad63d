// A class graded: per submission, each step's status and points and the
// best of its findings. What class.csv, class.json and class.html are made
// of (report/class_report.h), and all `merge` needs of a shard's output:
// the per-submission reports are written once, when graded.
#pragma once

#include "harness/diagnose/finding.h"
#include "harness/grade/course_points.h"
#include "harness/pipeline/step_result.h"

#include <string>
#include <vector>

namespace phongcheck {

struct GradedStep {
  std::string id;
  Status status = Status::Error;
  std::string reason;             // the step's own reason, when it has one
  std::vector<Finding> findings;  // the best few, best first (kind, subject, claim, certainty)
  double points = 0.0, outOf = 0.0;
};

// Where the submission's manifest came from.
enum class ManifestOrigin { Own, Init, None };
[[nodiscard]] const char* manifestOriginName(ManifestOrigin origin);
[[nodiscard]] ManifestOrigin manifestOriginFrom(const std::string& name);

struct GradedSubmission {
  std::string name;  // its folder's name
  ManifestOrigin manifest = ManifestOrigin::Own;
  std::string note;  // init's verified/guessed count, or why nothing was checked
  std::vector<GradedStep> steps;  // every graded step, in the ladder's order
  [[nodiscard]] double total() const;
  [[nodiscard]] double outOf() const;
};

struct ClassGrade {
  std::vector<std::string> stepIds;  // the graded steps, in the ladder's order
  std::vector<GradedSubmission> submissions;  // in natural order of their names
};

// The findings a class summary keeps of one step.
inline constexpr std::size_t kClassFindingsPerStep = 3;

[[nodiscard]] GradedSubmission gradedSubmission(std::string name, ManifestOrigin manifest, std::string note, const RunResult& run,
                                                const CoursePoints& points);

}  // namespace phongcheck
