// Parsing the values of --bind NAME=QUANTITY and --set NAME=VALUE[,VALUE…].
// A bad value is a usage error (exit 2) with a message saying what to type.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace phongcheck {

struct ParsedAssignments {
  std::map<std::string, std::string> bindings;
  std::map<std::string, std::vector<double>> constants;
  std::vector<std::string> errors;
};

[[nodiscard]] ParsedAssignments parseAssignments(const std::vector<std::string>& binds, const std::vector<std::string>& sets);

}  // namespace phongcheck
