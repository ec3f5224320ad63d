// `phongcheck watch SUBMISSION` and `watch --step ID VERT FRAG`: a verdict
// the moment a file is saved. One pool of workers lives as long as the
// watch, so each keeps its GL context warm; on each save (file_watch.h) the
// steps whose sources changed are checked again and a compact verdict is
// printed: every step's status, and for one that did not pass its best
// finding (or first diagnostic) and worst pixel. A syntax error, a deleted
// or half-written file is that step's `invalid` until the next save; a
// shader that hangs is that step's `timeout` and a fresh worker takes over.
// A failing step's verdict comes first, its diagnosis (a second, slower
// check) after it.
// A changed manifest is read again (and, if it cannot be used, waited on).
// Ctrl-C ends it, leaving no worker behind.
#include "harness/cli/command_support.h"
#include "harness/cli/commands.h"
#include "harness/report/html_report.h"
#include "harness/report/output_file.h"
#include "harness/report/scene_pictures.h"
#include "harness/report/terminal_report.h"
#include "harness/watch/file_watch.h"

#include <fmt/format.h>

#include <chrono>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <iostream>

namespace phongcheck {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t interrupted = 0;
extern "C" void onInterrupt(int) { interrupted = 1; }

// How long the files must be left alone before a burst of writes counts as one save.
constexpr std::chrono::milliseconds kQuiet{40};

std::string clockTime() {
  const std::time_t now = std::time(nullptr);
  char text[16];
  std::strftime(text, sizeof text, "%H:%M:%S", std::localtime(&now));
  return text;
}

constexpr const char* kDiagnosisUnfinished = "its diagnosis did not finish";

// For a step that did not pass: what to look at first.
std::string verdictDetail(const StepResult& step) {
  std::string why;
  if (!step.findings.empty()) why = step.findings.front().claim;
  else if (const auto d = std::find_if(step.diagnostics.begin(), step.diagnostics.end(), [](const Diagnostic& d) { return d.severity == Severity::Error; });
           d != step.diagnostics.end())
    why = formatDiagnostic(*d);
  else why = step.reason;
  for (const auto& s : step.scenes) {
    if (s.status == Status::Pass || !s.comparison || !s.comparison->worst || !s.comparison->worst->fails()) continue;
    const auto& w = *s.comparison->worst;
    why += fmt::format("{}worst at ({}, {}) in scene {}: expected {}, got {}", why.empty() ? "" : "; ", w.x, w.y, s.name,
                       formatValues({w.expected[0], w.expected[1], w.expected[2]}, 3), formatValues({w.actual[0], w.actual[1], w.actual[2]}, 3));
    break;
  }
  for (const auto& w : step.warnings)
    if (w.rfind(kDiagnosisUnfinished, 0) == 0) why += "; no finding: " + w;
  return why;
}

// What is watched and checked: the planned steps and the files they read.
struct WatchPlan {
  std::optional<Suite> suite;  // the plan's specs point into it
  std::optional<Manifest> manifest;
  std::vector<PlannedStep> planned;
  std::optional<int> exitCode;  // the plan cannot be made: exit with this
};

WatchPlan makePlan(const WatchCommand& command, const CommonOptions& common) {
  WatchPlan plan;
  if (!command.step.empty()) {
    CheckCommand check{common, command.step, command.vertexFile, command.fragmentFile, command.binds, command.sets, command.webgl, command.limits};
    PairCommand prepared = preparePairCommand(check);
    if (prepared.exitCode) return {{}, {}, {}, prepared.exitCode};
    plan.suite = std::move(prepared.suite);
    PlannedStep p;
    p.spec = plan.suite->find(command.step);
    p.sources = std::move(prepared.sources);
    p.options = optionsFor(common, *p.spec, prepared.assignments.bindings, {}, prepared.assignments.constants);
    plan.planned.push_back(std::move(p));
    return plan;
  }
  plan.suite = loadSuiteOrReport(common.suiteFile);
  if (!plan.suite) return {{}, {}, {}, int(ExitCode::BadUsage)};
  if (!loadSubmission(command.submission, *plan.suite, plan.manifest)) return {{}, {}, {}, int(ExitCode::BadUsage)};
  std::vector<const StepSpec*> steps;
  for (const auto& spec : plan.suite->steps) steps.push_back(&spec);
  plan.planned = planSteps(steps, &*plan.manifest, {}, common);
  if (plan.planned.empty()) return {{}, {}, {}, usageError("the manifest maps no step: nothing to watch")};
  return plan;
}

// Prints the compact verdict of every row (`diagnosing`: the rows whose
// findings are still to come) and rewrites the HTML page when asked for.
void printVerdict(const std::vector<StepResult>& results, const std::vector<std::size_t>& diagnosing, const CommonOptions& common) {
  std::size_t idWidth = 0;
  for (const auto& r : results) idWidth = std::max(idWidth, r.id.size());
  RunResult run;
  run.steps = results;
  run.status = worstOf(run.steps);
  for (const auto& r : results) {
    std::string line = fmt::format("  {:<{}}  {}", r.id, idWidth, statusName(r.status));
    if (r.status != Status::Pass && r.status != Status::Skipped) line += std::string(9 - statusName(r.status).size(), ' ') + verdictDetail(r);
    std::cout << line << "\n";
  }
  std::cout << summaryLine(run) << (diagnosing.empty() ? "" : " (diagnosing…)") << "\n" << std::flush;
  if (common.htmlFile.empty() || !diagnosing.empty()) return;
  if (auto error = writeOutputFile(common.htmlFile, toHtml(run, {"phongcheck watch", ""})); !error.empty())
    std::cerr << "phongcheck: error: " << error << "\n";
}

// The fresh results of `rows`, stamped, into `results`; with a page to
// write, their images read in now (a step not checked again keeps its own).
void keep(std::vector<JobResult>& fresh, const std::vector<std::size_t>& rows, const WatchPlan& plan, std::vector<StepResult>& results,
          const CommonOptions& common) {
  RunResult batch;
  for (std::size_t i = 0; i < rows.size(); ++i) batch.steps.push_back(stampedWithSources(std::move(fresh[i].step), plan.planned[rows[i]]));
  if (!common.htmlFile.empty()) takeScenePictures(batch, common.artifactsTemporary);
  for (std::size_t i = 0; i < rows.size(); ++i) results[rows[i]] = std::move(batch.steps[i]);
}

// Checks `rows` of the plan: first the verdict alone (job `row`, no
// diagnosis: the status and worst pixel come at once), then, for the rows
// that fail, the diagnosis (job `rows + row`), each printed as it comes.
void checkRows(WorkerPool& pool, const WatchPlan& plan, const std::vector<std::size_t>& rows, std::vector<StepResult>& results,
               const CommonOptions& common, const std::string& cause) {
  const auto start = Clock::now();
  auto fresh = pool.run(rows);
  keep(fresh, rows, plan, results, common);
  std::vector<std::size_t> failing;
  for (std::size_t row : rows)
    if (results[row].status == Status::Fail) failing.push_back(row);
  if (interrupted) return;
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  std::cout << fmt::format("[{}] checked {} step{} in {:.0f} ms{}\n", clockTime(), rows.size(), rows.size() == 1 ? "" : "s", ms, cause);
  printVerdict(results, failing, common);
  if (failing.empty()) return;
  std::vector<std::size_t> diagnoses;
  for (std::size_t row : failing) diagnoses.push_back(plan.planned.size() + row);
  fresh = pool.run(diagnoses);
  // A diagnosis that did not finish (a timeout, a crash) leaves the verdict
  // as measured, and says so: it is not the step's result.
  for (std::size_t i = 0; i < failing.size(); ++i) {
    if (fresh[i].step.status == Status::Fail) continue;
    std::string why = std::string(kDiagnosisUnfinished) + " (" + std::string(statusName(fresh[i].step.status)) + "): " + fresh[i].step.reason;
    fresh[i].step = results[failing[i]];
    fresh[i].step.warnings.push_back(std::move(why));
  }
  keep(fresh, failing, plan, results, common);
  if (interrupted) return;
  const double total = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  std::cout << fmt::format("[{}] diagnosed {} step{} in {:.0f} ms\n", clockTime(), failing.size(), failing.size() == 1 ? "" : "s", total);
  printVerdict(results, {}, common);
}

}  // namespace

