// What decides a planned step's result, as one string: two steps with the
// same key give the same result, whichever submission or version folder
// they sit in. `versions` reuses results by it within a run; `grade`
// within a run and, through its digest, across runs (grade/result_cache.h).
#pragma once

#include "harness/cli/step_plan.h"

#include <filesystem>
#include <map>
#include <string>

namespace phongcheck {

// Source bytes for the key only (nothing is parsed in the parent), each file
// read once however many steps it serves. A file too large or unreadable
// gets a key of its own, so it is never shared.
class SourceBytes {
 public:
  const std::string& of(const SourceRef& ref);

 private:
  std::map<std::filesystem::path, std::string> bytes_;
};

// The step, both sources' bytes, selectors and names as the messages show
// them (a diagnostic names its file), the defines, bindings, constants and
// the precision: everything but the folder the files sit in.
[[nodiscard]] std::string programKey(const PlannedStep& p, SourceBytes& bytes);

}  // namespace phongcheck
