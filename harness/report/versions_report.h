// `phongcheck versions`: the ladder run on each saved version of a project
// (ver027/, ver028BAD/, …), as the lecture keeps them. Per step, the status
// in every version, the latest break (the last version that passed and the
// first after it that did not) and the lines of the step's shaders that
// changed between those two: "4-phong-specular broke in ver028BAD".
#pragma once

#include "harness/core/text_diff.h"
#include "harness/pipeline/step_result.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace phongcheck {

struct VersionRun {
  std::string name;  // the folder's name, as the table heads it
  RunResult run;     // its steps carry their checked sources (for the diff)
};

struct StageChange {
  std::string stage;
  UnifiedDiff diff;
};

struct StepHistory {
  std::string id;
  std::vector<std::optional<Status>> statuses;  // per version; none: that version maps no shaders to it
  // The latest break: a pass, then (skipping versions that do not map the
  // step) one that did not pass. None when the step never broke.
  std::optional<std::size_t> lastPass, firstFail;
  std::optional<std::size_t> fixedIn;  // the first version after the break that passes again
  std::vector<StageChange> changes;    // the stages whose lines differ between the two
  bool sourcesKnown = false;           // both versions' shader lines came back (else no diff is claimed)
};

struct VersionHistory {
  std::vector<std::string> versions;
  std::vector<StepHistory> steps;  // in the ladder's order
  std::size_t programsChecked = 0, programsReused = 0;
};

[[nodiscard]] VersionHistory historyOf(const std::vector<VersionRun>& versions);

void printVersions(std::ostream& out, const VersionHistory& history, const std::vector<VersionRun>& versions);
[[nodiscard]] nlohmann::ordered_json versionsJson(const VersionHistory& history, const std::vector<VersionRun>& versions);
[[nodiscard]] std::string versionsHtml(const VersionHistory& history, const std::vector<VersionRun>& versions);

}  // namespace phongcheck
