// What `init` and `grade` (for a submission without a manifest) run in a
// worker: discovery, the drawing that verifies each program's step, and the
// starting manifest, sent back as an InitAnswer.
#pragma once

#include "harness/suite/suite.h"
#include "harness/worker/worker_pool.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace phongcheck {

struct InitAnswer {
  int programs = 0;  // vertex and fragment pairs that link
  int stages = 0;    // shader stages found
  int verified = 0;  // steps mapped to a program that was drawn and passed
  int guessed = 0;   // steps mapped from what the code reads
  std::string listing;   // what was found, as init prints it
  std::string manifest;  // the manifest's text; empty: none
  std::string warning;   // when nothing could draw: every step a guess
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(InitAnswer, programs, stages, verified, guessed, listing, manifest, warning)

// `target` the folder or file to read; `folder` where the manifest will sit
// (its paths are relative to it).
[[nodiscard]] JobResult discoverInWorker(const std::filesystem::path& target, const std::filesystem::path& folder, const Suite& suite,
                                         const FaultInjection& fault);

}  // namespace phongcheck
