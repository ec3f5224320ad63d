// `phongcheck init`: discovery and a starting manifest. Everything that
// reads the submission's text (the JS and HTML readers, glslang) runs in a
// worker with the time and memory limits of a step: a hostile file costs
// that worker, never the parent.
#include "harness/cli/command_support.h"
#include "harness/report/output_file.h"
#include "harness/submission/discover.h"
#include "harness/submission/manifest.h"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <sstream>

namespace phongcheck {
namespace {

// In the worker: what was found, as the terminal shows it, and the manifest's text.
JobResult discoverInWorker(const std::filesystem::path& target, const std::filesystem::path& folder, const Suite& suite) {
  injectFaultFor("init");
  const Discovery found = discoverPrograms(target, folder);
  std::ostringstream listing;
  for (const auto& p : found.programs) {
    listing << p.vertex.ref << " (line " << p.vertex.line << ") + " << p.fragment.ref << " (line " << p.fragment.line
            << ")\n    looks like " << p.looksLike << "; steps:";
    for (const auto& g : p.steps) listing << " " << g.step << (g.set.empty() ? "" : " " + g.set);
    listing << "\n";
  }
  for (const auto& u : found.unpaired) listing << u << ": no partner stage found\n";
  for (const auto& s : found.skipped) listing << s << "\n";
  JobResult r;
  r.step.id = "init";
  r.step.status = Status::Pass;  // read to the end: what was found is in `extra`
  r.extra = {{"programs", found.programs.size()}, {"listing", listing.str()}};
  if (!found.programs.empty()) {
    auto validator = makeGlslangValidator();
    r.extra["manifest"] = manifestFor(found, suite, *validator);
  }
  return r;
}

}  // namespace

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

  const WorkerJob job = [&](std::size_t) { return discoverInWorker(fs::absolute(target), folder, *suite); };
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
  const auto& e = result.extra;
  std::cout << e.value("listing", std::string());
  if (e.value("programs", 0) == 0) {
    return usageError("no shader program found in " + target +
                      " (looked for .vert/.frag/.glsl files, shader strings in .js, x-shader script tags in .html)");
  }
  if (auto error = writeOutputFile(manifest, e.value("manifest", std::string())); !error.empty()) {
    std::cerr << "phongcheck: error: " << error << "\n";
    return int(ExitCode::InternalError);
  }
  std::cout << "wrote " << manifest.string() << ": check its guesses, then `phongcheck run " << target << "`\n";
  return 0;
}

}  // namespace phongcheck
