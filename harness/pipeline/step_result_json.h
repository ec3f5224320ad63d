// StepResult ↔ JSON. The JSON report is built from this, and workers send
// their results to the parent in this form, so the two can never drift.
#pragma once

#include "harness/pipeline/step_result.h"

#include <nlohmann/json.hpp>

namespace phongcheck {

[[nodiscard]] nlohmann::ordered_json stepToJson(const StepResult& step);
// Throws nlohmann::json::exception on a malformed message.
[[nodiscard]] StepResult stepFromJson(const nlohmann::json& j);

}  // namespace phongcheck
