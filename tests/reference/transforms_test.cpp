#include "reference/transforms.h"

#include <gtest/gtest.h>

namespace {

TEST(Transforms, ViewPutsTheEyeAtTheOriginLookingDownMinusZ) {
  reference::Camera camera;
  camera.eyeWorld = {1, 2, 5};
  camera.targetWorld = {1, 2, 0};
  const glm::dmat4 eyeFromWorld = reference::eyeFromWorld(camera);
  const glm::dvec4 eye = eyeFromWorld * glm::dvec4(camera.eyeWorld, 1);
  const glm::dvec4 target = eyeFromWorld * glm::dvec4(camera.targetWorld, 1);
  EXPECT_NEAR(glm::length(glm::dvec3(eye)), 0.0, 1e-12);
  EXPECT_NEAR(target.z, -5.0, 1e-12);  // 5 units in front, on −z
}

TEST(Transforms, ModelIsTranslateRotateScaleAppliedRightToLeft) {
  // Scale x by 2, rotate 90° about z (x → y), translate by (0,0,3):
  // (1,0,0) → (2,0,0) → (0,2,0) → (0,2,3).
  reference::ModelPlacement placement;
  placement.scale = {2, 1, 1};
  placement.rotationAxis = {0, 0, 1};
  placement.rotationDegrees = 90;
  placement.translateWorld = {0, 0, 3};
  const glm::dvec4 p = reference::worldFromModel(placement) * glm::dvec4(1, 0, 0, 1);
  EXPECT_NEAR(p.x, 0.0, 1e-12);
  EXPECT_NEAR(p.y, 2.0, 1e-12);
  EXPECT_NEAR(p.z, 3.0, 1e-12);
}

TEST(Transforms, NormalMatrixKeepsNormalsPerpendicularUnderNonUniformScale) {
  // Under scale (4,1,1) the plane x + y = 1 has normal ∝ (1/4, 1, 0); the
  // inverse transpose maps the model normal (1,1,0) onto that direction.
  reference::Scene scene;
  scene.model.scale = {4, 1, 1};
  const auto t = reference::deriveTransforms(scene);
  const glm::dvec3 n = glm::normalize(t.normalWorldFromModel * glm::dvec3(1, 1, 0));
  const glm::dvec3 expected = glm::normalize(glm::dvec3(0.25, 1, 0));
  EXPECT_NEAR(glm::length(n - expected), 0.0, 1e-12);
}

}  // namespace
