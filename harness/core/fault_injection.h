// A fault the tests ask for (`--fault-inject KIND:STEP`, a hidden option):
// crash, abort, oom or hang makes the worker that starts step STEP fail that
// way, to prove the parent's handling of each (worker/worker_pool.h); STEP
// written diagnosis:STEP makes it fail once the step's verdict is sent, in
// its diagnosis; upload
// corrupts what the harness sends at that step (CheckOptions::corruptUploads).
// Empty: none.
#pragma once

#include <optional>
#include <string>

namespace phongcheck {

struct FaultInjection {
  std::string kind, stepId;
  [[nodiscard]] bool at(const std::string& k, const std::string& step) const { return kind == k && stepId == step; }
};

// "KIND:STEP" read, or nothing when it is not one.
[[nodiscard]] inline std::optional<FaultInjection> parseFaultInjection(const std::string& spec) {
  const std::size_t colon = spec.find(':');
  if (colon == std::string::npos || colon + 1 == spec.size()) return std::nullopt;
  FaultInjection fault{spec.substr(0, colon), spec.substr(colon + 1)};
  for (const char* kind : {"crash", "abort", "oom", "hang", "upload"})
    if (fault.kind == kind) return fault;
  return std::nullopt;
}

}  // namespace phongcheck
