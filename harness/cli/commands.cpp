#include "harness/cli/commands.h"

#include "harness/bind/quantity.h"
#include "harness/cli/arguments.h"
#include "harness/pipeline/check_step.h"
#include "harness/report/atomic_file.h"
#include "harness/report/json_report.h"
#include "harness/report/terminal_report.h"
#include "harness/source/read_source.h"
#include "harness/suite/suite.h"

#include <fmt/format.h>

#include <iostream>
#include <sstream>

namespace phongcheck {
namespace {

int usageError(const std::string& message) {
  std::cerr << "phongcheck: error: " << message << "\n";
  return int(ExitCode::BadUsage);
}

std::optional<Suite> loadSuiteOrReport(const std::string& file) {
  const std::filesystem::path path = file.empty() ? defaultSuitePath() : std::filesystem::path(file);
  if (!std::filesystem::is_regular_file(path)) {
    std::cerr << "phongcheck: error: " << path.string() << ": no such suite file (set --suite or PHONGCHECK_SUITE)\n";
    return std::nullopt;
  }
  auto loaded = loadSuite(path);
  if (!loaded.errors.empty()) {
    for (const auto& d : loaded.errors) std::cerr << formatDiagnostic(d) << "\n";
    std::cerr << "phongcheck: error: the suite " << path.string() << " cannot be used\n";
    return std::nullopt;
  }
  return std::move(loaded.suite);
}

std::string unknownStepMessage(const std::string& id, const Suite& suite) {
  const auto guesses = closestNames(id, suite.ids(), 1);
  return "unknown step '" + id + "'" + (guesses.empty() ? "" : " (did you mean '" + guesses.front() + "'?)") +
         "; `phongcheck steps` lists them";
}

// Finishes any command that checked steps: report, JSON, exit code.
int finish(RunResult run, const CommonOptions& common) {
  run.status = worstOf(run.steps);
  printTerminalReport(std::cout, run);
  if (!common.jsonFile.empty()) {
    if (auto error = writeFileAtomically(common.jsonFile, toJson(run).dump(2) + "\n"); !error.empty()) {
      std::cerr << "phongcheck: error: " << error << "\n";
      return int(ExitCode::InternalError);
    }
  }
  return int(exitCodeFor(run.status));
}

StepResult environmentError(const std::string& id, const std::string& why) {
  StepResult r;
  r.id = id;
  r.status = Status::Error;
  r.reason = why;
  return r;
}

}  // namespace

int runCheck(const CheckCommand& command) {
  const auto suite = loadSuiteOrReport(command.common.suiteFile);
  if (!suite) return int(ExitCode::BadUsage);
  const StepSpec* step = suite->find(command.step);
  if (!step) return usageError(unknownStepMessage(command.step, *suite));
  const auto assignments = parseAssignments(command.binds, command.sets);
  for (const auto& e : assignments.errors) std::cerr << "phongcheck: error: " << e << "\n";
  if (!assignments.errors.empty()) return int(ExitCode::BadUsage);
  auto vertex = readShaderFile(command.vertexFile);
  auto fragment = readShaderFile(command.fragmentFile);
  for (const auto* s : {&vertex, &fragment})
    if (!s->error.empty()) return usageError(s->error);

  RunResult run;
  auto made = makeRenderer({});
  if (!made.renderer) {
    run.steps.push_back(environmentError(step->id, "no GL renderer: " + made.error));
    return finish(std::move(run), command.common);
  }
  run.renderer = made.renderer->describe();
  auto validator = makeGlslangValidator();
  const CheckOptions options{assignments.bindings, assignments.constants, command.common.strict};
  run.steps.push_back(checkStep(*step, {vertex.source, fragment.source}, options, *validator, *made.renderer));
  return finish(std::move(run), command.common);
}

int runRun(const RunCommand& command) {
  if (!command.submission.empty()) {
    return usageError("checking a submission folder (" + command.submission +
                      ") needs a phongcheck.toml manifest, which this version cannot read yet; use `phongcheck check`");
  }
  const auto suite = loadSuiteOrReport(command.common.suiteFile);
  if (!suite) return int(ExitCode::BadUsage);
  std::vector<const StepSpec*> steps;
  if (command.steps.empty()) {
    for (const auto& s : suite->steps) steps.push_back(&s);
  } else {
    std::stringstream ids(command.steps);
    std::string id;
    while (std::getline(ids, id, ',')) {
      const StepSpec* s = suite->find(id);
      if (!s) return usageError(unknownStepMessage(id, *suite));
      steps.push_back(s);
    }
  }
  RunResult run;
  auto made = makeRenderer({});
  if (made.renderer) run.renderer = made.renderer->describe();
  auto validator = makeGlslangValidator();
  for (const StepSpec* step : steps) {
    if (!made.renderer) {
      run.steps.push_back(environmentError(step->id, "no GL renderer: " + made.error));
      continue;
    }
    auto vertex = readShaderFile(step->vertexShader);
    auto fragment = readShaderFile(step->fragmentShader);
    if (!vertex.error.empty() || !fragment.error.empty()) {
      run.steps.push_back(environmentError(step->id, "bundled shader missing: " + vertex.error + fragment.error));
      continue;
    }
    run.steps.push_back(checkStep(*step, {vertex.source, fragment.source}, {{}, {}, command.common.strict}, *validator,
                                  *made.renderer));
  }
  return finish(std::move(run), command.common);
}

int runSteps(const std::string& suiteFile, bool quantities) {
  if (quantities) {
    for (const auto& q : allQuantities()) {
      std::cout << fmt::format("{:<32} {:<12} {}\n", q.perLight ? "light[i]." + std::string(q.name) : std::string(q.name),
                               acceptedTypesText(q.shape), q.meaning);
    }
    return 0;
  }
  const auto suite = loadSuiteOrReport(suiteFile);
  if (!suite) return int(ExitCode::BadUsage);
  for (const auto& step : suite->steps) {
    std::cout << step.id << "  " << step.title << "\n";
    if (!step.lecture.empty()) std::cout << "    " << step.lecture << "\n";
    std::string needs;
    for (const auto& q : step.required) needs += (needs.empty() ? "" : ", ") + quantityName(q);
    std::cout << "    needs: " << (needs.empty() ? "-" : needs) << "\n";
    for (const auto& scene : step.scenes) {
      std::cout << fmt::format("    scene {:<16} {}x{}, sphere {}x{}{}{}\n", scene.name, scene.scene.width, scene.scene.height,
                               scene.slices, scene.stacks, scene.purpose.empty() ? "" : ": ", scene.purpose);
    }
  }
  return 0;
}

}  // namespace phongcheck
