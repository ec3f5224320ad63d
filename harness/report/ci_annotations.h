// What CI systems show beside the code: GitHub Actions' workflow-command
// annotations (::error file=…,line=…::…) and job summary (a Markdown table
// of steps, appended to $GITHUB_STEP_SUMMARY), and GitLab's code-quality
// report (a JSON array of issues with a path, a line and a fingerprint),
// which merge requests show. Made from one list of located claims: every
// diagnostic, and every finding of a step that did not pass, that names a
// file and line; and a step that did not pass with nothing located, said
// once without a file.
#pragma once

#include "harness/pipeline/step_result.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace phongcheck {

struct LocatedClaim {
  enum class Level { Error, Warning, Notice };
  Level level = Level::Error;
  std::string file;  // relative to where CI runs; empty: the step as a whole
  int line = 0, column = 0;
  std::string title;    // "phongcheck 3-specular"
  std::string message;  // one line
};

// `root` is put before each file the reports name (the submission's folder
// relative to where the command runs; empty when they are relative to it already).
[[nodiscard]] std::vector<LocatedClaim> locatedClaims(const RunResult& run, const std::string& root);

// One workflow command per claim, each on one line whatever the claim holds.
[[nodiscard]] std::string githubAnnotations(const std::vector<LocatedClaim>& claims);
[[nodiscard]] std::string githubStepSummary(const RunResult& run);
// A claim about a whole step is put at line 1 of `wholeStepPath` (the manifest), where GitLab can show it.
[[nodiscard]] nlohmann::ordered_json toCodeQuality(const std::vector<LocatedClaim>& claims, const std::string& wholeStepPath);

}  // namespace phongcheck
