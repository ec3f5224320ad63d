#include "harness/report/terminal_report.h"

#include "harness/core/terminal.h"

#include <fmt/format.h>

#include <map>

namespace phongcheck {
namespace {

std::string ms(double v) { return v > 0.0 ? fmt::format("{:.1f} ms", v) : "-"; }

std::string maxErrorOf(const StepResult& step) {
  double worst = -1.0;
  for (const auto& s : step.scenes)
    if (s.comparison) worst = std::max(worst, s.comparison->maxError);
  return worst < 0.0 ? "-" : fmt::format("{:.5f}", worst);
}

std::string failingOf(const StepResult& step) {
  long failing = 0, compared = 0;
  bool any = false;
  for (const auto& s : step.scenes) {
    if (!s.comparison) continue;
    any = true;
    failing += s.comparison->failingPixels;
    compared += s.comparison->comparedPixels + s.comparison->edgePixels;
  }
  return any ? fmt::format("{}/{}", failing, compared) : "-";
}

// The status padded to `width`, coloured where `out` takes colour (core/terminal.h).
void writeStatus(std::ostream& out, Status s, int width) {
  const std::string text = fmt::format("{:<{}}", statusName(s), width);
  switch (s) {
    case Status::Pass: return writeColoured(out, Colour::Green, text);
    case Status::Fail: return writeColoured(out, Colour::Red, text);
    case Status::Invalid:
    case Status::Timeout:
    case Status::Crash: return writeColoured(out, Colour::Magenta, text);
    case Status::Error: return writeColoured(out, Colour::Yellow, text);
    case Status::Skipped: return writeColoured(out, Colour::Dim, text);
  }
}

}  // namespace

std::string summaryLine(const RunResult& run) {
  std::map<Status, int> counts;
  for (const auto& s : run.steps) ++counts[s.status];
  std::string parts;
  for (Status s : kAllStatuses) {
    if (counts[s] == 0) continue;
    parts += fmt::format("{}{} {}", parts.empty() ? "" : ", ", counts[s], statusName(s));
  }
  return fmt::format("{}: {} step{}: {}", statusName(run.status), run.steps.size(), run.steps.size() == 1 ? "" : "s",
                     parts.empty() ? "none checked" : parts);
}

void printSummaryLine(std::ostream& out, const RunResult& run) {
  const std::string line = summaryLine(run);
  const std::size_t status = statusName(run.status).size();
  writeStatus(out, run.status, 0);
  out << line.substr(status) << "\n";
}

void printReportHeader(std::ostream& out, const std::string& renderer) {
  if (!renderer.empty()) out << "renderer: " << renderer << "\n";
  out << fmt::format("{:<24} {:<8} {:>9} {:>15} {:>10} {:>10} {:>11}\n", "STEP", "STATUS", "MAX ERR", "FAILING PX",
                     "VALIDATE", "COMPILE", "FIRST DRAW");
}

void printTerminalReport(std::ostream& out, const RunResult& run) {
  printReportHeader(out, run.renderer);
  std::set<std::string> warningsShown;
  for (const auto& step : run.steps) printStep(out, step, warningsShown);
  printSummaryLine(out, run);
}

void printStep(std::ostream& out, const StepResult& step, std::set<std::string>& warningsShown) {
  out << fmt::format("{:<24} ", step.id);
  writeStatus(out, step.status, 8);
  out << fmt::format(" {:>9} {:>15} {:>10} {:>10} {:>11}\n", maxErrorOf(step), failingOf(step), ms(step.timings.validateMs),
                     ms(step.timings.compileMs), ms(step.timings.firstDrawMs));
  if (!step.vertexSource.empty()) out << "  checked " << step.vertexSource << " + " << step.fragmentSource << "\n";
  for (const auto& scene : step.scenes) {
    out << fmt::format("  {:<22} ", scene.name);
    writeStatus(out, scene.status, 8);
    out << fmt::format(" {:>9} {:>15}   draw {}, reference {}, compare {}\n",
                       scene.comparison ? fmt::format("{:.5f}", scene.comparison->maxError) : "-",
                       scene.comparison ? fmt::format("{}/{}", scene.comparison->failingPixels,
                                                      scene.comparison->comparedPixels + scene.comparison->edgePixels)
                                        : "-",
                       ms(scene.drawMs), ms(scene.referenceMs), ms(scene.compareMs));
    if (!scene.reason.empty()) out << "    " << scene.reason << "\n";
    if (!scene.variant.empty()) out << "    matched the accepted variant " << scene.variant << "\n";
  }
  if (!step.reason.empty()) out << "  " << step.reason << "\n";
  // The best few findings; the JSON report has them all.
  constexpr std::size_t kShown = 3;
  for (std::size_t i = 0; i < step.findings.size() && i < kShown; ++i) {
    out << "  " << findingLine(step.findings[i]) << "\n";
  }
  if (step.findings.size() > kShown) out << "  (" << step.findings.size() - kShown << " more findings in the JSON report)\n";
  for (const auto& d : step.diagnostics) out << "  " << formatDiagnostic(d) << "\n";
  std::size_t repeated = 0;
  for (const auto& w : step.warnings) {
    if (warningsShown.insert(w).second) out << "  warning: " << w << "\n";
    else ++repeated;
  }
  if (repeated > 0) out << "  (" << repeated << (repeated == 1 ? " warning" : " warnings") << " as for a step above)\n";
  out.flush();  // a long run shows each step as it finishes
}

}  // namespace phongcheck
