#include "harness/cli/step_plan.h"

#include "harness/submission/unused_names.h"

#include "harness/cli/command_support.h"
#include "harness/report/ci_annotations.h"
#include "harness/report/json_text.h"
#include "harness/report/output_file.h"
#include "harness/report/json_report.h"
#include "harness/report/junit_report.h"
#include "harness/report/gradescope_report.h"
#include "harness/report/html_report.h"
#include "harness/report/scene_pictures.h"
#include "harness/report/terminal_report.h"
#include "harness/source/read_source.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

namespace phongcheck {

bool loadSubmission(const std::string& submission, const Suite& suite, std::optional<Manifest>& manifest) {
  if (submission.empty()) return true;
  auto loaded = loadManifest(submission, suite);
  if (!loaded.errors.empty()) {
    for (const auto& d : loaded.errors) std::cerr << formatDiagnostic(d) << "\n";
    std::cerr << "phongcheck: error: the manifest cannot be used; nothing was checked\n";
    return false;
  }
  manifest = std::move(loaded.manifest);
  return true;
}

std::vector<PlannedStep> planSteps(const std::vector<const StepSpec*>& steps, const Manifest* manifest,
                                   const std::set<std::string>& required, const CommonOptions& common) {
  std::vector<PlannedStep> planned;
  for (const StepSpec* spec : steps) {
    PlannedStep p;
    p.spec = spec;
    const ManifestStep* mapped = manifest ? manifest->find(spec->id) : nullptr;
    if (manifest && !mapped) {
      if (!required.count(spec->id)) continue;
      p.decided = decidedStep(spec->id, Status::Invalid,
                              "the manifest maps no shaders to this step, which --require asks for; add [step.\"" + spec->id +
                                  "\"] to " + manifest->file.string());
    } else {
      p.sources = mapped ? PairSource{mapped->vertex, mapped->fragment, mapped->defines, manifest->webgl}
                         : PairSource{plainSourceRef(spec->vertexShader), plainSourceRef(spec->fragmentShader)};
      p.options = manifest ? optionsFor(common, *spec, {}, manifest->bindings, mapped->constants) : optionsFor(common, *spec, {}, {}, {});
      if (manifest) p.options.manifestName = manifest->file.filename().string();
    }
    planned.push_back(std::move(p));
  }
  return planned;
}

SourceRef plainSourceRef(const std::filesystem::path& file, const std::string& selector) {
  SourceRef ref;
  ref.file = file;
  ref.shown = file.string() + (selector.empty() ? "" : ":" + selector);
  ref.shownFile = file.string();
  ref.selector = selector;
  return ref;
}

CheckedSource checkedSource(Stage stage, const ShaderSource& source) {
  constexpr std::size_t kMostLines = CheckedSource::kMostLines, kLongestLine = CheckedSource::kLongestLine;
  UserText text = userTextOf(source);
  CheckedSource out{stageName(stage), source.file, text.firstLine, {}, text.lines.size() > kMostLines};
  text.lines.resize(std::min(text.lines.size(), kMostLines));
  for (auto& line : text.lines) {
    if (line.size() > kLongestLine) line.resize(kLongestLine), out.cut = true;
    out.lines.push_back(cleanText(line));
  }
  return out;
}

std::optional<StepResult> readPair(const StepSpec& spec, const PairSource& sources, ShaderPair& pair) {
  std::vector<Diagnostic> problems;
  for (auto [ref, out] : {std::pair{&sources.vertex, &pair.vertex}, std::pair{&sources.fragment, &pair.fragment}}) {
    auto read = readShaderRef(ref->file, ref->selector, ref->shownFile);
    if (!read.error.empty()) {
      problems.push_back(read.diagnostic());
      continue;
    }
    *out = withDefines(read.source, sources.defines);
  }
  pair.target = sources.webgl;
  if (problems.empty()) return std::nullopt;
  return decidedStep(spec.id, Status::Invalid, "this step's shader sources cannot be used", std::move(problems));
}

StepResult stampedWithSources(StepResult step, const PlannedStep& planned) {
  step.vertexSource = planned.sources.vertex.shown;
  step.fragmentSource = planned.sources.fragment.shown;
  return step;
}

WorkerJob checkJob(std::vector<const PlannedStep*> jobs, const CommonOptions& common, bool spareCore) {
  auto state = std::make_shared<WorkerState>();  // empty in the parent; filled in each worker
  return [jobs = std::move(jobs), state, keepSources = common.keepSources, keepReferences = common.keepReferences,
          fault = common.fault, spareCore](std::size_t index, const SendProvisional& provisional) -> JobResult {
    const PlannedStep& p = *jobs[index];
    injectFaultFor(fault, p.spec->id);
    ShaderPair shaders;
    std::optional<StepResult> unreadable = readPair(*p.spec, p.sources, shaders);
    if (!state->validator) state->validator = makeGlslangValidator();
    if (!state->renderer) {
      // A worker's first job, with a core to spare: glslang reads the pair
      // on a second thread (its built-ins, ~10 ms, are made on first use)
      // while the renderer loads (libLLVM and a context, ~70 ms);
      // checkStep's validation then finds them made. What it throws (out
      // of memory) that validation meets again, on this thread.
      std::jthread warm;
      if (!unreadable && spareCore)
        warm = std::jthread([&] {
          try {
            (void)state->validator->validate(shaders);
          } catch (...) {
          }
        });
      state->renderer = makeRenderer({});
    }
    if (!state->renderer->renderer) return {decidedStep(p.spec->id, Status::Error, "no GL renderer: " + state->renderer->error), ""};
    if (unreadable) return {std::move(*unreadable), ""};
    CheckOptions options = p.options;
    if (keepReferences || servedReferences()) options.references = &state->references;
    options.corruptUploads = fault.at("upload", p.spec->id);
    options.referencesAhead = spareCore;
    options.onVerdict = [&](const StepResult& verdict) {
      provisional({verdict, state->renderer->renderer->describe(), {}});
      injectFaultFor(fault, "diagnosis:" + p.spec->id);  // a diagnosis that hangs or crashes, once the verdict is sent
    };
    JobResult checked{checkStep(*p.spec, shaders, options, *state->validator, *state->renderer->renderer),
                      state->renderer->renderer->describe(), {}};
    if (keepSources)
      for (Stage stage : {Stage::Vertex, Stage::Fragment}) checked.step.checkedSources.push_back(checkedSource(stage, shaders.of(stage)));
    return checked;
  };
}

RunResult checkInWorkers(std::vector<PlannedStep> planned, const CommonOptions& common, const StepDone& onStep) {
  std::vector<std::size_t> jobRows;
  for (std::size_t i = 0; i < planned.size(); ++i)
    if (!planned[i].decided) jobRows.push_back(i);

  // Rows are handed on in order: a row waits for the ones above it.
  std::vector<std::optional<std::pair<StepResult, std::string>>> ready(planned.size());
  std::size_t nextRow = 0;
  auto handOn = [&] {
    for (; nextRow < ready.size() && ready[nextRow]; ++nextRow)
      if (onStep) onStep(ready[nextRow]->first, ready[nextRow]->second);
  };
  for (std::size_t i = 0; i < planned.size(); ++i)
    if (planned[i].decided) ready[i] = std::pair{*planned[i].decided, std::string()};
  handOn();
  auto stamped = [&](StepResult step, std::size_t row) { return stampedWithSources(std::move(step), planned[row]); };
  const JobDone onJob = [&](std::size_t index, const JobResult& r) {
    ready[jobRows[index]] = std::pair{stamped(r.step, jobRows[index]), r.renderer};
    handOn();
  };

  std::vector<const PlannedStep*> jobs;
  for (std::size_t row : jobRows) jobs.push_back(&planned[row]);
  const PoolOptions pool = poolOptions(common, jobRows.size());
  const WorkerJob job = checkJob(std::move(jobs), common, hasSpareCore(pool));
  auto results = runJobs(jobRows.size(), job, [&](std::size_t i) { return planned[jobRows[i]].spec->id; }, pool, onJob);

  RunResult run;
  for (std::size_t i = 0; i < jobRows.size(); ++i) {
    planned[jobRows[i]].decided = stamped(std::move(results[i].step), jobRows[i]);
    if (run.renderer.empty()) run.renderer = results[i].renderer;
  }
  for (auto& p : planned) run.steps.push_back(std::move(*p.decided));
  run.status = worstOf(run.steps);
  if (!common.htmlFile.empty()) takeScenePictures(run, common.artifactsTemporary);

  return run;
}

bool annotatesForGithub(const CommonOptions& common) {
  if (!common.annotations.empty()) return common.annotations == "github";
  const char* actions = std::getenv("GITHUB_ACTIONS");
  return actions && std::string(actions) == "true";
}

void printGithubAnnotations(const RunResult& run, const CommonOptions& common) {
  std::cout << githubAnnotations(locatedClaims(run, common.annotationRoot));
  const char* summary = std::getenv("GITHUB_STEP_SUMMARY");
  if (!summary || !*summary) return;
  std::ofstream out(summary, std::ios::app);  // GitHub's file, shared by the job's steps: appended to
  out << githubStepSummary(run);
  if (!out) std::cerr << "phongcheck: warning: GITHUB_STEP_SUMMARY " << summary << " could not be appended to\n";
}

bool writeReportFiles(const RunResult& run, const CommonOptions& common, const std::string& json, const HtmlPage& page) {
  bool ok = true;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - common.started).count();
  const std::pair<std::string, std::string> reports[] = {
      {common.gradescopeFile, common.gradescopeFile.empty() ? "" : jsonText(toGradescope(run, seconds, common.points), 2)},
      {common.jsonFile, json},
      {common.junitFile, common.junitFile.empty() ? "" : toJunitXml(run, "phongcheck")},
      {common.htmlFile, common.htmlFile.empty() ? "" : toHtml(run, page)},
      {common.codeQualityFile, common.codeQualityFile.empty() ? ""
                                                           : jsonText(toCodeQuality(locatedClaims(run, common.annotationRoot),
                                                                                    (std::filesystem::path(common.annotationRoot) / kManifestName).lexically_normal().string()),
                                                                      2)}};
  for (const auto& [file, contents] : reports) {
    if (file.empty()) continue;
    if (auto error = writeOutputFile(file, contents); !error.empty()) {
      std::cerr << "phongcheck: error: " << error << "\n";
      ok = false;
    }
  }
  return ok;
}

