// `phongcheck init`: discovery and a starting manifest. Everything that
// reads the submission's text (the JS and HTML readers, glslang) runs in a
// worker with the time and memory limits of a step: a hostile file costs
// that worker, never the parent.
#include "harness/cli/command_support.h"
#include "harness/cli/init_job.h"
#include "harness/report/output_file.h"
#include "harness/submission/manifest.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace phongcheck {

int runInit(const InitCommand& command) {
  namespace fs = std::filesystem;
  const std::string& target = command.target;
  const auto suite = loadSuiteOrReport(command.suiteFile);
  if (!suite) return int(ExitCode::BadUsage);
  std::error_code ec;
  if (!fs::exists(target, ec)) return usageError(target + ": no such folder or file");
  const fs::path given(target);
  const fs::path container = fs::is_directory(given, ec) ? given : given.has_parent_path() ? given.parent_path() : fs::path(".");
  const fs::path folder = fs::absolute(container, ec).lexically_normal();
  const fs::path manifest = folder / kManifestName;
  if (fs::exists(manifest, ec) && !command.force) {
    return usageError(manifest.string() + " exists already; edit it, or pass --force to write a new one over it");
  }
  if (auto problems = checkOutputPaths({{"the manifest", manifest.string()}}); !problems.empty()) return usageError(problems.front());

  const WorkerJob job = [&](std::size_t, const SendProvisional&) { return discoverInWorker(fs::absolute(target), folder, *suite, command.fault); };
  PoolOptions pool;
  pool.workers = 1;
  pool.timeoutSeconds = command.timeoutSeconds;
  pool.memoryLimitMiB = command.memoryLimitMiB;
  const JobResult result = runJobs(1, job, [](std::size_t) { return std::string("init"); }, pool).front();
  if (result.step.status == Status::Timeout) {
    return usageError(fmt::format("reading {} took longer than {:g} s and was stopped (a file too large for a shader project?); "
                                  "--timeout raises the limit", target, command.timeoutSeconds));
  }
  if (result.step.status != Status::Pass) {
    return usageError("reading " + target + " was stopped: " + result.step.reason + " (--memory-limit raises the memory limit)");
  }
  const auto found = answerAs<InitAnswer>(result);
  std::cout << found.listing;
  if (!found.warning.empty()) std::cerr << "phongcheck: warning: " << found.warning << "\n";
  if (found.programs == 0) {
    return usageError(found.stages == 0 ? "no shader found in " + target +
                                              " (looked for .vert .frag .glsl .vs .fs .vsh .fsh files, shader strings in .js, x-shader script tags in .html)"
                                        : std::to_string(found.stages) + " shader stages found in " + target +
                                              ", but no vertex and fragment shader pair links (listed above, each with why)");
  }
  // A manifest that maps no step would only make `run` fail: nothing is written.
  if (found.verified + found.guessed == 0) {
    return usageError(std::to_string(found.programs) + " program(s) found in " + target +
                      ", but none serves a step of the ladder (listed above, each with what was read from its code); no manifest written");
  }
  if (auto error = writeOutputFile(manifest, found.manifest); !error.empty()) {
    std::cerr << "phongcheck: error: " << error << "\n";
    return int(ExitCode::InternalError);
  }
  std::cout << "wrote " << manifest.string() << ": " << found.verified << " steps verified by rendering, " << found.guessed
            << " guessed" << (found.guessed > 0 ? " (check those)" : "") << "; then `phongcheck run " << target << "`\n";
  return 0;
}

}  // namespace phongcheck
