// The names a manifest binds or sets that no checked program has: a typo
// there leaves the input it meant unbound (a light switch at 0) and gives
// nothing a value, and before this it was silent.
#pragma once

#include "harness/core/diagnostic.h"
#include "harness/pipeline/step_result.h"
#include "harness/submission/manifest.h"

#include <vector>

namespace phongcheck {

// Warnings at the names' lines. Ask only when `steps` are every step the
// manifest maps (a name may serve a step left out), and the answer is
// empty when some program did not validate (its inputs are not known).
[[nodiscard]] std::vector<Diagnostic> namesNoProgramHas(const Manifest& manifest, const std::vector<StepResult>& steps);

}  // namespace phongcheck
