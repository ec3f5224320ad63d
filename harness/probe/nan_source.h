// NaN at its source. The output can hide a NaN (llvmpipe: max(NaN, 0) = 0)
// or show it far from its cause, so the operations that make one — the
// arguments of normalize, pow, sqrt, inversesqrt, log and of a division —
// are instrumented one at a time, in source order, with the condition that
// makes them NaN or Inf; the first that holds at some covered pixel is named
// with its line and a pixel.
#pragma once

#include "harness/bind/binding_plan.h"
#include "harness/render/renderer.h"
#include "harness/suite/suite.h"
#include "harness/validate/validator.h"
#include "reference/mesh.h"

#include <optional>
#include <string>

namespace phongcheck {

struct NanSource {
  std::string file;
  int line = 0;
  std::string operation;  // "normalize(lightDirection + eyeDirection)"
  std::string why;        // "its argument has zero length"
  int x = 0, y = 0;       // a pixel where it happens (image coordinates)
  int pixels = 0;
};

// Leaves another program current in `renderer`: recompile before drawing on.
[[nodiscard]] std::optional<NanSource> findNanSource(const SceneSpec& scene, const ShaderPair& shaders,
                                                     const BindingPlan& plan, const reference::Mesh& mesh,
                                                     Validator& validator, Renderer& renderer);

}  // namespace phongcheck
