// The class files `grade` and `merge` write (grade/class_grade.h): class.csv
// (a row per submission, each step's status and points, the total),
// class.json (the same, with the best findings: what `merge` reads back) and
// class.html (pass rate and most frequent causes per step, a submission ×
// step grid linking to each report). None holds a timing, so two shards
// merged give the same bytes as one run.
#pragma once

#include "harness/grade/class_grade.h"

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>

namespace phongcheck {

// One cause of steps not passing, counted over the class.
struct ClassCause {
  std::string text;          // a finding's claim (its first occurrence), or a status and reason
  std::size_t count = 0;     // submissions whose step shows it
  std::size_t proven = 0;    // of those, where a render proved it
  std::vector<std::size_t> submissions;  // which (indices), in order
};

struct ClassStepSummary {
  std::string id;
  std::size_t passed = 0, notPassed = 0;
  std::vector<ClassCause> causes;  // most frequent first; ties in order of first occurrence
};

[[nodiscard]] std::vector<ClassStepSummary> summariseClass(const ClassGrade& grade);

// Where a submission's reports sit under the output folder ("submissions/NAME").
[[nodiscard]] std::string submissionFolder(const std::string& name);

[[nodiscard]] std::string classCsv(const ClassGrade& grade);
[[nodiscard]] nlohmann::ordered_json classJson(const ClassGrade& grade);
// Throws nlohmann::json::exception when `j` is not what classJson writes.
[[nodiscard]] ClassGrade classFromJson(const nlohmann::json& j);
[[nodiscard]] std::string classHtml(const ClassGrade& grade);
// For the terminal: per step the share that did not pass and its most frequent cause.
void printClassSummary(std::ostream& out, const ClassGrade& grade);

}  // namespace phongcheck
