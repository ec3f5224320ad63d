#include "harness/cli/commands.h"

#include "harness/bind/quantity.h"
#include "harness/cli/arguments.h"
#include "harness/pipeline/check_step.h"
#include "harness/report/atomic_file.h"
#include "harness/report/json_report.h"
#include "harness/report/junit_report.h"
#include "harness/report/terminal_report.h"
#include "harness/source/read_source.h"
#include "harness/submission/manifest.h"
#include "harness/suite/suite.h"
#include "harness/worker/worker_pool.h"

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "harness/cli/command_support.h"

namespace phongcheck {
namespace {

// One row of the report: a step to check in a worker, or one already decided
// (its sources could not be read, or --require asked for a step not mapped).
struct PlannedStep {
  const StepSpec* spec = nullptr;
  std::optional<StepResult> decided;
  ShaderPair shaders;
  CheckOptions options;
};

// "a,b,c" → ids, each known to the suite; else a usage message.
std::optional<std::set<std::string>> stepIds(const std::string& list, const Suite& suite, std::string& error) {
  std::set<std::string> ids;
  if (list == "all") {
    for (const auto& s : suite.steps) ids.insert(s.id);
    return ids;
  }
  std::stringstream in(list);
  std::string id;
  while (std::getline(in, id, ',')) {
    if (id.empty()) continue;
    if (!suite.find(id)) {
      error = unknownStepMessage(id, suite);
      return std::nullopt;
    }
    ids.insert(id);
  }
  return ids;
}

// A per-step source problem: that step is invalid, the run goes on.
std::optional<StepResult> readPair(const StepSpec& spec, const SourceRef* vertex, const SourceRef* fragment, ShaderPair& pair) {
  const std::filesystem::path paths[2] = {vertex ? vertex->file : spec.vertexShader, fragment ? fragment->file : spec.fragmentShader};
  const SourceRef* refs[2] = {vertex, fragment};
  std::vector<Diagnostic> problems;
  ShaderSource* out[2] = {&pair.vertex, &pair.fragment};
  for (int i = 0; i < 2; ++i) {
    auto read = refs[i] ? readShaderRef(paths[i], refs[i]->selector, refs[i]->shownFile) : readShaderFile(paths[i]);
    if (!read.error.empty()) {
      problems.push_back(read.diagnostic());
      continue;
    }
    *out[i] = std::move(read.source);
  }
  if (problems.empty()) return std::nullopt;
  return decidedStep(spec.id, Status::Invalid, "this step's shader sources cannot be used", std::move(problems));
}

int checkPlanned(std::vector<PlannedStep> planned, const CommonOptions& common) {
  std::vector<std::size_t> jobRows;
  for (std::size_t i = 0; i < planned.size(); ++i)
    if (!planned[i].decided) jobRows.push_back(i);

  auto state = std::make_shared<WorkerState>();  // empty in the parent; filled in each worker
  const WorkerJob job = [&planned, &jobRows, state](std::size_t index) -> JobResult {
    const PlannedStep& p = planned[jobRows[index]];
    injectFaultFor(p.spec->id);
    if (!state->renderer) state->renderer = makeRenderer({});
    if (!state->renderer->renderer) return {decidedStep(p.spec->id, Status::Error, "no GL renderer: " + state->renderer->error), ""};
    if (!state->validator) state->validator = makeGlslangValidator();
    return {checkStep(*p.spec, p.shaders, p.options, *state->validator, *state->renderer->renderer),
            state->renderer->renderer->describe()};
  };
  auto results = runJobs(jobRows.size(), job, [&](std::size_t i) { return planned[jobRows[i]].spec->id; },
                         poolOptions(common, jobRows.size()));

  RunResult run;
  for (std::size_t i = 0; i < jobRows.size(); ++i) {
    planned[jobRows[i]].decided = std::move(results[i].step);
    if (run.renderer.empty()) run.renderer = results[i].renderer;
  }
  for (auto& p : planned) run.steps.push_back(std::move(*p.decided));
  run.status = worstOf(run.steps);

  printTerminalReport(std::cout, run);
  int code = int(exitCodeFor(run.status));
  const std::pair<std::string, std::string> reports[] = {
      {common.jsonFile, common.jsonFile.empty() ? "" : toJson(run).dump(2) + "\n"},
      {common.junitFile, common.junitFile.empty() ? "" : toJunitXml(run, "phongcheck")}};
  for (const auto& [file, contents] : reports) {
    if (file.empty()) continue;
    if (auto error = writeFileAtomically(file, contents); !error.empty()) {
      std::cerr << "phongcheck: error: " << error << "\n";
      code = int(ExitCode::InternalError);
    }
  }
  return code;
}

// The lecture's quantities a step's scenes give a value; the rest are sent
// neutral (Ke = Ka = Ks = 0, Ia = 0, Se = 1), so a step never asks for them.
std::string termsUsed(const StepSpec& step) {
  if (step.model.kind == reference::ModelKind::NormalsAsColour) return "the normal attribute";
  if (step.model.kind == reference::ModelKind::NDotL) return "N, the light position";
  bool ke = false, ia = false, id = false, is = false, att = false;
  std::size_t lights = 0;
  for (const auto& scene : step.scenes) {
    lights = std::max(lights, scene.scene.lights.size());
    ke = ke || scene.scene.material.emissive != glm::dvec3(0.0);
    for (const auto& l : scene.scene.lights) {
      ia = ia || l.ambient * scene.scene.material.ambient != glm::dvec3(0.0);
      id = id || l.diffuse * scene.scene.material.diffuse != glm::dvec3(0.0);
      is = is || (step.model.lighting.specular != reference::Specular::None && l.specular * scene.scene.material.specular != glm::dvec3(0.0));
      att = att || l.attenuation != reference::Attenuation::None;
    }
  }
  std::string out = std::to_string(lights) + (lights == 1 ? " light" : " lights");
  if (ke) out += ", Ke";
  if (ia) out += ", Ia·Ka";
  if (id) out += ", Id·Kd";
  if (is) out += std::string(", Is·Ks·") + (step.model.lighting.specular == reference::Specular::Phong ? "(R·V)^Se" : "(N·H)^Se");
  if (att) out += ", attenuation";
  out += step.model.evaluation == reference::Evaluation::PerVertex ? "; per vertex" : "; per pixel";
  return out;
}

}  // namespace

int runCheck(const CheckCommand& command) {
  PairCommand prepared = preparePairCommand(command);
  if (prepared.exitCode) return *prepared.exitCode;
  PlannedStep p;
  p.spec = prepared.step;
  p.shaders = std::move(prepared.shaders);
  if (!prepared.problems.empty()) {
    p.decided = decidedStep(p.spec->id, Status::Invalid, "this step's shader sources cannot be used", prepared.problems);
  }
  p.options = optionsFor(command.common, *p.spec, prepared.assignments.bindings, {}, prepared.assignments.constants);
  std::vector<PlannedStep> planned;
  planned.push_back(std::move(p));
  return checkPlanned(std::move(planned), command.common);
}

int runRun(const RunCommand& command) {
  const auto suite = loadSuiteOrReport(command.common.suiteFile);
  if (!suite) return int(ExitCode::BadUsage);
  std::string error;
  std::optional<std::set<std::string>> only, required = std::set<std::string>{};
  if (!command.steps.empty() && !(only = stepIds(command.steps, *suite, error))) return usageError(error);
  if (!command.require.empty() && !(required = stepIds(command.require, *suite, error))) return usageError(error);

  std::optional<Manifest> manifest;
  if (!command.submission.empty()) {
    auto loaded = loadManifest(command.submission, *suite);
    if (!loaded.errors.empty()) {
      for (const auto& d : loaded.errors) std::cerr << formatDiagnostic(d) << "\n";
      std::cerr << "phongcheck: error: the manifest cannot be used; nothing was checked\n";
      return int(ExitCode::BadUsage);
    }
    manifest = std::move(loaded.manifest);
  }

  std::vector<PlannedStep> planned;
  for (const auto& spec : suite->steps) {  // suite order: the report's order
    if (only && !only->count(spec.id)) continue;
    PlannedStep p;
    p.spec = &spec;
    const ManifestStep* mapped = manifest ? manifest->find(spec.id) : nullptr;
    if (manifest && !mapped) {
      if (!required->count(spec.id)) continue;
      p.decided = decidedStep(spec.id, Status::Invalid,
                              "the manifest maps no shaders to this step, which --require asks for; add [step.\"" + spec.id +
                                  "\"] to " + manifest->file.string());
    } else {
      p.decided = readPair(spec, mapped ? &mapped->vertex : nullptr, mapped ? &mapped->fragment : nullptr, p.shaders);
      p.options = manifest ? optionsFor(command.common, spec, {}, manifest->bindings, mapped->constants)
                           : optionsFor(command.common, spec, {}, {}, {});
    }
    planned.push_back(std::move(p));
  }
  if (planned.empty()) return usageError("no step to check: --steps names none that the manifest maps");
  return checkPlanned(std::move(planned), command.common);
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
    std::cout << "    uses: " << termsUsed(step) << "\n";
    if (!step.variants.empty()) {
      std::string accepted;
      for (const auto& v : step.variants) accepted += (accepted.empty() ? "" : ", ") + v;
      std::cout << "    also accepted: " << accepted << "\n";
    }
    for (const auto& scene : step.scenes) {
      std::cout << fmt::format("    scene {:<16} {}x{}, sphere {}x{}{}{}\n", scene.name, scene.scene.width, scene.scene.height,
                               scene.slices, scene.stacks, scene.purpose.empty() ? "" : ": ", scene.purpose);
    }
  }
  return 0;
}

}  // namespace phongcheck
