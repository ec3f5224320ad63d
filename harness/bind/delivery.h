// The values each bound input receives in one scene, laid out for its
// declared type exactly as WebGL would deliver them, plus the scene as the
// reference must see it (the value actually delivered: an int shininess is
// truncated).
#pragma once

#include "harness/bind/binding_plan.h"
#include "harness/core/program_inputs.h"
#include "reference/mesh.h"
#include "reference/scene.h"
#include "reference/transforms.h"

#include <string>
#include <vector>

namespace phongcheck {

using Delivery = ProgramInputs;

[[nodiscard]] Delivery deliver(const BindingPlan& plan, const reference::Scene& scene, const reference::Mesh& mesh);
[[nodiscard]] reference::Scene sceneAsDelivered(const BindingPlan& plan, reference::Scene scene);
// Why the shader's inputs cannot carry this scene (a float light intensity
// and a coloured light), or empty.
[[nodiscard]] std::string undeliverable(const BindingPlan& plan, const reference::Scene& scene);

}  // namespace phongcheck
