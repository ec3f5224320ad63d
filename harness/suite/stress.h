// The stress catalogue (shaders/stress.toml): extreme scenes, each run with
// a step of the ladder and stating what it exercises and what the bundled
// shaders are expected to do there. Scenes start from the ladder's
// [defaults]; a step's scenes are replaced by its stress scenes, so the
// ordinary check runs them.
#pragma once

#include "harness/core/status.h"
#include "harness/suite/suite.h"

#include <filesystem>
#include <vector>

namespace phongcheck {

struct StressStep {
  StepSpec step;                // the ladder's step with its stress scenes
  std::vector<Status> expected; // per scene: what the bundled shaders do (pass unless stated)
};

struct StressCatalogue {
  std::filesystem::path file;
  std::vector<StressStep> steps;  // in the order the catalogue first names each step
};

struct StressCatalogueOrError {
  StressCatalogue catalogue;
  std::vector<Diagnostic> errors;
};

[[nodiscard]] StressCatalogueOrError loadStressCatalogue(const std::filesystem::path& file, const Suite& suite);

// Beside the suite file: stress.toml.
[[nodiscard]] std::filesystem::path defaultStressPath(const Suite& suite);

}  // namespace phongcheck
