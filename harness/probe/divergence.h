// The first quantity that diverges. For a failing scene, each variable
// main() declares (`vec3 normal = …;`) — in the fragment shader for a
// per-pixel step, in the vertex shader for a per-vertex one — is probed just
// after its line at a failing pixel and set beside the reference's
// quantities there (N, L, V, R, H, light − P, N·L, d, Att, each term, in eye
// and world space; per vertex, evaluated at the vertices and interpolated,
// as the probe's varying is). The first variable that equals none of them
// is where the student's computation leaves the lecture's; those before it
// are named with what they equal.
#pragma once

#include "harness/bind/binding_plan.h"
#include "harness/pipeline/step_result.h"
#include "harness/render/renderer.h"
#include "harness/suite/suite.h"
#include "harness/validate/validator.h"
#include "reference/mesh.h"

#include <optional>
#include <string>
#include <vector>

namespace phongcheck {

// Leaves another program current in `renderer`: recompile before drawing on.
// `scene` as the reference saw it (values as delivered).
[[nodiscard]] std::optional<Divergence> findDivergence(const SceneSpec& spec, const reference::Scene& scene, const StepSpec& step,
                                                       const ShaderPair& shaders, const BindingPlan& plan, const reference::Mesh& mesh,
                                                       int x, int y, Validator& validator, Renderer& renderer);

}  // namespace phongcheck
