// JUnit XML for CI (DESIGN.md's mapping): a step is a <testcase>; fail,
// invalid, timeout and crash become <failure>, error becomes <error>,
// skipped becomes <skipped>. The failure text holds where, expected, actual
// and why, as the terminal report does.
#pragma once

#include "harness/pipeline/step_result.h"

#include <string>

namespace phongcheck {

[[nodiscard]] std::string toJunitXml(const RunResult& run, const std::string& suiteName);

}  // namespace phongcheck
