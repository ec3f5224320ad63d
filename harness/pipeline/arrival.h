// The lecture's "do your values actually arrive?", automated for a failing
// scene: each bound light or material input the scene uses is nudged; if
// the reference changes but the student's image does not, the input never
// reaches the colour, and is named before anything else.
#pragma once

#include "harness/bind/binding_plan.h"
#include "harness/core/float_image.h"
#include "harness/diagnose/finding.h"
#include "harness/render/renderer.h"
#include "harness/suite/suite.h"
#include "reference/mesh.h"
#include "reference/reference_image.h"

#include <set>
#include <string>
#include <vector>

namespace phongcheck {

// `expected` is the scene's reference as checkScene computed it (as
// delivered), with `model`: the accepted variant closest to the image, so an
// input counts only where that model says it shows. Findings of kind
// does-not-arrive, for the scene named `spec.name`. `arrived` gets the
// inputs that were tested and did change the image: evidence against a
// claim another scene makes about them.
[[nodiscard]] std::vector<Finding> inputsThatDoNotArrive(const SceneSpec& spec, const reference::ShadingModel& model,
                                                         const BindingPlan& plan, const reference::Mesh& mesh,
                                                         const reference::ReferenceImage& expected, const FloatImage& drawn,
                                                         Renderer& renderer, std::vector<std::string>* arrived = nullptr);

// The lecture's light and material colours no input of the shaders carries
// in any form ("Ka", "Is[0]": Ka alone, in Ia·Ka or as the vertex colour):
// no code can read them, so no reading of the image may use them.
[[nodiscard]] std::set<std::string> coefficientsNotCarried(const BindingPlan& plan, int lights);

}  // namespace phongcheck
