// What the subcommands share: suite loading, usage errors, results decided
// without a worker, worker options, bindings, and the set-up of the
// commands that take one shader pair (check, probe).
#pragma once

#include "harness/cli/arguments.h"
#include "harness/cli/commands.h"
#include "harness/cli/step_plan.h"
#include "harness/pipeline/check_step.h"
#include "harness/pipeline/served_references.h"
#include "harness/render/renderer.h"
#include "harness/suite/suite.h"
#include "harness/validate/validator.h"
#include "harness/worker/worker_pool.h"

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace phongcheck {

// Prints "phongcheck: error: …" and returns the usage exit code (2).
int usageError(const std::string& message);
// The suite at `file` (empty: the bundled ladder), or nothing after printing why.
[[nodiscard]] std::optional<Suite> loadSuiteOrReport(const std::string& file);
[[nodiscard]] std::string unknownStepMessage(const std::string& id, const Suite& suite);
// "a,b,c" (or "all") → ids, each known to the suite; else nothing, with `error` saying why.
[[nodiscard]] std::optional<std::set<std::string>> stepIds(const std::string& list, const Suite& suite, std::string& error);
// The suite's steps that --steps LIST names, in the suite's order (LIST empty: all of them); else nothing, with `error` saying why.
[[nodiscard]] std::optional<std::vector<const StepSpec*>> selectedSteps(const std::string& list, const Suite& suite, std::string& error);
[[nodiscard]] StepResult decidedStep(const std::string& id, Status status, std::string reason,
                                     std::vector<Diagnostic> diagnostics = {});
// The course file's points (`file` empty: 1 a step), or nothing after printing why it cannot be used.
[[nodiscard]] std::optional<CoursePoints> loadPointsOrReport(const std::string& file, const Suite& suite);
[[nodiscard]] PoolOptions poolOptions(const CommonOptions& common, std::size_t jobs);
// Fewer workers than cores: a job may use a second thread of its own.
[[nodiscard]] bool hasSpareCore(const PoolOptions& pool);

// Output paths are looked at before any work: a run never ends with its
// report lost to a path that could not have worked, and a previous run's
// reports are removed (a killed run leaves none to be taken for its own).
// A report written to standard output sends the terminal table to stderr.
// The exit code when one cannot be used, after printing why.
[[nodiscard]] std::optional<int> prepareOutputs(const CommonOptions& common);

// A folder of this process's own under $TMPDIR, removed with what it holds
// when the object goes.
class TemporaryFolder {
 public:
  explicit TemporaryFolder(const std::string& prefix);
  ~TemporaryFolder();
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& error() const { return error_; }  // why it could not be made

 private:
  std::string path_, error_;
};

// Each worker process makes its own validator and GL context on first use.
struct WorkerState {
  std::unique_ptr<Validator> validator;
  std::optional<RendererOrError> renderer;
  // Kept from job to job (a class asks for the same images again and again);
  // a command `serve` forked starts with the server's (served_references.h).
  ReferenceCache references = servedReferences() ? *servedReferences() : ReferenceCache{};
};

// Explicit bindings (--bind) first, then `shared` (a manifest's [bind]),
// then the names the ladder's own shaders use.
[[nodiscard]] CheckOptions optionsFor(const CommonOptions& common, const StepSpec& step,
                                      std::map<std::string, std::string> explicitBindings,
                                      std::map<std::string, std::string> shared,
                                      std::map<std::string, std::vector<double>> constants);

// What `check` and `probe` share: the suite, the step, --bind/--set and
// where the two sources are. A file that is not there is bad usage
// (exitCode set); its text is read in the worker (step_plan.h: readPair).
struct PairCommand {
  std::optional<Suite> suite;
  const StepSpec* step = nullptr;
  ParsedAssignments assignments;
  PairSource sources;
  std::optional<int> exitCode;
};
[[nodiscard]] PairCommand preparePairCommand(const CheckCommand& command);

}  // namespace phongcheck
