// One probe drawn: the shaders instrumented at `site` (instrument.h),
// validated, compiled and drawn. Nothing when any of that fails — the
// expression does not fit there, or Mesa refused it — so the caller makes
// no claim. Leaves the instrumented program current in `renderer`.
#pragma once

#include "harness/probe/instrument.h"
#include "harness/render/renderer.h"
#include "harness/validate/validator.h"

#include <optional>
#include <string>

namespace phongcheck {

[[nodiscard]] std::optional<FloatImage> drawProbed(const ShaderPair& shaders, const ProbeSite& site, const std::string& glslType,
                                                   const DrawRequest& request, Validator& validator, Renderer& renderer);

// The control before a claim: whether a constant probed at `site` (its
// expression ignored) comes back at pixel (x, y). Not where the fragment
// shader discards that pixel, or main returns before the site: no probe
// there shows what the shader computed, so nothing may be claimed from one.
[[nodiscard]] bool probeReaches(const ShaderPair& shaders, ProbeSite site, const DrawRequest& request, int x, int y,
                                Validator& validator, Renderer& renderer);

}  // namespace phongcheck
