// The exact answer, for studies of error against tessellation: the unit
// sphere itself, not a mesh. Each pixel centre's ray is intersected with the
// sphere in model space and lit per pixel with the true normal (the limit of
// every model, Gouraud included, as the tessellation grows). Coverage is
// exact; centres within the edge band of the outline are Uncertain.
#pragma once

#include "reference/reference_image.h"

namespace reference {

[[nodiscard]] ReferenceImage renderAnalyticSphere(const Scene& scene, const ShadingModel& model, double edgeBandPixels);

}  // namespace reference
