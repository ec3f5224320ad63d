// `phongcheck init`: discovery and a starting manifest.
#include "harness/cli/command_support.h"
#include "harness/report/output_file.h"
#include "harness/submission/discover.h"
#include "harness/submission/manifest.h"

#include <filesystem>
#include <iostream>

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
  if (auto error = writeOutputFile(manifest, manifestFor(found, *suite, *validator)); !error.empty()) {
    std::cerr << "phongcheck: error: " << error << "\n";
    return int(ExitCode::InternalError);
  }
  std::cout << "wrote " << manifest.string() << ": check its guesses, then `phongcheck run " << target << "`\n";
  return 0;
}

}  // namespace phongcheck
