// The `phongcheck` subcommands. Each returns the process exit code; only
// these and main() print or decide exit codes.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace phongcheck {

struct CommonOptions {
  std::string suiteFile;  // empty: the bundled ladder
  std::string jsonFile;   // empty: no JSON report
  bool strict = false;
};

struct CheckCommand {
  CommonOptions common;
  std::string step;
  std::string vertexFile;
  std::string fragmentFile;
  std::vector<std::string> binds;
  std::vector<std::string> sets;
};

struct RunCommand {
  CommonOptions common;
  std::string submission;
  std::string steps;  // comma-separated ids, empty: all
};

[[nodiscard]] int runCheck(const CheckCommand& command);
[[nodiscard]] int runRun(const RunCommand& command);
[[nodiscard]] int runSteps(const std::string& suiteFile, bool quantities);

}  // namespace phongcheck
