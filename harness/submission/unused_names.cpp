#include "harness/submission/unused_names.h"

#include "harness/bind/quantity.h"

#include <set>
#include <string>

namespace phongcheck {

std::vector<Diagnostic> namesNoProgramHas(const Manifest& manifest, const std::vector<StepResult>& steps) {
  std::set<std::string> declared;
  std::vector<Diagnostic> out;
  for (const auto& step : steps) {
    // A program that did not validate may have the name: then nothing is known, and nothing is said.
    if (step.inputsDeclared.empty()) return out;
    declared.insert(step.inputsDeclared.begin(), step.inputsDeclared.end());
  }
  const std::vector<std::string> candidates(declared.begin(), declared.end());
  for (const auto& [name, line] : manifest.inputNameLines) {
    if (declared.count(name)) continue;
    const auto guesses = closestNames(name, candidates, 1);
    out.push_back({manifest.file.string(), line, 0, Severity::Warning,
                   name + " is bound or set here, but no checked program has an active input of that name (misspelt, or declared and "
                          "never used?), so it gives nothing a value" +
                       (guesses.empty() ? std::string() : "; did you mean '" + guesses.front() + "'?"),
                   "phongcheck"});
  }
  return out;
}

}  // namespace phongcheck
