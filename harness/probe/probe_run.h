// Runs a probe: finds the expression's stage and type (fragment shader
// first, then vertex), instruments the shaders, renders one scene of the
// step and reads the value back at a pixel. Runs where GL may run (a worker).
#pragma once

#include "harness/pipeline/check_step.h"
#include "harness/probe/instrument.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace phongcheck {

struct ProbeRequest {
  std::string expression;
  std::optional<int> afterLine;
  std::optional<Stage> stage;  // empty: fragment, else vertex
  std::string scene;           // empty: the step's first
  std::optional<std::pair<int, int>> pixel;  // empty: the image centre
  std::optional<std::array<int, 4>> region;  // x, y, width, height: every pixel of it
  bool all = false;                          // the whole image
};

struct ProbeOutcome {
  StepResult step;  // invalid / error with diagnostics when it could not probe
  std::string stage, type, scene;
  int x = 0, y = 0;
  std::vector<double> value;  // NaN kept
  // With a region (or all): its place and `components` floats per pixel, row by row.
  std::array<int, 4> region{0, 0, 0, 0};
  int components = 1;
  std::vector<float> regionValues;
};

[[nodiscard]] ProbeOutcome runProbe(const StepSpec& step, const ShaderPair& shaders, const CheckOptions& options,
                                    const ProbeRequest& request, Validator& validator, Renderer& renderer);

}  // namespace phongcheck
