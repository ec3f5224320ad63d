// `phongcheck versions DIR…`: each folder a saved version of one project,
// with its phongcheck.toml; in natural order (ver9 before ver10). Every
// version's steps are checked in one pool of workers, and a step whose
// program is the same as an earlier version's (the same source bytes, the
// same defines, bindings and constants) is not checked again: its result is
// reused. The table, the breaks and their diffs are versions_report.h's.
#include "harness/cli/command_support.h"
#include "harness/cli/commands.h"
#include "harness/report/json_text.h"
#include "harness/report/output_file.h"
#include "harness/report/versions_report.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace phongcheck {
namespace {

namespace fs = std::filesystem;

// ver9 < ver10 < ver027 < ver028BAD: digit runs compare as numbers.
bool naturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const bool da = std::isdigit(static_cast<unsigned char>(a[i])), db = std::isdigit(static_cast<unsigned char>(b[j]));
    if (da && db) {
      std::size_t ei = i, ej = j;
      while (ei < a.size() && std::isdigit(static_cast<unsigned char>(a[ei]))) ++ei;
      while (ej < b.size() && std::isdigit(static_cast<unsigned char>(b[ej]))) ++ej;
      std::string na = a.substr(i, ei - i), nb = b.substr(j, ej - j);
      na.erase(0, std::min(na.find_first_not_of('0'), na.size()));
      nb.erase(0, std::min(nb.find_first_not_of('0'), nb.size()));
      if (na.size() != nb.size()) return na.size() < nb.size();
      if (na != nb) return na < nb;
      i = ei, j = ej;
      continue;
    }
    if (a[i] != b[j]) return a[i] < b[j];
    ++i, ++j;
  }
  return a.size() - i < b.size() - j;
}

// A source's bytes, for the cache key only (nothing is parsed here); a file
// too large or unreadable gets a key of its own, so it is never shared.
std::string bytesOf(const SourceRef& ref, std::size_t unique) {
  constexpr std::uintmax_t kLargest = std::uintmax_t(16) << 20;
  std::error_code ec;
  const auto size = fs::file_size(ref.file, ec);
  if (ec || size > kLargest) return "\x01unread " + std::to_string(unique);
  std::ifstream in(ref.file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Everything that decides a step's result, but the folder it sits in.
std::string programKey(const PlannedStep& p, std::size_t unique) {
  std::ostringstream key;
  key << p.spec->id << '\0' << bytesOf(p.sources.vertex, unique) << '\0' << p.sources.vertex.selector << '\0'
      << bytesOf(p.sources.fragment, unique) << '\0' << p.sources.fragment.selector << '\0';
  for (const auto& d : p.sources.defines) key << d.name << '=' << d.value << '\0';
  for (const auto& [name, quantity] : p.options.bindings) key << name << '=' << quantity << '\0';
  for (const auto& [name, quantity] : p.options.sharedBindings) key << name << ':' << quantity << '\0';
  for (const auto& [name, values] : p.options.constants) {
    key << name << '=';
    for (double v : values) key << v << ',';
    key << '\0';
  }
  return key.str();
}

struct LoadedVersion {
  std::string name;
  Manifest manifest;
};

}  // namespace

int runVersions(const VersionsCommand& command) {
  const auto suite = loadSuiteOrReport(command.common.suiteFile);
  if (!suite) return int(ExitCode::BadUsage);
  if (command.folders.empty()) return usageError("versions: name the folders of the versions (ver027 ver028BAD …)");
  std::vector<LoadedVersion> versions;
  for (const auto& folder : command.folders) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) return usageError(folder + ": not a folder (versions takes one folder per saved version)");
    if (!fs::exists(fs::path(folder) / kManifestName, ec))
      return usageError(folder + ": no " + kManifestName + " (copy another version's in, or run `phongcheck init " + folder + "`)");
    std::optional<Manifest> manifest;
    if (!loadSubmission(folder, *suite, manifest)) return int(ExitCode::BadUsage);
    const fs::path path = fs::path(folder).lexically_normal();
    versions.push_back({(path.filename().empty() ? path.parent_path() : path).filename().string(), std::move(*manifest)});
  }
  std::stable_sort(versions.begin(), versions.end(), [](const LoadedVersion& a, const LoadedVersion& b) { return naturalLess(a.name, b.name); });
  for (std::size_t i = 1; i < versions.size(); ++i)
    if (versions[i].name == versions[i - 1].name) return usageError("two versions are both named " + versions[i].name);

  std::optional<std::set<std::string>> only;
  std::string error;
  if (!command.steps.empty() && !(only = stepIds(command.steps, *suite, error))) return usageError(error);
  std::vector<const StepSpec*> steps;
  for (const auto& spec : suite->steps)
    if (!only || only->count(spec.id)) steps.push_back(&spec);

  CommonOptions common = command.common;
  common.keepSources = true;  // the diff between versions is of the lines each checked
  std::vector<PlannedStep> unique;
  std::map<std::string, std::size_t> byKey;
  std::vector<std::vector<std::pair<std::size_t, PlannedStep>>> rows(versions.size());  // per version: (unique index, its own row)
  for (std::size_t v = 0; v < versions.size(); ++v) {
    for (auto& p : planSteps(steps, &versions[v].manifest, {}, common)) {
      const auto [it, added] = byKey.try_emplace(programKey(p, unique.size()), unique.size());
      if (added) unique.push_back(p);
      rows[v].emplace_back(it->second, std::move(p));
    }
  }
  std::size_t reused = 0;
  for (const auto& r : rows) reused += r.size();
  reused -= unique.size();
  std::cout << "versions, in order: ";
  for (std::size_t v = 0; v < versions.size(); ++v) std::cout << (v ? ", " : "") << versions[v].name;
  std::cout << "\n" << unique.size() << " distinct programs to check, " << reused << " the same as in an earlier version (not checked again)\n\n";

  const RunResult checked = checkInWorkers(std::move(unique), common);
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