int checkAndReport(std::vector<PlannedStep> planned, const CommonOptions& common, const HtmlPage& page, const Manifest* namesFrom) {
  bool headerShown = false, rendererShown = false;
  std::set<std::string> warningsShown;
  const StepDone show = [&](const StepResult& step, const std::string& renderer) {
    if (!headerShown) printReportHeader(std::cout, renderer);
    rendererShown = rendererShown || (!headerShown && !renderer.empty());
    headerShown = true;
    printStep(std::cout, step, warningsShown);
  };
  RunResult run = checkInWorkers(std::move(planned), common, show);
  if (!headerShown) printReportHeader(std::cout, run.renderer);
  else if (!rendererShown && !run.renderer.empty()) std::cout << "renderer: " << run.renderer << "\n";
  if (namesFrom) run.warnings = namesNoProgramHas(*namesFrom, run.steps);
  for (const auto& d : run.warnings) std::cout << formatDiagnostic(d) << "\n";
  printSummaryLine(std::cout, run);
  // A CI gate must not go green on a run that judged nothing.
  const bool nothingChecked = std::none_of(run.steps.begin(), run.steps.end(), [](const StepResult& s) { return s.status != Status::Skipped; });
  if (nothingChecked) std::cout << "nothing was checked: " << (run.steps.empty() ? "no step to check" : "every step was skipped") << "\n";
  if (annotatesForGithub(common)) printGithubAnnotations(run, common);
  const bool written = writeReportFiles(run, common, common.jsonFile.empty() ? "" : jsonText(toJson(run), 2), page);
  if (!written) return int(ExitCode::InternalError);
  return nothingChecked && run.status != Status::Error ? int(ExitCode::SomeDidNotPass) : int(exitCodeFor(run.status));
}

}  // namespace phongcheck
