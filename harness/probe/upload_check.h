// The harness checks itself: does every uniform arrive as it was sent? One
// probe per stage compares, in the shader, each float- or int-based uniform
// the stage declares with the value delivered (as literals); where that
// fails at the pixel, each uniform is probed alone to name it. A uniform
// that does not arrive is the harness's fault, never the student's.
#pragma once

#include "harness/bind/binding_plan.h"
#include "harness/render/renderer.h"
#include "harness/suite/suite.h"
#include "harness/validate/validator.h"
#include "reference/mesh.h"

#include <string>
#include <vector>

namespace phongcheck {

// Sentences, one per stage whose uniforms did not all arrive (naming them); leaves another program
// current in `renderer`. (x, y) should be a covered pixel. `corruptUploads`
// (--fault-inject upload:STEP) corrupts what is sent, to show the check can fail.
[[nodiscard]] std::vector<std::string> uploadsThatDidNotArrive(bool corruptUploads, const SceneSpec& spec,
                                                               const ShaderPair& shaders, const BindingPlan& plan,
                                                               const reference::Mesh& mesh, int x, int y, Validator& validator,
                                                               Renderer& renderer);

}  // namespace phongcheck
