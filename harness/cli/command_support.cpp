#include "harness/cli/command_support.h"

#include "harness/bind/quantity.h"
#include "harness/report/output_file.h"
#include "harness/source/read_source.h"

#include <stdlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

namespace phongcheck {

int usageError(const std::string& message) {
  std::cerr << "phongcheck: error: " << message << "\n";
  return int(ExitCode::BadUsage);
}

std::optional<Suite> loadSuiteOrReport(const std::string& file) {
  const std::filesystem::path path = file.empty() ? defaultSuitePath() : std::filesystem::path(file);
  if (!std::filesystem::is_regular_file(path)) {
    std::cerr << "phongcheck: error: " << path.string() << ": no such suite file (set --suite or PHONGCHECK_SUITE)\n";
    return std::nullopt;
  }
  auto loaded = loadSuite(path);
  if (!loaded.errors.empty()) {
    for (const auto& d : loaded.errors) std::cerr << formatDiagnostic(d) << "\n";
    std::cerr << "phongcheck: error: the suite " << path.string() << " cannot be used\n";
    return std::nullopt;
  }
  return std::move(loaded.suite);
}

std::string unknownStepMessage(const std::string& id, const Suite& suite) {
  const auto guesses = closestNames(id, suite.ids(), 1);
  return "unknown step '" + id + "'" + (guesses.empty() ? "" : " (did you mean '" + guesses.front() + "'?)") +
         "; `phongcheck steps` lists them";
}

std::optional<std::set<std::string>> stepIds(const std::string& list, const Suite& suite, std::string& error) {
  std::set<std::string> ids;
  if (list == "all") {
    for (const auto& s : suite.steps) ids.insert(s.id);
    return ids;
  }
  std::stringstream in(list);
  std::string id;
  while (std::getline(in, id, ',')) {
    if (id.empty()) continue;
    if (!suite.find(id)) {
      error = unknownStepMessage(id, suite);
      return std::nullopt;
    }
    ids.insert(id);
  }
  return ids;
}

std::optional<std::vector<const StepSpec*>> selectedSteps(const std::string& list, const Suite& suite, std::string& error) {
  std::optional<std::set<std::string>> only;
  if (!list.empty() && !(only = stepIds(list, suite, error))) return std::nullopt;
  std::vector<const StepSpec*> steps;
  for (const auto& spec : suite.steps)  // suite order: the report's order
    if (!only || only->count(spec.id)) steps.push_back(&spec);
  return steps;
}

StepResult decidedStep(const std::string& id, Status status, std::string reason, std::vector<Diagnostic> diagnostics) {
  StepResult r;
  r.id = id;
  r.status = status;
  r.reason = std::move(reason);
  r.diagnostics = std::move(diagnostics);
  return r;
}

std::optional<int> prepareOutputs(const CommonOptions& common) {
  const auto problems = checkOutputPaths({{"--json", common.jsonFile}, {"--junit", common.junitFile}, {"--html", common.htmlFile},
                                          {"--gradescope", common.gradescopeFile}, {"--codequality", common.codeQualityFile}});
  for (const auto& p : problems) std::cerr << "phongcheck: error: " << p << "\n";
  std::error_code ec;
  if (!common.artifactsDirectory.empty() && std::filesystem::exists(common.artifactsDirectory, ec) &&
      !std::filesystem::is_directory(common.artifactsDirectory, ec)) {
    std::cerr << "phongcheck: error: --artifacts " << common.artifactsDirectory << ": not a folder\n";
    return int(ExitCode::BadUsage);
  }
  if (!problems.empty()) return int(ExitCode::BadUsage);
  if (isStandardOutput(common.jsonFile) || isStandardOutput(common.junitFile) || isStandardOutput(common.htmlFile) ||
      isStandardOutput(common.gradescopeFile) || isStandardOutput(common.codeQualityFile))
    std::cout.rdbuf(std::cerr.rdbuf());
  for (const auto* file : {&common.jsonFile, &common.junitFile, &common.htmlFile, &common.gradescopeFile, &common.codeQualityFile}) {
    if (auto error = removeStaleOutput(*file); !error.empty()) {
      std::cerr << "phongcheck: error: " << error << "\n";
      return int(ExitCode::BadUsage);
    }
  }
  return std::nullopt;
}

TemporaryFolder::TemporaryFolder(const std::string& prefix) {
  std::error_code ec;
  std::filesystem::path base = std::filesystem::temp_directory_path(ec);
  if (ec) base = "/tmp";
  std::string pattern = (base / (prefix + "XXXXXX")).string();
  if (char* made = mkdtemp(pattern.data())) path_ = made;
  else error_ = pattern + ": " + std::strerror(errno);
}

TemporaryFolder::~TemporaryFolder() {
  std::error_code ec;
  if (!path_.empty()) std::filesystem::remove_all(path_, ec);
}

std::optional<CoursePoints> loadPointsOrReport(const std::string& file, const Suite& suite) {
  if (file.empty()) return CoursePoints{};
  auto loaded = loadCoursePoints(file, suite);
  for (const auto& d : loaded.errors) std::cerr << formatDiagnostic(d) << "\n";
  if (!loaded.errors.empty()) {
    std::cerr << "phongcheck: error: --points " << file << " cannot be used; nothing was checked\n";
    return std::nullopt;
  }
  return loaded.points;
}

PoolOptions poolOptions(const CommonOptions& common, std::size_t jobs) {
  PoolOptions o;
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  o.workers = std::max(1, std::min<int>(common.jobs > 0 ? common.jobs : cores, int(std::max<std::size_t>(jobs, 1))));
  o.timeoutSeconds = common.timeoutSeconds;
  o.diagnosisSeconds = common.diagnosisSeconds;
  o.memoryLimitMiB = common.memoryLimitMiB;
  return o;
}

bool hasSpareCore(const PoolOptions& pool) { return pool.workers < int(std::thread::hardware_concurrency()); }

CheckOptions optionsFor(const CommonOptions& common, const StepSpec& step, std::map<std::string, std::string> explicitBindings,
                        std::map<std::string, std::string> shared, std::map<std::string, std::vector<double>> constants) {
  CheckOptions options = checkOptionsFor(step, std::move(explicitBindings), std::move(shared), std::move(constants));
  options.strict = common.strict;
  options.artifactsDirectory = common.artifactsDirectory;
  return options;
}

PairCommand preparePairCommand(const CheckCommand& command) {
  PairCommand out;
  out.suite = loadSuiteOrReport(command.common.suiteFile);
  if (!out.suite) {
    out.exitCode = int(ExitCode::BadUsage);
    return out;
  }
  out.step = out.suite->find(command.step);
  if (!out.step) {
    out.exitCode = usageError(unknownStepMessage(command.step, *out.suite));
    return out;
  }
  out.assignments = parseAssignments(command.binds, command.sets);
  for (const auto& e : out.assignments.errors) std::cerr << "phongcheck: error: " << e << "\n";
  if (!out.assignments.errors.empty()) {
    out.exitCode = int(ExitCode::BadUsage);
    return out;
  }
  for (auto [arg, stage] : {std::pair{&command.vertexFile, &out.sources.vertex}, std::pair{&command.fragmentFile, &out.sources.fragment}}) {
    const auto ref = splitSourceRef(*arg);
    if (auto problem = notAShaderFile(ref.path); !problem.empty()) {
      out.exitCode = usageError(ref.path + ": " + problem);
      return out;
    }
    *stage = plainSourceRef(ref.path, ref.selector);
  }
  out.sources.webgl = command.webgl;
  for (const auto& limit : command.limits) {
    const auto equals = limit.find('=');
    const std::string key = limit.substr(0, equals);
    const std::string number = equals == std::string::npos ? "" : limit.substr(equals + 1);
    long long value = -1;  // not a whole number: setWebglLimit says what is
    if (!number.empty() && number.size() <= 9 && std::all_of(number.begin(), number.end(), [](char c) { return c >= '0' && c <= '9'; }))
      value = std::stoll(number);
    if (const std::string problem = setWebglLimit(out.sources.webgl.limits, key, value); !problem.empty()) {
      out.exitCode = usageError("--limit " + limit + ": " + problem);
      return out;
    }
  }
  return out;
}

}  // namespace phongcheck
