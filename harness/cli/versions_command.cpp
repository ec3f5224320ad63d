// `phongcheck versions DIR…`: each folder a saved version of one project,
// with its phongcheck.toml; in natural order (ver9 before ver10). Every
// version's steps are checked in one pool of workers, and a step whose
// program is the same as an earlier version's (the same source bytes, the
// same defines, bindings and constants) is not checked again: its result is
// reused. The table, the breaks and their diffs are versions_report.h's.
#include "harness/cli/command_support.h"
#include "harness/cli/commands.h"
#include "harness/cli/program_key.h"
#include "harness/cli/progress_line.h"
#include "harness/core/natural_order.h"
#include "harness/report/json_text.h"
#include "harness/report/output_file.h"
#include "harness/report/versions_report.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

extern char** environ;

namespace phongcheck {
namespace {

namespace fs = std::filesystem;

struct LoadedVersion {
  std::string name;
  Manifest manifest;
};

// Runs a program (no shell) with its output in `out`; its exit status, -1 when it could not start.
int runProgram(const std::vector<std::string>& args, std::string* out) {
  int pipeFds[2];
  if (pipe(pipeFds) != 0) return -1;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipeFds[1], 1);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addclose(&actions, pipeFds[0]);
  std::vector<char*> argv;
  std::vector<std::string> copy = args;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int started = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipeFds[1]);
  std::string text;
  char chunk[4096];
  for (ssize_t n; (n = read(pipeFds[0], chunk, sizeof chunk)) > 0;) text.append(chunk, std::size_t(n));
  close(pipeFds[0]);
  if (started != 0) return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  if (out) *out = std::move(text);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string firstLine(const std::string& text) { return text.substr(0, text.find('\n')); }

// --git RANGE: each commit of the range, oldest first, exported (git
// archive, then tar) into `into` as "01-1a2b3c4/…"; the folders of the
// submission in each. A commit without the manifest gets the working
// tree's (`borrowed` says which). Empty after printing why not.
constexpr std::size_t kMostCommits = 100;
std::vector<std::string> exportCommits(const std::string& range, const std::string& folder, const std::string& into,
                                       std::vector<std::string>& borrowed) {
  std::string top, prefix, list;
  if (runProgram({"git", "-C", folder, "rev-parse", "--show-toplevel"}, &top) != 0 ||
      runProgram({"git", "-C", folder, "rev-parse", "--show-prefix"}, &prefix) != 0) {
    std::cerr << "phongcheck: error: --git: " << folder << " is not in a git repository (or git is missing)\n";
    return {};
  }
  top = firstLine(top), prefix = firstLine(prefix);
  if (runProgram({"git", "-C", folder, "rev-list", "--reverse", range, "--"}, &list) != 0) {
    std::cerr << "phongcheck: error: --git " << range << ": git knows no such range of commits (e.g. HEAD~5..HEAD, or main)\n";
    return {};
  }
  std::vector<std::string> commits;
  std::istringstream lines(list);
  for (std::string c; std::getline(lines, c);)
    if (!c.empty()) commits.push_back(c);
  if (commits.empty() || commits.size() > kMostCommits) {
    std::cerr << "phongcheck: error: --git " << range << ": " << commits.size() << " commits; give a range of 1 to " << kMostCommits << "\n";
    return {};
  }
  const fs::path ownManifest = fs::path(folder) / kManifestName;
  std::vector<std::string> folders;
  for (std::size_t i = 0; i < commits.size(); ++i) {
    const std::string name = fmt::format("{:0{}}-{}", i + 1, commits.size() >= 10 ? 2 : 1, commits[i].substr(0, 7));
    const fs::path root = fs::path(into) / name, tar = fs::path(into) / (name + ".tar");
    std::error_code ec;
    fs::create_directories(root, ec);
    if (runProgram({"git", "-C", top, "archive", "--format=tar", "-o", tar.string(), commits[i]}, nullptr) != 0 ||
        runProgram({"tar", "-xf", tar.string(), "-C", root.string()}, nullptr) != 0) {
      std::cerr << "phongcheck: error: --git: commit " << commits[i] << " could not be exported (git archive, tar)\n";
      return {};
    }
    fs::remove(tar, ec);
    const fs::path submission = root / prefix;
    fs::create_directories(submission, ec);
    if (!fs::exists(submission / kManifestName, ec) && fs::exists(ownManifest, ec)) {
      fs::copy_file(ownManifest, submission / kManifestName, ec);
      borrowed.push_back(name);
    }
    folders.push_back(submission.string());
  }
  return folders;
}

// A version's name: its folder's, or for --git the commit's folder under the export.
std::string versionName(const std::string& folder, const std::string& exportRoot) {
  const fs::path path = fs::path(folder).lexically_normal();
  if (!exportRoot.empty()) return fs::relative(path, exportRoot).begin()->string();
  return (path.filename().empty() ? path.parent_path() : path).filename().string();
}

}  // namespace

