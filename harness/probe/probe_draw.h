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

}  // namespace phongcheck
