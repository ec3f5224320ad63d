// Accepted variants of the lecture's model and the wrong models real course
// code shows, each a named change to a ShadingModel, with the condition under
// which it differs from the model it changes at all. The harness accepts a
// shader matching any combination of a step's variants, and names the wrong
// model a failing image looks like.
#pragma once

#include "reference/models.h"

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace reference {

// What a step's scenes contain, for deciding which changes can matter.
struct StepTraits {
  bool attenuated = false;  // some light has distance attenuation
  bool ambient = false;     // some scene has Ia·Ka ≠ 0
  bool emissive = false;
  bool severalLights = false;
  bool inverseSquare = false;  // some light attenuates by 1/d²
  bool openGlAttenuation = false;  // some light by min(1, 1/(c1 + c2·d + c3·d²))
  bool blinnAccepted = false;  // the step accepts Blinn-Phong highlights (a choice carried on from step 4)
};

struct ModelChange {
  std::string_view id;
  std::string_view lecture;  // what it means, in the lecture's terms
  bool (*appliesTo)(const ShadingModel&, const StepTraits&);
  void (*apply)(ShadingModel&);
  // The quantity it computes otherwise, as the probes name it ("R"): a
  // shader whose own value of it equals the lecture's does not make this
  // mistake, however well the image fits (another mistake can make the same
  // image). Empty: it changes no single probed quantity.
  std::string_view replaces = {};
};

[[nodiscard]] std::span<const ModelChange> acceptedVariants();
[[nodiscard]] std::span<const ModelChange> wrongModels();
[[nodiscard]] const ModelChange* findChange(std::string_view id);  // either list

// The correct model with every combination of the given variants (the
// correct model itself first), each with its name ("" for the model itself).
struct NamedModel {
  std::string name;
  ShadingModel model;
};
[[nodiscard]] std::vector<NamedModel> acceptedModels(const ShadingModel& correct, const std::vector<std::string>& variants);

}  // namespace reference