int runVersions(const VersionsCommand& command) {
  const auto suite = loadSuiteOrReport(command.common.suiteFile);
  if (!suite) return int(ExitCode::BadUsage);
  std::vector<std::string> folders = command.folders;
  std::optional<TemporaryFolder> exported;  // --git: the commits' files, removed at the end
  std::vector<std::string> borrowed;
  if (!command.gitRange.empty()) {
    if (folders.size() > 1) return usageError("versions --git takes one submission folder (default: .)");
    exported.emplace("phongcheck-versions-");
    if (!exported->error().empty()) return usageError("--git: " + exported->error());
    folders = exportCommits(command.gitRange, folders.empty() ? "." : folders[0], exported->path(), borrowed);
    if (folders.empty()) return int(ExitCode::BadUsage);
  }
  if (folders.empty()) return usageError("versions: name the folders of the versions (ver027 ver028BAD …), or --git RANGE");
  std::vector<LoadedVersion> versions;
  for (const auto& folder : folders) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) return usageError(folder + ": not a folder (versions takes one folder per saved version)");
    if (!fs::exists(fs::path(folder) / kManifestName, ec))
      return usageError((exported ? versionName(folder, exported->path()) : folder) + ": no " + kManifestName +
                        (exported ? " in that commit nor in the working tree (run `phongcheck init`)"
                                  : " (copy another version's in, or run `phongcheck init " + folder + "`)"));
    std::optional<Manifest> manifest;
    if (!loadSubmission(folder, *suite, manifest)) return int(ExitCode::BadUsage);
    versions.push_back({versionName(folder, exported ? exported->path() : ""), std::move(*manifest)});
  }
  // Commits come oldest first already (their names sort that way too).
  std::stable_sort(versions.begin(), versions.end(), [](const LoadedVersion& a, const LoadedVersion& b) { return naturalLess(a.name, b.name); });
  for (std::size_t i = 1; i < versions.size(); ++i)
    if (versions[i].name == versions[i - 1].name) return usageError("two versions are both named " + versions[i].name);

  std::string error;
  const auto selected = selectedSteps(command.steps, *suite, error);
  if (!selected) return usageError(error);
  const std::vector<const StepSpec*>& steps = *selected;

  CommonOptions common = command.common;
  common.keepSources = true;     // the diff between versions is of the lines each checked
  common.keepReferences = true;  // each version asks for the same images
  std::vector<PlannedStep> unique;
  std::map<std::string, std::size_t> byKey;
  SourceBytes bytes;
  std::vector<std::vector<std::pair<std::size_t, PlannedStep>>> rows(versions.size());  // per version: (unique index, its own row)
  for (std::size_t v = 0; v < versions.size(); ++v) {
    for (auto& p : planSteps(steps, &versions[v].manifest, {}, common)) {
      const auto [it, added] = byKey.try_emplace(programKey(p, bytes), unique.size());
      if (added) unique.push_back(p);
      rows[v].emplace_back(it->second, std::move(p));
    }
  }
  std::size_t reused = 0;
  for (const auto& r : rows) reused += r.size();
  reused -= unique.size();
  std::cout << "versions, in order: ";
  for (std::size_t v = 0; v < versions.size(); ++v) std::cout << (v ? ", " : "") << versions[v].name;
  if (!borrowed.empty()) {
    std::cout << "\n(no " << kManifestName << " in ";
    for (std::size_t i = 0; i < borrowed.size(); ++i) std::cout << (i ? ", " : "") << borrowed[i];
    std::cout << ": the working tree's is used for them)";
  }
  std::cout << "\n" << unique.size() << " distinct programs to check, " << reused << " the same as in an earlier version (not checked again)\n\n";

  RunResult checked;
  {
    ProgressLine progress("checking programs", unique.size());
    checked = checkInWorkers(std::move(unique), common, [&](const StepResult&, const std::string&) { progress.advance(); });
  }
  std::vector<VersionRun> runs;
  for (std::size_t v = 0; v < versions.size(); ++v) {
    VersionRun run{versions[v].name, {}};
    run.run.renderer = checked.renderer;
    for (const auto& [index, own] : rows[v]) {
      StepResult step = checked.steps[index];
      step.vertexSource = own.sources.vertex.shown;  // reused results name this version's files
      step.fragmentSource = own.sources.fragment.shown;
      run.run.steps.push_back(std::move(step));
    }
    run.run.status = worstOf(run.run.steps);
    runs.push_back(std::move(run));
  }
  VersionHistory history = historyOf(runs);
  history.programsChecked = checked.steps.size();
  history.programsReused = reused;
  printVersions(std::cout, history, runs);

  bool written = true;
  for (const auto& [file, contents] : {std::pair{common.jsonFile, common.jsonFile.empty() ? "" : jsonText(versionsJson(history, runs), 2)},
                                       std::pair{common.htmlFile, common.htmlFile.empty() ? "" : versionsHtml(history, runs)}}) {
    if (file.empty()) continue;
    if (auto problem = writeOutputFile(file, contents); !problem.empty()) {
      std::cerr << "phongcheck: error: " << problem << "\n";
      written = false;
    }
  }
  if (!written) return int(ExitCode::InternalError);
  // A CI gate asks about the newest version.
  return int(exitCodeFor(runs.back().run.status));
}

}  // namespace phongcheck
