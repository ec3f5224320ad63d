// Every matrix a scene implies, named destination-from-source, computed once.
// The harness uploads these and the reference rasterises with them, so the
// two can never disagree about a transform.
#pragma once

#include "reference/scene.h"

namespace reference {

struct SceneTransforms {
  glm::dmat4 worldFromModel{1.0};
  glm::dmat4 eyeFromWorld{1.0};
  glm::dmat4 clipFromEye{1.0};
  glm::dmat4 eyeFromModel{1.0};
  glm::dmat4 clipFromWorld{1.0};
  glm::dmat4 clipFromModel{1.0};
  glm::dmat3 normalWorldFromModel{1.0};  // inverse transpose of worldFromModel
  glm::dmat3 normalEyeFromModel{1.0};    // inverse transpose of eyeFromModel
};

[[nodiscard]] glm::dmat4 worldFromModel(const ModelPlacement& placement);
[[nodiscard]] glm::dmat4 eyeFromWorld(const Camera& camera);
[[nodiscard]] glm::dmat4 clipFromEye(const Camera& camera, double aspect);
[[nodiscard]] SceneTransforms deriveTransforms(const Scene& scene);

}  // namespace reference
