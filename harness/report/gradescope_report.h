// Gradescope's autograder results.json (--gradescope FILE), following its
// published "Autograder Specifications": one test per step (name, score,
// max_score, status "passed"/"failed", output in Markdown with the step's
// reason and best finding, visibility), the total score, the execution time
// and an overall output. A step is worth its points when it passes and
// nothing otherwise (no partial credit per scene); every step is 1 point.
#pragma once

#include "harness/pipeline/step_result.h"

#include <nlohmann/json.hpp>

namespace phongcheck {

[[nodiscard]] nlohmann::ordered_json toGradescope(const RunResult& run, double executionSeconds);

}  // namespace phongcheck
