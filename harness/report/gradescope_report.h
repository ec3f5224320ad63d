// Gradescope's autograder results.json (--gradescope FILE), following its
// published "Autograder Specifications": one test per step (name, score,
// max_score, status "passed"/"failed", output in Markdown with the step's
// reason and best finding, visibility), the total score, the execution time
// and an overall output. A step is worth what the course file says (1 by
// default): all of it when it passes, with partial credit its share of
// passing scenes, else nothing; "passed" only for a step that passed.
#pragma once

#include "harness/grade/course_points.h"
#include "harness/pipeline/step_result.h"

#include <nlohmann/json.hpp>

namespace phongcheck {

[[nodiscard]] nlohmann::ordered_json toGradescope(const RunResult& run, double executionSeconds, const CoursePoints& points);

}  // namespace phongcheck