int runWatch(const WatchCommand& command) {
  if (command.step.empty() == command.submission.empty() || (!command.step.empty() && (command.vertexFile.empty() || command.fragmentFile.empty())))
    return usageError("watch takes a submission folder, or --step ID with the two shader files");
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);

  CommonOptions common = command.common;
  common.keepReferences = true;  // every save asks for the same step's images again
  bool first = true;
  while (!interrupted) {
    WatchPlan plan = makePlan(command, common);
    FileWatch watch;
    if (!watch.error().empty()) {
      std::cerr << "phongcheck: error: " << watch.error() << "\n";
      return int(ExitCode::InternalError);
    }
    fs::path manifestFile;  // watched too: a change to it plans again
    if (!command.submission.empty()) {
      std::error_code ec;
      manifestFile = plan.manifest                                  ? plan.manifest->file
                     : fs::is_directory(command.submission, ec) ? fs::path(command.submission) / kManifestName
                                                                  : fs::path(command.submission);
      manifestFile = watch.add(manifestFile);
    }
    if (plan.exitCode) {
      if (first) return *plan.exitCode;  // bad usage at the start: say so and stop
      std::cout << "(waiting for the manifest to be fixed)\n" << std::flush;
      (void)watch.next(kQuiet, &interrupted);
      continue;
    }
    first = false;
    std::map<fs::path, std::vector<std::size_t>> readers;  // a file → the rows that read it
    for (std::size_t row = 0; row < plan.planned.size(); ++row)
      for (const SourceRef* ref : {&plan.planned[row].sources.vertex, &plan.planned[row].sources.fragment}) {
        auto& rows = readers[watch.add(ref->file)];
        if (std::find(rows.begin(), rows.end(), row) == rows.end()) rows.push_back(row);
      }
    if (!watch.error().empty()) std::cerr << "phongcheck: warning: " << watch.error() << "\n";

    // Jobs 0…n-1 give the verdict alone; n…2n-1 the same steps diagnosed.
    std::vector<PlannedStep> quick = plan.planned;
    for (auto& p : quick) p.options.diagnose = false;
    std::vector<const PlannedStep*> jobs;
    for (const auto& p : quick) jobs.push_back(&p);
    for (const auto& p : plan.planned) jobs.push_back(&p);
    PoolOptions options = poolOptions(common, plan.planned.size());
    options.interrupted = &interrupted;
    WorkerPool pool(checkJob(std::move(jobs), common, hasSpareCore(options)),
                    [&](std::size_t i) { return plan.planned[i % plan.planned.size()].spec->id; },  // i ≥ n: a diagnosis
                    options);
    std::vector<StepResult> results(plan.planned.size());
    std::vector<std::size_t> all(plan.planned.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    checkRows(pool, plan, all, results, common, "");
    std::cout << "watching " << readers.size() + (manifestFile.empty() ? 0 : 1) << " files; Ctrl-C to stop\n" << std::flush;

    bool replan = false;
    while (!interrupted && !replan) {
      const auto touched = watch.next(kQuiet, &interrupted);
      if (touched.empty()) continue;
      if (!manifestFile.empty() && touched.count(manifestFile)) {
        std::cout << "[" << clockTime() << "] " << manifestFile.filename().string() << " changed: reading it again\n" << std::flush;
        replan = true;
        continue;
      }
      std::vector<std::size_t> rows;
      std::string names;
      for (const auto& file : touched) {
        names += (names.empty() ? "" : ", ") + file.filename().string();
        for (std::size_t row : readers[file])
          if (std::find(rows.begin(), rows.end(), row) == rows.end()) rows.push_back(row);
      }
      std::sort(rows.begin(), rows.end());
      checkRows(pool, plan, rows, results, common, " (" + names + " changed)");
    }
  }
  std::cout << "watch: stopped\n";
  return 0;
}

}  // namespace phongcheck
