// The reference prefetch gives each scene the image computing it in place
// gives, in whatever order the scenes are taken, and takes what the
// worker's cache holds instead of computing it again.
#include "harness/pipeline/reference_prefetch.h"

#include "harness/pipeline/reference_cache.h"

#include <gtest/gtest.h>

namespace phongcheck {
namespace {

StepSpec specularStep() {
  auto loaded = loadSuite(PHONGCHECK_SHADERS_DIR "/ladder.toml");
  EXPECT_TRUE(loaded.errors.empty());
  const StepSpec* step = loaded.suite.find("4-phong-specular");
  if (!step) ADD_FAILURE() << "no 4-phong-specular in the bundled ladder";
  return step ? *step : StepSpec{};
}

std::vector<WantedReference> everyScene(const StepSpec& step) {
  std::vector<WantedReference> wanted;
  for (const auto& scene : step.scenes) wanted.push_back({&scene, scene.scene, step.model});
  return wanted;
}

class ReferencePrefetchAheadOrNot : public testing::TestWithParam<bool> {};

TEST_P(ReferencePrefetchAheadOrNot, EachSceneGetsTheImageComputedInPlaceWhicheverIsTakenFirst) {
  const StepSpec step = specularStep();
  ASSERT_GE(step.scenes.size(), 2u);
  ReferencePrefetch prefetch(everyScene(step), nullptr, GetParam());
  for (std::size_t i = step.scenes.size(); i-- > 0;) {  // the last first: it waits for the thread to get there
    const SceneSpec& scene = step.scenes[i];
    const auto inPlace = reference::renderReference(scene.scene, meshFor(scene), step.model, scene.edgeBandPixels);
    const auto taken = prefetch.take(i);
    ASSERT_TRUE(taken);
    ASSERT_TRUE(taken->ok()) << taken->error;
    EXPECT_EQ(taken->colour, inPlace.colour) << scene.name;
    EXPECT_EQ(taken->spread, inPlace.spread) << scene.name;
  }
  EXPECT_EQ(prefetch.take(step.scenes.size()), nullptr);
}
INSTANTIATE_TEST_SUITE_P(ReferencePrefetch, ReferencePrefetchAheadOrNot, testing::Bool(),
                         [](const auto& info) { return info.param ? "OnAThread" : "InPlace"; });

TEST(ReferencePrefetch, WhatTheCacheHoldsIsTakenFromIt) {
  const StepSpec step = specularStep();
  const SceneSpec& first = step.scenes.front();
  ReferenceCache cache;
  const auto kept = cache.imageFor(first, first.scene, meshFor(first), step.model);
  ReferencePrefetch prefetch(everyScene(step), &cache, true);
  EXPECT_EQ(prefetch.take(0), kept);  // the same image, not one computed again
  ASSERT_TRUE(prefetch.take(1));
  EXPECT_NE(prefetch.take(1), kept);
}

}  // namespace
}  // namespace phongcheck
