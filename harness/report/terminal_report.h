// The per-step table a person reads in a terminal, with every diagnostic in
// file:line:col form and, for a pixel failure, where, expected vs actual and
// how many.
#pragma once

#include "harness/pipeline/step_result.h"

#include <ostream>
#include <set>
#include <string>

namespace phongcheck {

void printTerminalReport(std::ostream& out, const RunResult& run);
// The same report in pieces, for printing steps as they finish: the
// renderer line (when known), the table's header, one step, the summary.
void printReportHeader(std::ostream& out, const std::string& renderer);
// A warning already in `warningsShown` is not printed again (a run's steps
// share programs, and the same unbound input is said once); it is added.
void printStep(std::ostream& out, const StepResult& step, std::set<std::string>& warningsShown);
[[nodiscard]] std::string summaryLine(const RunResult& run);
// The summary line, its status coloured where `out` takes colour (core/terminal.h).
void printSummaryLine(std::ostream& out, const RunResult& run);

}  // namespace phongcheck
