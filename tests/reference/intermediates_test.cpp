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

const reference::NamedValue* find(const std::vector<reference::NamedValue>& list, const std::string& name) {
  const auto it = std::find_if(list.begin(), list.end(), [&](const reference::NamedValue& v) { return v.name == name; });
  return it == list.end() ? nullptr : &*it;
}

// A light's parts before its attenuation are quantities only where it
// attenuates, and times Att they are the attenuated parts.
TEST(Intermediates, TheTermsBeforeAttenuationAreThereOnlyWhereTheLightAttenuates) {
  auto scene = litFront(64);
  const auto mesh = reference::makeUvSphere(16, 8);
  const auto plain = reference::intermediatesAt(scene, mesh, blinn(), 32, 30, 0.5, false);
  ASSERT_TRUE(plain.covered) << plain.error;
  EXPECT_FALSE(named(plain.values, "diffuse before Att"));

  scene.lights[0].attenuation = reference::Attenuation::InverseDistance;
  const auto at = reference::intermediatesAt(scene, mesh, blinn(), 32, 30, 0.5, false);
  ASSERT_TRUE(at.covered) << at.error;
  const auto *att = find(at.values, "Att"), *diffuse = find(at.values, "diffuse"), *before = find(at.values, "diffuse before Att");
  const auto *specular = find(at.values, "specular"), *specularBefore = find(at.values, "specular before Att");
  ASSERT_TRUE(att && diffuse && before && specular && specularBefore);
  ASSERT_LT(att->value[0], 0.9);  // the light is far enough to dim the point
  for (std::size_t c = 0; c < 3; ++c) {
    EXPECT_NEAR(before->value[c] * att->value[0], diffuse->value[c], 1e-12);
    EXPECT_NEAR(specularBefore->value[c] * att->value[0], specular->value[c], 1e-12);
  }
  EXPECT_GT(before->value[0], diffuse->value[0]);
}

}  // namespace
