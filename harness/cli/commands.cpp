#include "harness/cli/commands.h"

#include "harness/bind/quantity.h"
#include "harness/cli/arguments.h"
#include "harness/pipeline/check_step.h"
#include "harness/probe/probe_run.h"
#include "harness/report/atomic_file.h"
#include "reference/intermediates.h"
#include "reference/mesh.h"
#include "harness/report/json_report.h"
#include "harness/report/junit_report.h"
#include "harness/report/terminal_report.h"
#include "harness/source/read_source.h"
#include "harness/submission/discover.h"
#include "harness/submission/manifest.h"
#include "harness/suite/suite.h"
#include "harness/worker/worker_pool.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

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

StepResult decidedStep(const std::string& id, Status status, std::string reason, std::vector<Diagnostic> diagnostics = {}) {
  StepResult r;
  r.id = id;
  r.status = status;
  r.reason = std::move(reason);
  r.diagnostics = std::move(diagnostics);
  return r;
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

PoolOptions poolOptions(const CommonOptions& common, std::size_t jobs) {
  PoolOptions o;
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  o.workers = std::max(1, std::min<int>(common.jobs > 0 ? common.jobs : cores, int(std::max<std::size_t>(jobs, 1))));
  o.timeoutSeconds = common.timeoutSeconds;
  o.memoryLimitMiB = common.memoryLimitMiB;
  return o;
}

// Each worker process makes its own validator and GL context on first use.
struct WorkerState {
  std::unique_ptr<Validator> validator;
  std::optional<RendererOrError> renderer;
};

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

// Explicit bindings (--bind) first, then `shared` (a manifest's [bind]),
// then the names the ladder's own shaders use.
CheckOptions optionsFor(const CommonOptions& common, const StepSpec& step, std::map<std::string, std::string> explicitBindings,
                        std::map<std::string, std::string> shared, std::map<std::string, std::vector<double>> constants) {
  for (const auto& [name, quantity] : step.bundledBindings) shared.try_emplace(name, quantity);
  return {std::move(explicitBindings), std::move(constants), common.strict, common.artifactsDirectory, std::move(shared)};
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

// What `check` and `probe` share: the suite, the step, --bind/--set and the
// two sources. A file that is not there is bad usage (exitCode set); one
// that cannot be used as the step's shader (not text, no such variable in
// it) is left in `problems`.
struct PairCommand {
  std::optional<Suite> suite;
  const StepSpec* step = nullptr;
  ParsedAssignments assignments;
  ShaderPair shaders;
  std::vector<Diagnostic> problems;
  std::optional<int> exitCode;
};

PairCommand preparePairCommand(const CheckCommand& command) {
  PairCommand out;
  out.suite = loadSuiteOrReport(command.common.suiteFile);
  if (!out.suite) {
    out.exitCode = int(ExitCode::BadUsage);
    return out;
  }
  out.step = out.suite->find(command.step);
  if (!out.step) {
    out.exitCode = usageError(unknownStepMessage(command.step, *out.suite));
    return out;
  }
  out.assignments = parseAssignments(command.binds, command.sets);
  for (const auto& e : out.assignments.errors) std::cerr << "phongcheck: error: " << e << "\n";
  if (!out.assignments.errors.empty()) {
    out.exitCode = int(ExitCode::BadUsage);
    return out;
  }
  ShaderSource* stages[2] = {&out.shaders.vertex, &out.shaders.fragment};
  const std::string* args[2] = {&command.vertexFile, &command.fragmentFile};
  for (int i = 0; i < 2; ++i) {
    const auto ref = splitSourceRef(*args[i]);
    if (!std::filesystem::is_regular_file(ref.path)) {
      out.exitCode = usageError(ref.path + ": no such file (give the path of a vertex or fragment shader)");
      return out;
    }
    auto read = readShaderRef(ref.path, ref.selector, ref.path);
    if (!read.error.empty()) out.problems.push_back(read.diagnostic());
    *stages[i] = std::move(read.source);
  }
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

namespace phongcheck {

int runInit(const std::string& target, const std::string& suiteFile, bool force) {
  namespace fs = std::filesystem;
  const auto suite = loadSuiteOrReport(suiteFile);
  if (!suite) return int(ExitCode::BadUsage);
  if (!fs::exists(target)) return usageError(target + ": no such folder or file");
  const fs::path folder = fs::absolute(fs::is_directory(target) ? fs::path(target) : fs::path(target).parent_path()).lexically_normal();
  const fs::path manifest = folder / kManifestName;
  if (fs::exists(manifest) && !force) {
    return usageError(manifest.string() + " exists already; edit it, or pass --force to write a new one over it");
  }
  const Discovery found = discoverPrograms(fs::absolute(target), folder);
  if (found.programs.empty()) {
    return usageError("no shader program found in " + target +
                      " (looked for .vert/.frag/.glsl files, shader strings in .js, x-shader script tags in .html)");
  }
  for (const auto& p : found.programs) {
    std::cout << p.vertex.ref << " (line " << p.vertex.line << ") + " << p.fragment.ref << " (line " << p.fragment.line
              << ")\n    looks like " << p.looksLike << "; steps:";
    for (const auto& g : p.steps) std::cout << " " << g.step << (g.set.empty() ? "" : " " + g.set);
    std::cout << "\n";
  }
  for (const auto& u : found.unpaired) std::cout << u << ": no partner stage found\n";
  auto validator = makeGlslangValidator();
  if (auto error = writeFileAtomically(manifest, manifestFor(found, *suite, *validator)); !error.empty()) {
    std::cerr << "phongcheck: error: " << error << "\n";
    return int(ExitCode::InternalError);
  }
  std::cout << "wrote " << manifest.string() << ": check its guesses, then `phongcheck run " << target << "`\n";
  return 0;
}

}  // namespace phongcheck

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
  const auto mesh = reference::makeUvSphere(scene->slices, scene->stacks);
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
