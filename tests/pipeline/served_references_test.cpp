// What `serve` computes before forking its commands: the lecture model's
// image of every scene of the bundled ladder, none pushed out by the
// cache's limit, each the image a worker would compute itself.
#include "harness/pipeline/served_references.h"

#include <gtest/gtest.h>

namespace phongcheck {
namespace {

TEST(ServedReferences, EveryBundledSceneIsMadeAsAWorkerWouldMakeIt) {
  EXPECT_EQ(servedReferences(), nullptr);  // a process serve did not fork has none
  const auto loaded = loadSuite(PHONGCHECK_SHADERS_DIR "/ladder.toml");
  ASSERT_TRUE(loaded.errors.empty());
  computeServedReferences(loaded.suite, 2);
  const ReferenceCache* served = servedReferences();
  ASSERT_NE(served, nullptr);
  std::size_t scenes = 0;
  for (const StepSpec& step : loaded.suite.steps) {
    for (const SceneSpec& scene : step.scenes) {
      ++scenes;
      const auto image = served->find(scene, scene.scene, step.model);
      ASSERT_TRUE(image) << step.id << " / " << scene.name;
      EXPECT_TRUE(image->ok()) << image->error;
    }
  }
  EXPECT_GE(scenes, 30u);

  // One scene in full: the same image as computing it here.
  const StepSpec& step = *loaded.suite.find("4-phong-specular");
  const SceneSpec& scene = step.scenes.back();
  const auto here = reference::renderReference(scene.scene, meshFor(scene), step.model, scene.edgeBandPixels);
  const auto image = served->find(scene, scene.scene, step.model);
  EXPECT_EQ(image->colour, here.colour);
  EXPECT_EQ(image->spread, here.spread);
  // Another model is not the lecture's image.
  reference::ShadingModel other = step.model;
  other.renormalisePerPixel = !other.renormalisePerPixel;
  EXPECT_EQ(served->find(scene, scene.scene, other), nullptr);
}

}  // namespace
}  // namespace phongcheck
