// The per-step table a person reads in a terminal, with every diagnostic in
// file:line:col form and, for a pixel failure, where, expected vs actual and
// how many.
#pragma once

#include "harness/pipeline/step_result.h"

#include <ostream>

namespace phongcheck {

void printTerminalReport(std::ostream& out, const RunResult& run);
[[nodiscard]] std::string summaryLine(const RunResult& run);

}  // namespace phongcheck
