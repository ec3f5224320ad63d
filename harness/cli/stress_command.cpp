// `phongcheck stress`: the stress catalogue's extreme scenes, each with its
// step's shaders, as a table of outcome, max error, tolerance range, NaN
// pixels and pixels with no defined answer. It passes when every scene does
// what the catalogue expects of a correct shader.
#include "harness/report/json_text.h"
#include "harness/cli/progress_line.h"
#include "harness/cli/command_support.h"
#include "harness/core/json_number.h"
#include "harness/cli/step_plan.h"
#include "harness/pipeline/precision_check.h"
#include "harness/report/json_report.h"
#include "harness/suite/stress.h"
#include "reference/reference_image.h"

#include <fmt/format.h>

#include <iostream>

namespace phongcheck {
namespace {

struct StressRow {
  const StressStep* stress = nullptr;
  std::size_t scene = 0;
  const StepResult* step = nullptr;
  const SceneResult* result = nullptr; // null: the step never reached its scenes
  Status outcome = Status::Skipped;
  [[nodiscard]] bool asExpected() const { return outcome == stress->expected[scene]; }
};

std::string toleranceRange(const Comparison& c) {
  return c.maxAllowed > c.minAllowed * 1.001 ? fmt::format("{:.4f}–{:.4f}", c.minAllowed, c.maxAllowed)
                                             : fmt::format("{:.4f}", c.minAllowed);
}

std::string undefinedText(const Comparison& c) {
  std::string out;
  for (int k = 1; k < reference::kUndefinedKinds; ++k) {
    if (const int n = c.undefinedByCause[std::size_t(k)]; n > 0)
      out += fmt::format("{}{} px: {}", out.empty() ? "" : "; ", n, reference::undefinedReason(reference::Undefined(k)));
  }
  return out;
}

// The double reference against long double over every defined point of the catalogue.
struct LongDoubleCheck {
  double largestRelativeError = 0.0;
  std::string where;
  long points = 0;
};

LongDoubleCheck checkAgainstLongDouble(const StressCatalogue& catalogue) {
  LongDoubleCheck out;
  for (const auto& s : catalogue.steps) {
    for (const auto& scene : s.step.scenes) {
      reference::PrecisionAudit audit;
      (void)reference::renderReference(scene.scene, meshFor(scene), s.step.model, scene.edgeBandPixels, &audit);
      out.points += audit.points;
      if (audit.largestRelativeError >= out.largestRelativeError) {
        out.largestRelativeError = audit.largestRelativeError;
        out.where = s.step.id + "/" + scene.name;
      }
    }
  }
  return out;
}

// Visible NaN pixels, and beside them those the NaN search found its source making (shown or hidden).
std::string nanColumn(const Comparison& c, const SceneResult& r) {
  return r.nanSource.empty() ? std::to_string(c.nanPixels) : fmt::format("{}/{}", c.nanPixels, r.nanSourcePixels);
}

void printTable(const std::vector<StressRow>& rows) {
  std::cout << fmt::format("{:<24} {:<26} {:<8} {:<8} {:>9} {:>15} {:>9} {:>9}\n", "STEP", "SCENE", "OUTCOME", "EXPECTED", "MAX ERR",
                           "TOLERANCE", "NAN PX", "UNDEF PX");
  for (const auto& row : rows) {
    const SceneSpec& spec = row.stress->step.scenes[row.scene];
    const Comparison* c = row.result && row.result->comparison ? &*row.result->comparison : nullptr;
    std::cout << fmt::format("{:<24} {:<26} {:<8} {:<8} {:>9} {:>15} {:>9} {:>9}{}\n", row.stress->step.id, spec.name,
                             statusName(row.outcome), statusName(row.stress->expected[row.scene]),
                             c ? fmt::format("{:.5f}", c->maxError) : "-", c ? toleranceRange(*c) : "-",
                             c ? nanColumn(*c, *row.result) : "-", c ? std::to_string(c->undefinedPixels) : "-",
                             row.asExpected() ? "" : "   <- not as expected");
  }
}

void printDetails(const std::vector<StressRow>& rows) {
  for (const auto& row : rows) {
    const SceneSpec& spec = row.stress->step.scenes[row.scene];
    const Comparison* c = row.result && row.result->comparison ? &*row.result->comparison : nullptr;
    const std::string undefined = c ? undefinedText(*c) : "";
    const std::string nanSource = row.result ? row.result->nanSource : "";
    if (row.asExpected() && undefined.empty() && nanSource.empty()) continue;
    std::cout << "\n" << row.stress->step.id << " / " << spec.name << ": " << spec.purpose << "\n";
    if (!undefined.empty()) std::cout << "  not compared: " << undefined << "\n";
    if (!nanSource.empty() && row.result->status == Status::Pass) {
      std::cout << "  unstable: " << nanSource << (c && c->nanPixels == 0 ? " (hidden: the output shows no NaN)" : "") << "\n";
    }
    const std::string& reason = row.result ? row.result->reason : row.step->reason;
    if (!reason.empty()) std::cout << "  " << reason << "\n";
    // A passing scene's diagnosis is its instability, said above.
    if (row.result && row.result->status != Status::Pass && !row.result->diagnosis.empty())
      std::cout << "  diagnosis: " << row.result->diagnosis << "\n";
    if (!row.result)
      for (const auto& d : row.step->diagnostics) std::cout << "  " << formatDiagnostic(d) << "\n";
  }
}

// A step's drift under fp16, as its worker sends it and the JSON report writes it.
struct PrecisionAnswer {
  std::string step;
  PrecisionDrift drift;
};

void to_json(nlohmann::json& j, const PrecisionAnswer& a) {
  const PrecisionDrift& d = a.drift;
  if (!d.error.empty()) {
    j = {{"step", a.step}, {"error", d.error}};
    return;
  }
  j = {{"step", a.step}, {"scene", d.scene}, {"drifting_pixels", d.driftingPixels}, {"max_drift", d.maxDrift},
       {"x", d.x}, {"y", d.y}, {"error", d.error}};
}

void from_json(const nlohmann::json& j, PrecisionAnswer& a) {
  PrecisionDrift& d = a.drift;
  j.at("step").get_to(a.step);
  d.error = j.value("error", std::string());
  if (!d.error.empty()) return;
  j.at("scene").get_to(d.scene);
  j.at("drifting_pixels").get_to(d.driftingPixels);
  d.maxDrift = numberFrom(j.at("max_drift"));
  j.at("x").get_to(d.x);
  j.at("y").get_to(d.y);
}

// Each checked step's first ladder scene, as written and with mediump as
// highp, in workers of their own: the fp32 override is per process.
std::vector<PrecisionAnswer> precisionOf(const std::vector<PlannedStep>& planned, const Suite& suite, const CommonOptions& common) {
  std::vector<const PlannedStep*> rows;
  for (const auto& p : planned)
    if (!p.decided) rows.push_back(&p);
  auto state = std::make_shared<WorkerState>();
  const WorkerJob job = [&rows, &suite, state](std::size_t i, const SendProvisional&) -> JobResult {
    const PlannedStep& p = *rows[i];
    if (!state->renderer) state->renderer = makeRenderer({.forceFp32 = false});
    if (!state->renderer->renderer) return {decidedStep(p.spec->id, Status::Error, "no GL renderer: " + state->renderer->error), "", {}};
    if (!state->validator) state->validator = makeGlslangValidator();
    const SceneSpec& scene = suite.find(p.spec->id)->scenes.front();
    ShaderPair shaders;
    if (auto unreadable = readPair(*p.spec, p.sources, shaders)) return {std::move(*unreadable), "", {}};
    const PrecisionDrift d = checkPrecision(*p.spec, scene, shaders, p.options, *state->validator, *state->renderer->renderer);
    return {decidedStep(p.spec->id, Status::Pass, ""), state->renderer->renderer->describe(), PrecisionAnswer{p.spec->id, d}};
  };
  ProgressLine progress("precision: mediump as fp16", rows.size());
  auto results = runJobs(rows.size(), job, [&](std::size_t i) { return rows[i]->spec->id; }, poolOptions(common, rows.size()),
                         [&](std::size_t, const JobResult&) { progress.advance(); });
  std::vector<PrecisionAnswer> out;
  for (std::size_t i = 0; i < results.size(); ++i) {
    PrecisionAnswer answer = answerAs<PrecisionAnswer>(results[i]);
    if (results[i].answer.is_null()) answer = {rows[i]->spec->id, {.error = results[i].step.reason}};
    out.push_back(std::move(answer));
  }
  return out;
}

void printPrecision(const std::vector<PrecisionAnswer>& drifts) {
  std::cout << "\nprecision: mediump as phones run it (fp16) against the same shaders with mediump = highp\n";
  std::cout << fmt::format("{:<24} {:<26} {:>10} {:>12}\n", "STEP", "SCENE", "MAX DRIFT", "DRIFTING PX");
  for (const auto& [step, d] : drifts) {
    if (!d.error.empty()) {
      std::cout << fmt::format("{:<24} {}\n", step, "not checked: " + d.error);
      continue;
    }
    const int drifting = d.driftingPixels;
    std::cout << fmt::format("{:<24} {:<26} {:>10.5f} {:>12}\n", step, d.scene, d.maxDrift, drifting);
    if (drifting > 0) {
      std::cout << fmt::format("  warning: {} pixels change by more than the canvas tolerance when mediump runs as fp16, up to {:.4f} at "
                               "({}, {}); phones do this: declare `precision highp float;` where it matters\n",
                               drifting, d.maxDrift, d.x, d.y);
    }
  }
}

}  // namespace

int runStress(const StressCommand& command) {
  const auto suite = loadSuiteOrReport(command.common.suiteFile);
  if (!suite) return int(ExitCode::BadUsage);
  const std::filesystem::path file = command.catalogue.empty() ? defaultStressPath(*suite) : std::filesystem::path(command.catalogue);
  const auto loaded = loadStressCatalogue(file, *suite);
  if (!loaded.errors.empty()) {
    for (const auto& d : loaded.errors) std::cerr << formatDiagnostic(d) << "\n";
    std::cerr << "phongcheck: error: the stress catalogue cannot be used; nothing was checked\n";
    return int(ExitCode::BadUsage);
  }
  const StressCatalogue& catalogue = loaded.catalogue;

  std::optional<Manifest> manifest;
  if (!loadSubmission(command.submission, *suite, manifest)) return int(ExitCode::BadUsage);
  std::vector<const StepSpec*> steps;
  for (const auto& s : catalogue.steps) steps.push_back(&s.step);
  auto planned = planSteps(steps, manifest ? &*manifest : nullptr, {}, command.common);
  for (auto& p : planned) p.options.explainHiddenNan = true;
  const std::vector<PrecisionAnswer> drifts = precisionOf(planned, *suite, command.common);
  RunResult run;
  {
    ProgressLine progress("stress scenes", planned.size());
    run = checkInWorkers(std::move(planned), command.common, [&](const StepResult&, const std::string&) { progress.advance(); });
  }

  std::vector<StressRow> rows;
  std::string leftOut;
  for (const auto& s : catalogue.steps) {
    const StepResult* step = nullptr;
    for (const auto& r : run.steps)
      if (r.id == s.step.id) step = &r;
    if (!step) {
      leftOut += (leftOut.empty() ? "" : ", ") + s.step.id;
      continue;
    }
    for (std::size_t i = 0; i < s.step.scenes.size(); ++i) {
      StressRow row{&s, i, step, nullptr, step->status};
      if (step && i < step->scenes.size()) {
        row.result = &step->scenes[i];
        row.outcome = row.result->status;
      }
      rows.push_back(row);
    }
  }
  if (!run.renderer.empty()) std::cout << "renderer: " << run.renderer << "\n";
  std::cout << "stress catalogue: " << file.string() << "\n";
  printTable(rows);
  std::cout << "(NAN PX: pixels shown as NaN / where the NaN search found its source making NaN or Inf, shown or hidden)\n";
  if (!leftOut.empty()) std::cout << "left out (the submission maps no shaders to them): " << leftOut << "\n";
  printDetails(rows);

  printPrecision(drifts);
  const LongDoubleCheck exact = checkAgainstLongDouble(catalogue);
  std::cout << fmt::format("\nreference against long double: largest relative error {:.2e} over {} points (at {})\n",
                           exact.largestRelativeError, exact.points, exact.where);
  const long unexpected = std::count_if(rows.begin(), rows.end(), [](const StressRow& r) { return !r.asExpected(); });
  std::cout << fmt::format("{}: {} scenes, {} as expected\n", unexpected ? "fail" : "pass", rows.size(), rows.size() - unexpected);

  std::string json;
  if (!command.common.jsonFile.empty()) {
    auto j = toJson(run);
    auto table = nlohmann::ordered_json::array();
    for (const auto& row : rows) {
      const SceneSpec& spec = row.stress->step.scenes[row.scene];
      table.push_back({{"step", row.stress->step.id}, {"scene", spec.name}, {"purpose", spec.purpose},
                       {"outcome", statusName(row.outcome)}, {"expected", statusName(row.stress->expected[row.scene])},
                       {"as_expected", row.asExpected()}});
    }
    j["stress"] = {{"catalogue", file.string()}, {"scenes", table}, {"precision", nlohmann::json(drifts)},
                   {"reference_long_double", {{"largest_relative_error", exact.largestRelativeError}, {"points", exact.points},
                                              {"at", exact.where}}}};
    json = jsonText(std::move(j), 2);
  }
  const HtmlPage page{"phongcheck stress", command.submission.empty() ? "the bundled shaders" : command.submission};
  if (!writeReportFiles(run, command.common, json, page)) return int(ExitCode::InternalError);
  return unexpected ? int(ExitCode::SomeDidNotPass) : int(ExitCode::AllPassed);
}

}  // namespace phongcheck
