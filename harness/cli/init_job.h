// What `init` and `grade` (for a submission without a manifest) run in a
// worker: discovery, the drawing that verifies each program's step, and the
// starting manifest. The result's `answer` holds programs, stages, listing,
// verified, guessed, manifest (its text) and a warning when nothing drew.
#pragma once

#include "harness/suite/suite.h"
#include "harness/worker/worker_pool.h"

#include <filesystem>

namespace phongcheck {

// `target` the folder or file to read; `folder` where the manifest will sit
// (its paths are relative to it).
[[nodiscard]] JobResult discoverInWorker(const std::filesystem::path& target, const std::filesystem::path& folder, const Suite& suite,
                                         const FaultInjection& fault);

}  // namespace phongcheck
