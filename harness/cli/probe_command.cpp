// `phongcheck probe`: an expression's value at a pixel beside the reference's.
#include "harness/cli/command_support.h"
#include "harness/probe/probe_run.h"
#include "harness/report/atomic_file.h"
#include "harness/report/terminal_report.h"
#include "reference/intermediates.h"
#include "reference/mesh.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>

namespace phongcheck {
namespace {

nlohmann::ordered_json numbers(const std::vector<double>& v) {
  auto a = nlohmann::ordered_json::array();
  for (double x : v) a.push_back(std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr));
  return a;
}

std::string formatValues(const std::vector<double>& v) {
  std::string s = v.size() > 1 ? "(" : "";
  for (std::size_t i = 0; i < v.size(); ++i) s += fmt::format("{}{:.5f}", i ? ", " : "", v[i]);
  return s + (v.size() > 1 ? ")" : "");
}

// The renderer matches the reference to ~1e-5; 1e-3 leaves room for the
// student's own (fp32) arithmetic order.
bool agrees(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(std::abs(a[i] - b[i]) <= 1e-3)) return false;
  return true;
}

}  // namespace

int runProbe(const ProbeCommand& command) {
  const CheckCommand& c = command.check;
  PairCommand prepared = preparePairCommand(c);
  if (prepared.exitCode) return *prepared.exitCode;
  for (const auto& d : prepared.problems) std::cerr << formatDiagnostic(d) << "\n";
  if (!prepared.problems.empty()) return int(ExitCode::BadUsage);
  const StepSpec* step = prepared.step;
  const auto& assignments = prepared.assignments;
  const ShaderPair& pair = prepared.shaders;
  ProbeRequest request;
  request.expression = command.expression;
  if (command.afterLine > 0) request.afterLine = command.afterLine;
  if (command.stage == "vertex") request.stage = Stage::Vertex;
  else if (command.stage == "fragment") request.stage = Stage::Fragment;
  else if (!command.stage.empty()) return usageError("--stage is vertex or fragment");
  request.scene = command.scene;
  if (!command.pixel.empty()) {
    int x = 0, y = 0;
    if (std::sscanf(command.pixel.c_str(), "%d,%d", &x, &y) != 2) return usageError("--pixel X,Y, like --pixel 96,80");
    request.pixel = std::pair{x, y};
  }
  const CheckOptions options = optionsFor(c.common, *step, assignments.bindings, {}, assignments.constants);

  auto state = std::make_shared<WorkerState>();
  const WorkerJob job = [&, state](std::size_t) -> JobResult {
    if (!state->renderer) state->renderer = makeRenderer({});
    if (!state->renderer->renderer) return {decidedStep(step->id, Status::Error, "no GL renderer: " + state->renderer->error), "", {}};
    if (!state->validator) state->validator = makeGlslangValidator();
    ProbeOutcome p = runProbe(*step, pair, options, request, *state->validator, *state->renderer->renderer);
    return {p.step, state->renderer->renderer->describe(),
            {{"stage", p.stage}, {"type", p.type}, {"scene", p.scene}, {"x", p.x}, {"y", p.y}, {"value", numbers(p.value)}}};
  };
  JobResult result = runJobs(1, job, [&](std::size_t) { return step->id; }, poolOptions(c.common, 1)).front();
  if (result.step.status != Status::Pass) {
    RunResult run;
    run.steps.push_back(result.step);
    run.status = result.step.status;
    printTerminalReport(std::cout, run);
    return int(exitCodeFor(run.status));
  }
  const auto& e = result.extra;
  std::vector<double> value;
  for (const auto& v : e["value"]) value.push_back(v.is_null() ? NAN : v.get<double>());
  const int x = e["x"], y = e["y"];
  const SceneSpec* scene = &step->scenes.front();
  for (const auto& s : step->scenes)
    if (s.name == e["scene"].get<std::string>()) scene = &s;
  const auto mesh = meshFor(*scene);
  const auto ref = reference::intermediatesAt(scene->scene, mesh, step->model, x, y, scene->edgeBandPixels);

  const std::string where = command.afterLine > 0 ? "after line " + std::to_string(command.afterLine) : "at the end of main()";
  std::cout << "probe " << command.expression << " (" << e["type"].get<std::string>() << ", " << e["stage"].get<std::string>()
            << " shader, " << where << "), scene " << scene->name << ", pixel (" << x << ", " << y << ")\n";
  std::cout << "  yours:     " << formatValues(value) << "\n";
  if (!ref.covered) std::cout << "  the reference has no surface at this pixel (background); try --pixel\n";
  std::cout << "  reference at this pixel:\n";
  std::vector<std::string> matches;
  auto report = nlohmann::ordered_json::array();
  for (const auto& v : ref.values) {
    const bool match = agrees(value, v.value);
    const std::string label = v.name + (v.space.empty() ? "" : " (" + v.space + ")");
    if (match) matches.push_back(label);
    std::cout << fmt::format("    {:<18} {}{}\n", label, formatValues(v.value), match ? "   = yours" : "");
    report.push_back(nlohmann::ordered_json{{"name", v.name}, {"space", v.space}, {"value", numbers(v.value)}});
  }
  std::cout << (matches.empty() ? "  matches none of the reference's quantities here\n" : "");
  if (!c.common.jsonFile.empty()) {
    nlohmann::ordered_json j{{"tool", "phongcheck"}, {"probe", {{"expression", command.expression}, {"type", e["type"]},
                             {"stage", e["stage"]}, {"scene", scene->name}, {"pixel", {{"x", x}, {"y", y}}}, {"value", numbers(value)}}},
                             {"reference", report}, {"matches", matches}};
    if (auto error = writeFileAtomically(c.common.jsonFile, j.dump(2) + "\n"); !error.empty()) {
      std::cerr << "phongcheck: error: " << error << "\n";
      return int(ExitCode::InternalError);
    }
  }
  return 0;
}

}  // namespace phongcheck
