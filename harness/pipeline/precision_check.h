// The precision check: does the shader hold up where `mediump` really is
// fp16, as on phones? It renders one scene twice in a renderer WITHOUT the
// fp32 override (llvmpipe honours mediump as fp16 when the CPU has F16C):
// as written, and with `mediump` and `lowp` redefined as `highp`. Both run
// in the same renderer, so llvmpipe's own fp16 branch artefact (DESIGN.md)
// is in both and cancels; what remains is what the declared precision costs.
#pragma once

#include "harness/pipeline/check_step.h"

#include <optional>
#include <string>

namespace phongcheck {

struct PrecisionDrift {
  std::string scene;
  int driftingPixels = 0;  // canvas values further apart than the canvas tolerance
  double maxDrift = 0.0;   // largest canvas channel difference
  int x = -1, y = -1;      // where it is largest (image coordinates)
  std::string error;       // the check could not run (the shaders do not compile, …)
};

// The mediump text with `mediump`/`lowp` redefined as `highp` just after
// its #version line (a validated program always has one).
[[nodiscard]] std::string withHighPrecision(const std::string& programText);

// `renderer` must have been made with forceFp32 = false.
[[nodiscard]] PrecisionDrift checkPrecision(const StepSpec& step, const SceneSpec& scene, const ShaderPair& shaders,
                                            const CheckOptions& options, Validator& validator, Renderer& renderer);

}  // namespace phongcheck
