// Scenes that cannot be passed by accident, proven on the reference alone:
// for every step of the bundled ladder and every wrong model of the
// catalogue that applies to it, some scene of the step makes the wrong
// model's image exceed the tolerance on at least kMinimumPixels pixels
// against every accepted variant of the step. A mistake no scene of a step
// can show is listed in that step's `caught_later`, and the named later step
// must then show it.
#include "harness/compare/compare.h"
#include "harness/suite/suite.h"
#include "reference/catalogue.h"
#include "reference/reference_image.h"

#include <gtest/gtest.h>

namespace {

using namespace phongcheck;

constexpr int kMinimumPixels = 50;

const Suite& ladder() {
  static const Suite suite = [] {
    auto loaded = loadSuite(PHONGCHECK_SHADERS_DIR "/ladder.toml");
    EXPECT_TRUE(loaded.errors.empty());
    return loaded.suite;
  }();
  return suite;
}

// The fewest pixels by which the wrong model's image differs from any
// accepted model's, in the scene where that is largest.
struct Separation {
  int pixels = 0;
  std::string scene;
};

Separation separation(const StepSpec& step, const reference::ShadingModel& wrong) {
  Separation best;
  for (const auto& scene : step.scenes) {
    const auto mesh = reference::makeUvSphere(scene.slices, scene.stacks);
    const auto wrongImage = imageOf(reference::renderReference(scene.scene, mesh, wrong, scene.edgeBandPixels));
    int fewest = INT32_MAX;
    for (const auto& accepted : reference::acceptedModels(step.model, step.variants)) {
      const auto ref = reference::renderReference(scene.scene, mesh, accepted.model, scene.edgeBandPixels);
      fewest = std::min(fewest, compareImages(wrongImage, ref, scene.compare).failingPixels);
    }
    if (fewest > best.pixels) best = {fewest, scene.name};
  }
  return best;
}

struct Pair {
  std::string step;
  std::string wrong;
};

std::vector<Pair> applicablePairs() {
  std::vector<Pair> pairs;
  for (const auto& step : ladder().steps)
    for (const auto& change : reference::wrongModels())
      if (change.appliesTo(step.model, step.traits())) pairs.push_back({step.id, std::string(change.id)});
  return pairs;
}

void PrintTo(const Pair& p, std::ostream* os) { *os << p.step << " / " << p.wrong; }

class Discriminability : public ::testing::TestWithParam<Pair> {};

TEST_P(Discriminability, SomeSceneShowsTheWrongModel) {
  const auto& [stepId, wrongId] = GetParam();
  const StepSpec& step = *ladder().find(stepId);
  reference::ShadingModel wrong = step.model;
  reference::findChange(wrongId)->apply(wrong);
  const Separation here = separation(step, wrong);
  if (here.pixels >= kMinimumPixels) return;
  // Not visible in this step: it must be named as caught by a later step.
  const auto later = step.caughtLater.find(wrongId);
  ASSERT_NE(later, step.caughtLater.end())
      << wrongId << " differs by at most " << here.pixels << " pixels in any scene of " << stepId
      << "; strengthen a scene or list it in caught_later";
  const StepSpec* laterStep = ladder().find(later->second);
  ASSERT_NE(laterStep, nullptr) << later->second;
  reference::ShadingModel laterWrong = laterStep->model;
  reference::findChange(wrongId)->apply(laterWrong);
  EXPECT_GE(separation(*laterStep, laterWrong).pixels, kMinimumPixels) << wrongId << " is not caught by " << later->second;
}

INSTANTIATE_TEST_SUITE_P(Ladder, Discriminability, ::testing::ValuesIn(applicablePairs()), [](const auto& info) {
  std::string n = info.param.step + "__" + info.param.wrong;
  for (char& c : n) if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
});

TEST(Discriminability, EveryStepHasAtLeastThreeScenes) {
  for (const auto& step : ladder().steps) {
    if (step.id == "1-normals") continue;  // the lecture's set-up and one off-axis view
    EXPECT_GE(step.scenes.size(), 3u) << step.id;
  }
}

}  // namespace
