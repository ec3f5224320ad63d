#include "harness/cli/commands.h"

#include "harness/bind/quantity.h"
#include "harness/cli/arguments.h"
#include "harness/cli/step_plan.h"
#include "harness/pipeline/check_step.h"
#include "harness/report/output_file.h"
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
  CommonOptions common = command.common;
  if (auto points = loadPointsOrReport(common.pointsFile, *prepared.suite)) common.points = *points;
  else return int(ExitCode::BadUsage);
  PlannedStep p;
  p.spec = prepared.step;
  p.sources = std::move(prepared.sources);
  p.options = optionsFor(common, *p.spec, prepared.assignments.bindings, {}, prepared.assignments.constants);
  std::vector<PlannedStep> planned;
  planned.push_back(std::move(p));
  return checkAndReport(std::move(planned), common,
                        {"phongcheck check", command.step + ": " + command.vertexFile + " + " + command.fragmentFile});
}

int runRun(const RunCommand& command) {
  const auto suite = loadSuiteOrReport(command.common.suiteFile);
  if (!suite) return int(ExitCode::BadUsage);
  CommonOptions common = command.common;
  if (auto points = loadPointsOrReport(common.pointsFile, *suite)) common.points = *points;
  else return int(ExitCode::BadUsage);
  std::string error;
  const auto steps = selectedSteps(command.steps, *suite, error);
  if (!steps) return usageError(error);
  std::optional<std::set<std::string>> required = std::set<std::string>{};
  if (!command.require.empty() && !(required = stepIds(command.require, *suite, error))) return usageError(error);

  std::optional<Manifest> manifest;
  if (!loadSubmission(command.submission, *suite, manifest)) return int(ExitCode::BadUsage);

  if (manifest) {
    std::error_code ec;
    const auto relative = std::filesystem::relative(manifest->directory, std::filesystem::current_path(ec), ec);
    common.annotationRoot = ec || relative == "." ? "" : relative.string();
  }
  std::vector<PlannedStep> planned = planSteps(*steps, manifest ? &*manifest : nullptr, *required, common);
  if (planned.empty()) return usageError("no step to check: --steps names none that the manifest maps");
  // Only a run of every step knows that no program has a name the manifest gives.
  const Manifest* namesFrom = manifest && command.steps.empty() ? &*manifest : nullptr;
  return checkAndReport(std::move(planned), common,
                        {"phongcheck run", command.submission.empty() ? "the bundled shaders" : command.submission}, namesFrom);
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
