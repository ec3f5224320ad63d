#include "reference/transforms.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/matrix_inverse.hpp>

namespace reference {

glm::dmat4 worldFromModel(const ModelPlacement& placement) {
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), placement.translateWorld);
  if (placement.rotationDegrees != 0.0) {
    m = glm::rotate(m, glm::radians(placement.rotationDegrees), glm::normalize(placement.rotationAxis));
  }
  return glm::scale(m, placement.scale);
}

glm::dmat4 eyeFromWorld(const Camera& camera) {
  return glm::lookAt(camera.eyeWorld, camera.targetWorld, camera.upWorld);
}

glm::dmat4 clipFromEye(const Camera& camera, double aspect) {
  return glm::perspective(glm::radians(camera.fovyDegrees), aspect, camera.nearPlane, camera.farPlane);
}

SceneTransforms deriveTransforms(const Scene& scene) {
  SceneTransforms t;
  t.worldFromModel = worldFromModel(scene.model);
  t.eyeFromWorld = eyeFromWorld(scene.camera);
  t.clipFromEye = clipFromEye(scene.camera, double(scene.width) / double(scene.height));
  t.eyeFromModel = t.eyeFromWorld * t.worldFromModel;
  t.clipFromWorld = t.clipFromEye * t.eyeFromWorld;
  t.clipFromModel = t.clipFromEye * t.eyeFromModel;
  t.normalWorldFromModel = glm::inverseTranspose(glm::dmat3(t.worldFromModel));
  t.normalEyeFromModel = glm::inverseTranspose(glm::dmat3(t.eyeFromModel));
  return t;
}

}  // namespace reference
