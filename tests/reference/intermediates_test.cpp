// The reference's quantities at a pixel: the known wrong forms (normalize(L − V),
// reflect(L, N)) come in a list of their own, so no reader of `values` can
// take one for a right quantity; at the vertices as at the pixel.
#include "reference/intermediates.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace {

reference::Scene litFront(int size) {
  reference::Scene scene;
  scene.width = scene.height = size;
  scene.camera.eyeWorld = {0, 0, 3};
  scene.camera.nearPlane = 0.5;
  reference::Light light;
  light.positionWorld = {2, 2, 3};
  light.diffuse = light.specular = glm::dvec3(1.0);
  scene.lights = {light};
  scene.material.diffuse = scene.material.specular = glm::dvec3(0.5);
  scene.material.shininess = 10.0;
  return scene;
}

reference::ShadingModel blinn() {
  reference::ShadingModel model;
  model.kind = reference::ModelKind::Lighting;
  model.evaluation = reference::Evaluation::PerPixel;
  model.lighting.specular = reference::Specular::BlinnPhong;
  return model;
}

bool named(const std::vector<reference::NamedValue>& list, const std::string& name) {
  return std::any_of(list.begin(), list.end(), [&](const reference::NamedValue& v) { return v.name == name; });
}

TEST(Intermediates, KnownWrongFormsAreListedApartFromTheQuantities) {
  const auto scene = litFront(64);
  const auto mesh = reference::makeUvSphere(16, 8);
  for (const bool atVertices : {false, true}) {
    const auto at = reference::intermediatesAt(scene, mesh, blinn(), 32, 30, 0.5, atVertices);
    ASSERT_TRUE(at.covered) << at.error;
    EXPECT_TRUE(named(at.values, "H"));
    EXPECT_FALSE(named(at.values, "normalize(L − V)"));
    EXPECT_FALSE(named(at.values, "reflect(L, N)"));
    for (const auto& v : at.values) EXPECT_TRUE(v.mistake.empty()) << v.name;
    ASSERT_TRUE(named(at.wrongForms, "normalize(L − V)"));
    EXPECT_TRUE(named(at.wrongForms, "reflect(L, N)"));
    for (const auto& v : at.wrongForms) EXPECT_FALSE(v.mistake.empty()) << v.name;
  }
}

}  // namespace
