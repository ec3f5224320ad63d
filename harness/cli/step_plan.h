// Steps to check and how: which shader pair and options each step gets (from
// a manifest or the bundled shaders), checking them in worker processes, and
// writing the run's reports. Shared by `check`, `run` and `stress`.
#pragma once

#include "harness/cli/commands.h"
#include "harness/pipeline/check_step.h"
#include "harness/report/html_report.h"
#include "harness/submission/manifest.h"
#include "harness/worker/worker_pool.h"

#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace phongcheck {

// Where a step's two shaders come from. They are read in the worker that
// checks them: nothing parses submission text in the parent process.
struct PairSource {
  SourceRef vertex, fragment;
  std::vector<Define> defines;  // the manifest's, put into both stages
  WebglTarget webgl;            // the manifest's [webgl]: what the page compiles them for
};

// A stage from a file given as is (the bundled shaders, check's arguments).
[[nodiscard]] SourceRef plainSourceRef(const std::filesystem::path& file, const std::string& selector = "");

// One row of the report: a step to check in a worker, or one already decided
// (--require asked for a step the manifest does not map).
struct PlannedStep {
  const StepSpec* spec = nullptr;
  std::optional<StepResult> decided;
  PairSource sources;
  CheckOptions options;
};

// The submission's manifest (none when `submission` is empty); false after
// printing why it cannot be used.
[[nodiscard]] bool loadSubmission(const std::string& submission, const Suite& suite, std::optional<Manifest>& manifest);

// Each step with the manifest's pair for it (or, with no manifest, its
// bundled pair). A step the manifest does not map is left out, unless
// `required` names it: then it is `invalid`, saying what to add.
[[nodiscard]] std::vector<PlannedStep> planSteps(const std::vector<const StepSpec*>& steps, const Manifest* manifest,
                                                 const std::set<std::string>& required, const CommonOptions& common);

// In a worker: the pair's text, or, when a source cannot be used, the step's
// `invalid` result saying why (the run goes on).
[[nodiscard]] std::optional<StepResult> readPair(const StepSpec& spec, const PairSource& sources, ShaderPair& pair);
// In a worker, for --html: the lines of the user's file that hold a stage, cut to what a page can show.
[[nodiscard]] CheckedSource checkedSource(Stage stage, const ShaderSource& source);

// Each step's result once it is final, in the report's order, with the
// renderer that drew it ("" for a step decided without a worker).
using StepDone = std::function<void(const StepResult& step, const std::string& renderer)>;

// What a worker does for job i: check *jobs[i] (its sources read afresh each
// time), keeping its renderer and validator (and, with keepReferences, its
// reference images) for the next job. With `spareCore` (fewer workers
// than cores: hasSpareCore) a job uses a second thread where it helps.
[[nodiscard]] WorkerJob checkJob(std::vector<const PlannedStep*> jobs, const CommonOptions& common, bool spareCore);
// A worker's result, naming the sources as the plan shows them.
[[nodiscard]] StepResult stampedWithSources(StepResult step, const PlannedStep& planned);

// Checks every undecided step in worker processes; the report's order is `planned`'s.
[[nodiscard]] RunResult checkInWorkers(std::vector<PlannedStep> planned, const CommonOptions& common, const StepDone& onStep = {});

// Checks the steps, printing each as it is final (a long run is never
// silent until its end), then the summary and the report files; the exit code.
// `namesFrom`: the manifest whose every step is planned, for the warnings
// about names it binds or sets that no program has (null: not asked).
[[nodiscard]] int checkAndReport(std::vector<PlannedStep> planned, const CommonOptions& common, const HtmlPage& page,
                                 const Manifest* namesFrom = nullptr);
// Whether GitHub annotations are asked for (--annotations, else GITHUB_ACTIONS=true).
[[nodiscard]] bool annotatesForGithub(const CommonOptions& common);
// The annotations on standard output and, under GitHub Actions, the job summary appended to $GITHUB_STEP_SUMMARY.
void printGithubAnnotations(const RunResult& run, const CommonOptions& common);
// --json, --junit, --html, --gradescope and --codequality (each whole or not at all); false after printing why.
[[nodiscard]] bool writeReportFiles(const RunResult& run, const CommonOptions& common, const std::string& json, const HtmlPage& page);

}  // namespace phongcheck
