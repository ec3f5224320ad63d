// The `phongcheck` subcommands. Each returns the process exit code; only
// these and main() print or decide exit codes.
#pragma once

#include "harness/core/fault_injection.h"
#include "harness/grade/course_points.h"
#include "harness/source/webgl_target.h"

#include <chrono>
#include <string>
#include <vector>

namespace phongcheck {

struct CommonOptions {
  std::string suiteFile;   // empty: the bundled ladder
  std::string jsonFile;    // empty: no JSON report
  std::string junitFile;   // empty: no JUnit report
  std::string htmlFile;    // empty: no HTML report
  std::string gradescopeFile;  // empty: no Gradescope results.json
  std::string codeQualityFile;  // empty: no GitLab code-quality report
  std::string annotations;     // "github": workflow-command annotations and a job summary; "none"; "": github under GitHub Actions
  std::string annotationRoot;  // the submission's folder relative to where the command runs: what the CI's paths start with
  std::string pointsFile;      // --points: a course file (grade/course_points.h); empty: 1 a step
  CoursePoints points;         // what it says, once loaded (run, check, grade)
  std::string artifactsDirectory;
  bool artifactsTemporary = false;  // the folder is the run's own, for --html only (removed after)
  // Workers keep the reference images they compute for the next job that
  // asks (grade, versions, watch: the same scenes again and again). Off for
  // one ladder, whose scenes all differ: there the memory it holds costs
  // more in fresh pages than it saves (measured: run 0.38 s → 0.69 s).
  bool keepReferences = false;
  bool keepSources = false;  // workers send back each step's source lines: set with --html (main), and by versions for its diffs
  bool strict = false;
  double timeoutSeconds = 5.0;     // the student's: validation, compile and the verdict's draws
  double diagnosisSeconds = 30.0;  // then the diagnosis of a failing step, on its own clock
  std::size_t memoryLimitMiB = 4096;
  int jobs = 0;            // workers; 0: one per core
  FaultInjection fault;    // --fault-inject (tests only)
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();  // the run's start (Gradescope's execution_time)
};

struct CheckCommand {
  CommonOptions common;
  std::string step;
  std::string vertexFile;
  std::string fragmentFile;
  std::vector<std::string> binds;
  std::vector<std::string> sets;
  WebglTarget webgl;  // --webgl, --extension: what the page compiles the pair for (a manifest's [webgl])
  std::vector<std::string> limits;  // --limit KEY=N: a device limit raised, as a manifest's [webgl] KEY = N
};

struct RunCommand {
  CommonOptions common;
  std::string submission;  // folder or manifest; empty: the bundled shaders
  std::string steps;       // comma-separated ids; empty: all the manifest maps
  std::string require;     // comma-separated ids or "all"
};

struct ProbeCommand {
  CheckCommand check;     // step, shaders, bindings, suite, --json, --timeout
  std::string expression;
  int afterLine = 0;      // 0: the end of main()
  std::string stage;      // "", "vertex" or "fragment"
  std::string scene;
  std::string pixel;      // "X,Y"
  std::string region;     // "X,Y,W,H": every pixel of it, with an EXR value image and a heat map
  bool all = false;       // the whole image, likewise
};

struct StressCommand {
  CommonOptions common;
  std::string submission;  // folder or manifest; empty: the bundled shaders
  std::string catalogue;   // empty: stress.toml beside the suite
};

struct VersionsCommand {
  CommonOptions common;
  std::vector<std::string> folders;  // one per saved version, each with its phongcheck.toml (or, with --git, the one submission)
  std::string gitRange;              // --git REV-RANGE: the versions are these commits
  std::string steps;                 // comma-separated ids; empty: all
};

struct WatchCommand {
  CommonOptions common;
  std::string submission;  // a folder or manifest; or, with `step`, the two files
  std::string step;
  std::string vertexFile, fragmentFile;
  std::vector<std::string> binds, sets;
  WebglTarget webgl;                // with --step, as check's --webgl and --extension
  std::vector<std::string> limits;  // with --step, as check's --limit
};

struct GradeCommand {
  CommonOptions common;      // suite, points, precision, time and memory limits, workers
  std::string classFolder;   // a subfolder per submission
  std::string outFolder;     // class.csv, class.json, class.html, submissions/NAME/, .cache/
  std::string shard;         // "K/N": only every N-th submission from the K-th (natural order)
  std::string steps;         // comma-separated ids; empty: every step of the ladder
  bool fresh = false;        // check everything again (the cache is rewritten, not read)
};

struct MergeCommand {
  std::vector<std::string> shardFolders;  // each a `grade --shard` output folder
  std::string outFolder;
};

struct InitCommand {
  std::string target;      // a folder, or one file
  std::string suiteFile;
  bool force = false;      // write over an existing phongcheck.toml
  double timeoutSeconds = 30.0;  // the worker that reads the submission
  std::size_t memoryLimitMiB = 4096;
  FaultInjection fault;          // --fault-inject (tests only)
};

struct StudyCommand {
  CommonOptions common;
  std::string outDirectory = "study";
  bool quick = false;  // a small sweep (tests): 8×4 to 64×32, 96², 3 warm draws
};

[[nodiscard]] int runStress(const StressCommand& command);
[[nodiscard]] int runStudy(const StudyCommand& command);
[[nodiscard]] int runCheck(const CheckCommand& command);
[[nodiscard]] int runProbe(const ProbeCommand& command);
[[nodiscard]] int runRun(const RunCommand& command);
[[nodiscard]] int runSteps(const std::string& suiteFile, bool quantities);
[[nodiscard]] int runInit(const InitCommand& command);
[[nodiscard]] int runVersions(const VersionsCommand& command);
[[nodiscard]] int runWatch(const WatchCommand& command);
[[nodiscard]] int runGrade(const GradeCommand& command);
[[nodiscard]] int runMerge(const MergeCommand& command);

}  // namespace phongcheck
