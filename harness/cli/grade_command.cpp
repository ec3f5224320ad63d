// `phongcheck grade CLASS --out OUT`: every subfolder of CLASS a submission,
// graded on every step of the ladder (a step its manifest does not map is
// `invalid`). A submission without a phongcheck.toml gets the one `init`
// writes, kept under OUT with its guesses marked, never in the student's
// folder. Programs are checked once: the same program in two submissions
// (copied starter code) is one job, and a program checked by an earlier run
// comes from OUT/.cache (grade/result_cache.h). Writes a JSON and an HTML
// report per submission under OUT/submissions/NAME/, and the class files.
#include "harness/cli/class_output.h"
#include "harness/cli/command_support.h"
#include "harness/cli/commands.h"
#include "harness/cli/init_job.h"
#include "harness/cli/program_key.h"
#include "harness/cli/progress_line.h"
#include "harness/core/clean_text.h"
#include "harness/core/natural_order.h"
#include "harness/grade/result_cache.h"
#include "harness/report/class_report.h"
#include "harness/report/html_report.h"
#include "harness/report/json_report.h"
#include "harness/report/json_text.h"
#include "harness/report/output_file.h"
#include "harness/report/scene_pictures.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>

namespace phongcheck {
namespace {

namespace fs = std::filesystem;

// Reading a submission to write its manifest may take what `init` allows.
constexpr double kInitSeconds = 30.0;

struct Submission {
  std::string name;
  fs::path folder;
  ManifestOrigin origin = ManifestOrigin::Own;
  std::string note;
  std::optional<Manifest> manifest;
  // When no step can be checked: why, and the manifest's errors.
  std::string unusable;
  std::vector<Diagnostic> unusableBecause;
};

// The submission folders of `classFolder` in natural order, less hidden
// ones and the output folder; empty after printing why, with `failed` set.
std::vector<Submission> listSubmissions(const fs::path& classFolder, const fs::path& outFolder, bool& failed) {
  std::vector<Submission> found;
  std::error_code ec;
  const fs::path outCanonical = fs::weakly_canonical(outFolder, ec);
  std::vector<std::string> unnameable;
  for (const auto& entry : fs::directory_iterator(classFolder, ec)) {
    std::error_code typeError;
    if (!entry.is_directory(typeError)) continue;
    const std::string name = entry.path().filename().string();
    if (name.empty() || name.front() == '.') continue;
    if (std::error_code same; fs::equivalent(entry.path(), outCanonical, same)) continue;
    if (cleanText(name) != name) {
      unnameable.push_back(cleanText(name));
      continue;
    }
    found.push_back({name, fs::absolute(entry.path()).lexically_normal(), ManifestOrigin::Own, {}, {}, {}, {}});
  }
  if (ec) {
    std::cerr << "phongcheck: error: " << classFolder.string() << ": " << ec.message() << "\n";
    failed = true;
    return {};
  }
  if (!unnameable.empty()) {
    std::cerr << "phongcheck: error: " << unnameable.size() << " submission folder(s) have names with control characters or bytes that are not UTF-8 ("
              << unnameable.front() << "); rename them and grade again\n";
    failed = true;
    return {};
  }
  std::sort(found.begin(), found.end(), [](const Submission& a, const Submission& b) { return naturalLess(a.name, b.name); });
  return found;
}

// The own manifests loaded; the others read in workers by `init`, whose
// manifest is written to OUT/submissions/NAME/phongcheck.toml.
void findManifests(std::vector<Submission>& submissions, const Suite& suite, const fs::path& outFolder, const CommonOptions& common) {
  std::vector<Submission*> reading;
  for (auto& s : submissions) {
    std::error_code ec;
    if (!fs::exists(s.folder / kManifestName, ec)) {
      s.origin = ManifestOrigin::Init;
      reading.push_back(&s);
      continue;
    }
    auto loaded = loadManifest(s.folder, suite);
    if (!loaded.errors.empty()) {
      s.unusable = "its " + std::string(kManifestName) + " cannot be used: " + loaded.errors.front().message;
      s.unusableBecause = std::move(loaded.errors);
    } else {
      s.manifest = std::move(loaded.manifest);
    }
  }
  if (reading.empty()) return;
  const WorkerJob job = [&](std::size_t i, const SendProvisional&) { return discoverInWorker(reading[i]->folder, reading[i]->folder, suite, common.fault); };
  PoolOptions pool = poolOptions(common, reading.size());
  pool.timeoutSeconds = std::max(kInitSeconds, common.timeoutSeconds);
  ProgressLine progress("reading submissions without a manifest", reading.size());
  const auto results = runJobs(reading.size(), job, [](std::size_t) { return std::string("init"); }, pool,
                               [&](std::size_t, const JobResult&) { progress.advance(); });
  for (std::size_t i = 0; i < reading.size(); ++i) {
    Submission& s = *reading[i];
    const JobResult& r = results[i];
    const auto e = answerAs<InitAnswer>(r);
    const std::string none = "no " + std::string(kManifestName);
    if (r.step.status == Status::Timeout) {
      s.unusable = fmt::format("{}, and reading the folder to write one took longer than {:g} s", none, pool.timeoutSeconds);
    } else if (r.step.status != Status::Pass) {
      s.unusable = none + ", and reading the folder to write one was stopped: " + r.step.reason;
    } else if (e.programs == 0) {
      const int stages = e.stages;
      s.unusable = none + (stages == 0 ? std::string(", and no shader was found in the folder")
                                       : fmt::format(", and of the {} shader stages found no vertex and fragment pair links", stages));
    } else if (e.verified + e.guessed == 0) {
      s.unusable = none + fmt::format(", and none of the {} programs found serves a step of the ladder", e.programs);
    }
    if (!s.unusable.empty()) {
      s.origin = ManifestOrigin::None;
      continue;
    }
    const fs::path written = outFolder / submissionFolder(s.name) / kManifestName;
    std::error_code ec;
    fs::create_directories(written.parent_path(), ec);
    if (auto error = writeOutputFile(written, e.manifest); !error.empty()) {
      s.origin = ManifestOrigin::None;
      s.unusable = none + ", and the one init wrote could not be kept: " + error;
      continue;
    }
    auto loaded = loadManifest(written, suite, s.folder);
    if (!loaded.errors.empty()) {
      s.origin = ManifestOrigin::None;
      s.unusable = none + ", and the one init wrote cannot be used: " + loaded.errors.front().message;
      s.unusableBecause = std::move(loaded.errors);
      continue;
    }
    s.manifest = std::move(loaded.manifest);
    const int guessed = e.guessed;
    s.note = fmt::format("{}: init wrote {}/{}: {} steps verified by rendering, {} guessed", none, submissionFolder(s.name), kManifestName,
                         e.verified, guessed);
  }
}

// Where a row's result comes from.
struct Row {
  PlannedStep own;
  std::optional<std::size_t> job;  // an index into the programs checked now
  std::optional<CachedStep> cached;
};

// Every submission's rows, and the programs to check: each once, whoever
// shares it, and only if the cache lacks it.
struct GradingPlan {
  std::vector<std::vector<Row>> rows;  // per submission, in the ladder's order
  std::vector<PlannedStep> programs;
  std::vector<std::string> programDigests;
  std::size_t fromCache = 0, shared = 0;
};

GradingPlan planGrading(const std::vector<Submission>& submissions, const std::vector<const StepSpec*>& steps, const CommonOptions& common,
                        const ResultCache& cache, bool fresh) {
  std::set<std::string> every;
  for (const StepSpec* spec : steps) every.insert(spec->id);
  GradingPlan plan;
  plan.rows.resize(submissions.size());
  SourceBytes bytes;
  std::map<std::string, std::size_t> programByDigest;
  std::map<std::string, std::optional<CachedStep>> looked;
  for (std::size_t i = 0; i < submissions.size(); ++i) {
    const Submission& s = submissions[i];
    if (!s.manifest) {
      for (const StepSpec* spec : steps) {
        Row row;
        row.own.spec = spec;
        row.own.decided = decidedStep(spec->id, Status::Invalid, s.unusable, s.unusableBecause);
        plan.rows[i].push_back(std::move(row));
      }
      continue;
    }
    for (auto& planned : planSteps(steps, &*s.manifest, every, common)) {
      Row row{std::move(planned), {}, {}};
      // One wording for the class, where grouping counts it (run's names the manifest's path).
      if (row.own.decided) row.own.decided->reason = "the manifest maps no shaders to this step";
      else {
        const std::string digest = cache.digestOf(programKey(row.own, bytes));
        auto [hit, lookedUp] = looked.try_emplace(digest);
        if (lookedUp && !fresh) hit->second = cache.find(digest);
        if (hit->second) {
          row.cached = hit->second;
          ++plan.fromCache;
        } else if (auto it = programByDigest.find(digest); it != programByDigest.end()) {
          row.job = it->second;
          ++plan.shared;
        } else {
          row.job = plan.programs.size();
          programByDigest.emplace(digest, plan.programs.size());
          PlannedStep program = row.own;
          program.options.artifactsDirectory = cache.imagesFolder(digest).string();
          std::error_code ec;
          fs::remove_all(program.options.artifactsDirectory, ec);  // a previous entry's images are not this one's
          plan.programs.push_back(std::move(program));
          plan.programDigests.push_back(digest);
        }
      }
      plan.rows[i].push_back(std::move(row));
    }
  }
  return plan;
}

// A submission's run: each row's result, named by its own sources.
RunResult runOf(const std::vector<Row>& rows, const RunResult& checked) {
  RunResult run;
  for (const Row& row : rows) {
    if (row.own.decided) {
      run.steps.push_back(*row.own.decided);
      continue;
    }
    run.steps.push_back(stampedWithSources(row.cached ? row.cached->step : checked.steps[*row.job], row.own));
    if (run.renderer.empty()) run.renderer = row.cached ? row.cached->renderer : checked.renderer;
  }
  run.status = worstOf(run.steps);
  return run;
}

// report.json and report.html (its failing scenes' images read from the cache); false after printing why not.
bool writeSubmissionReports(const fs::path& folder, const std::string& name, RunResult run) {
  const std::string json = jsonText(toJson(run), 2);
  takeScenePictures(run, false);
  std::error_code ec;
  fs::create_directories(folder, ec);
  bool ok = true;
  for (const auto& [file, contents] : {std::pair{folder / "report.json", json}, std::pair{folder / "report.html", toHtml(run, {"phongcheck grade", name})}})
    if (auto problem = writeOutputFile(file, contents); !problem.empty()) {
      std::cerr << "phongcheck: error: " << problem << "\n";
      ok = false;
    }
  return ok;
}

// "ben: 1 of 2 points (1 fail, 1 pass) [1 checked now, 1 from the cache]".
void printSubmissionLine(const Submission& s, const GradedSubmission& g, const std::vector<Row>& rows) {
  std::map<Status, int> counts;
  for (const auto& st : g.steps) ++counts[st.status];
  std::string tally;
  for (Status st : kAllStatuses)
    if (counts[st]) tally += (tally.empty() ? "" : ", ") + std::to_string(counts[st]) + " " + std::string(statusName(st));
  const auto checkedNow = std::count_if(rows.begin(), rows.end(), [](const Row& r) { return r.job.has_value(); });
  const auto cached = std::count_if(rows.begin(), rows.end(), [](const Row& r) { return r.cached.has_value(); });
  std::cout << fmt::format("{}: {:g} of {:g} points ({}) [{} checked now, {} from the cache]", s.name, g.total(), g.outOf(), tally, checkedNow, cached)
            << (s.origin == ManifestOrigin::Init ? "; manifest written by init" : "") << (s.unusable.empty() ? "" : "; " + s.unusable) << "\n";
}

// Nothing of a previous grading stays under OUT/submissions but what this one writes.
void clearSubmissionsFolder(const fs::path& outFolder, const std::vector<Submission>& submissions) {
  std::error_code ec;
  const fs::path root = outFolder / "submissions";
  for (const auto& s : submissions) fs::remove_all(root / s.name, ec);
  std::set<std::string> names;
  for (const auto& s : submissions) names.insert(s.name);
  for (const auto& entry : fs::directory_iterator(root, ec))
    if (!names.count(entry.path().filename().string())) fs::remove_all(entry.path(), ec);
}

}  // namespace

int runGrade(const GradeCommand& command) {
  const auto suite = loadSuiteOrReport(command.common.suiteFile);
  if (!suite) return int(ExitCode::BadUsage);
  const auto points = loadPointsOrReport(command.common.pointsFile, *suite);
  if (!points) return int(ExitCode::BadUsage);
  const auto [shardIndex, shardCount] = command.shard.empty() ? std::pair{1, 1} : parseShard(command.shard);
  if (shardCount == 0) return usageError("--shard " + command.shard + ": K/N with 1 ≤ K ≤ N ≤ 1000, e.g. 2/4");
  std::error_code ec;
  const fs::path classFolder = command.classFolder, outFolder = fs::absolute(command.outFolder, ec).lexically_normal();
  if (!fs::is_directory(classFolder, ec)) return usageError(command.classFolder + ": not a folder (grade takes a folder with a subfolder per submission)");
  if (fs::exists(outFolder, ec) && !fs::is_directory(outFolder, ec)) return usageError("--out " + command.outFolder + ": not a folder");
  if (fs::equivalent(classFolder, outFolder, ec)) return usageError("--out must not be the class folder itself (its reports would look like submissions)");
  fs::create_directories(outFolder / "submissions", ec);
  if (ec) return usageError("--out " + command.outFolder + ": " + ec.message());

  std::string error;
  const auto selected = selectedSteps(command.steps, *suite, error);
  if (!selected) return usageError(error);
  const std::vector<const StepSpec*>& steps = *selected;

  bool failed = false;
  std::vector<Submission> all = listSubmissions(classFolder, outFolder, failed);
  if (failed) return int(ExitCode::BadUsage);
  if (all.empty()) return usageError(command.classFolder + ": no submission folders in it (grade takes a folder with a subfolder per submission)");
  std::vector<Submission> submissions;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (int(i % std::size_t(shardCount)) == shardIndex - 1) submissions.push_back(std::move(all[i]));
  std::cout << "grading " << submissions.size() << " submission" << (submissions.size() == 1 ? "" : "s") << " of " << command.classFolder
            << (command.shard.empty() ? "" : fmt::format(" (shard {}/{} of {})", shardIndex, shardCount, all.size())) << "\n";
  clearSubmissionsFolder(outFolder, submissions);

  CommonOptions common = command.common;
  common.keepSources = true;     // each submission's page shows its sources
  common.keepReferences = true;  // a class asks for the same images again and again
  findManifests(submissions, *suite, outFolder, common);
  const ResultCache cache(outFolder / ".cache", *suite);
  GradingPlan plan = planGrading(submissions, steps, common, cache, command.fresh);
  std::cout << fmt::format("{} program{} to check, {} step{} from the cache, {} the same program as another submission's\n",
                           plan.programs.size(), plan.programs.size() == 1 ? "" : "s", plan.fromCache, plan.fromCache == 1 ? "" : "s", plan.shared);

  RunResult checked;
  {
    ProgressLine progress("checking programs", plan.programs.size());
    checked = checkInWorkers(std::move(plan.programs), common, [&](const StepResult&, const std::string&) { progress.advance(); });
  }
  for (std::size_t j = 0; j < checked.steps.size(); ++j)
    if (auto problem = cache.store(plan.programDigests[j], checked.steps[j], checked.renderer); !problem.empty()) {
      std::cerr << "phongcheck: warning: the cache under " << (outFolder / ".cache").string() << " could not be written (" << problem
                << "): the next grading checks these again\n";
      break;
    }

  ClassGrade grade;
  for (const StepSpec* spec : steps) grade.stepIds.push_back(spec->id);
  bool written = true, anyError = false;
  for (std::size_t i = 0; i < submissions.size(); ++i) {
    const Submission& s = submissions[i];
    const RunResult run = runOf(plan.rows[i], checked);
    anyError = anyError || std::any_of(run.steps.begin(), run.steps.end(), [](const StepResult& st) { return st.status == Status::Error; });
    written = writeSubmissionReports(outFolder / submissionFolder(s.name), s.name, run) && written;
    grade.submissions.push_back(gradedSubmission(s.name, s.origin, s.note.empty() ? s.unusable : s.note, run, *points));
    printSubmissionLine(s, grade.submissions.back(), plan.rows[i]);
  }
  std::cout << "\n";
  printClassSummary(std::cout, grade);
  written = writeClassFiles(outFolder, grade, command.shard.empty() ? "" : fmt::format("{}/{}", shardIndex, shardCount)) && written;
  if (!written) return int(ExitCode::InternalError);
  std::cout << "\nwrote " << (outFolder / "class.csv").string() << ", class.json, class.html and under submissions/ a report.json and report.html each\n";
  if (anyError) {
    std::cerr << "phongcheck: error: some steps ended in `error` (the machine, not the submission): their points may be wrong; grade again\n";
    return int(ExitCode::InternalError);
  }
  return 0;
}

}  // namespace phongcheck
