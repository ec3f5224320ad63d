// What each step is worth. A course file (`--points FILE`) holds
//   partial_credit = false        # true: a failing step earns its share of passing scenes
//   [points]
//   "4-phong-specular" = 3        # a step not named is worth 1
// It is the instructor's, never the submission's: a student cannot weigh
// their own grade.
#pragma once

#include "harness/core/diagnostic.h"
#include "harness/pipeline/step_result.h"
#include "harness/suite/suite.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace phongcheck {

struct CoursePoints {
  std::map<std::string, double> perStep;  // steps not here are worth kDefault
  bool partialCredit = false;
  static constexpr double kDefault = 1.0;
  [[nodiscard]] double of(const std::string& stepId) const;
  // What `step` earns of of(step.id): all of it for a pass, else nothing,
  // or with partial credit the share of its scenes that passed (a fail only:
  // an invalid or timed-out step drew nothing to share).
  [[nodiscard]] double earned(const StepResult& step) const;
};

struct CoursePointsOrError {
  CoursePoints points;
  std::vector<Diagnostic> errors;  // any: the file cannot be used
};

[[nodiscard]] CoursePointsOrError loadCoursePoints(const std::filesystem::path& file, const Suite& suite);

}  // namespace phongcheck
