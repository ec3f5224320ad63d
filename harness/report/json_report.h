// The JSON report (DESIGN.md "The JSON report"): fields other tools rely on.
#pragma once

#include "harness/pipeline/step_result.h"

#include <nlohmann/json.hpp>

namespace phongcheck {

[[nodiscard]] nlohmann::ordered_json toJson(const RunResult& run);

}  // namespace phongcheck
