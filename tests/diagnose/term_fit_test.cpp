// The term fit on images made by the reference itself (no GL): a sum with a
// term left out, channels swapped, a gamma applied, each named with all its
// failing pixels explained; the lecture's own image gives nothing to fit.
#include "harness/diagnose/term_fit.h"
#include "harness/suite/suite.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace {

using namespace phongcheck;

struct Scene {
  StepSpec step;
  SceneSpec spec;
  reference::Mesh mesh;
  reference::ReferenceImage expected;
  Scene() {
    const auto loaded = loadSuite(PHONGCHECK_SHADERS_DIR "/ladder.toml");
    step = *loaded.suite.find("4-phong-specular");
    spec = step.scenes.front();
    mesh = reference::makeUvSphere(spec.slices, spec.stacks);
    expected = reference::renderReference(spec.scene, mesh, step.model, spec.edgeBandPixels);
  }
  // What a shader computing `colour` per pixel would read back.
  static FloatImage drawn(const std::vector<glm::dvec3>& colour, int width, int height) {
    FloatImage image{width, height, std::vector<float>(colour.size() * 4, 1.0f)};
    for (std::size_t p = 0; p < colour.size(); ++p)
      for (int c = 0; c < 3; ++c) image.rgba[p * 4 + std::size_t(c)] = float(colour[p][c]);
    return image;
  }
  std::vector<Finding> fit(const FloatImage& image, std::set<std::string> notCarried = {}) const {
    const int failing = compareImages(image, expected, spec.compare).failingPixels;
    return fitTerms({&image, &spec.scene, &mesh, &step.model, &expected, spec.edgeBandPixels, spec.compare, failing, spec.name, {},
                     std::move(notCarried)});
  }
};

TEST(TermFit, ASpecularTermLeftOutIsNamedAndProven) {
  const Scene s;
  reference::Scene noSpecular = s.spec.scene;
  noSpecular.material.specular = glm::dvec3(0.0);
  const auto without = reference::renderReference(noSpecular, s.mesh, s.step.model, s.spec.edgeBandPixels);
  const auto found = s.fit(Scene::drawn(without.colour, without.raster.width, without.raster.height));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].subject, "missing:specular[0]");
  EXPECT_EQ(found[0].certainty, Certainty::Proven);
  EXPECT_EQ(found[0].pixelsExplained, found[0].pixelsFailing);
  EXPECT_GT(found[0].pixelsFailing, 100);
}

TEST(TermFit, SwappedChannelsAndGammaAreNamed) {
  const Scene s;
  std::vector<glm::dvec3> bgr = s.expected.colour, gamma = s.expected.colour;
  for (std::size_t p = 0; p < bgr.size(); ++p) {
    if (s.expected.raster.fragments[p].triangle < 0) continue;  // the background stays
    bgr[p] = {bgr[p].b, bgr[p].g, bgr[p].r};
    for (int c = 0; c < 3; ++c) gamma[p][c] = std::pow(std::max(gamma[p][c], 0.0), 1.0 / 2.2);
  }
  const auto swapped = s.fit(Scene::drawn(bgr, s.expected.raster.width, s.expected.raster.height));
  ASSERT_FALSE(swapped.empty());
  EXPECT_EQ(swapped[0].subject, "channels:B, G, R");
  const auto powered = s.fit(Scene::drawn(gamma, s.expected.raster.width, s.expected.raster.height));
  ASSERT_FALSE(powered.empty());
  EXPECT_NE(powered[0].claim.find("gamma applied"), std::string::npos);
}

// A reading that reads a colour no input of the shaders carries is no
// code's: the ambient term made with Ks is read as that while Ka is what
// no input carries, and not while Ks is.
TEST(TermFit, AReadingThatNeedsAColourNoInputCarriesIsDropped) {
  const Scene s;
  reference::Scene withKs = s.spec.scene;
  withKs.material.ambient = withKs.material.specular;
  const auto image = reference::renderReference(withKs, s.mesh, s.step.model, s.spec.edgeBandPixels);
  const auto drawn = Scene::drawn(image.colour, image.raster.width, image.raster.height);
  const auto names = [](const std::vector<Finding>& found, const std::string& subject) {
    return std::any_of(found.begin(), found.end(), [&](const Finding& f) { return f.subject == subject; });
  };
  EXPECT_TRUE(names(s.fit(drawn), "ambient-Ks[0]"));
  EXPECT_TRUE(names(s.fit(drawn, {"Ka"}), "ambient-Ks[0]"));
  EXPECT_FALSE(names(s.fit(drawn, {"Ks"}), "ambient-Ks[0]"));
}

TEST(TermFit, TheLecturesOwnImageHasNothingToFit) {
  const Scene s;
  EXPECT_TRUE(s.fit(Scene::drawn(s.expected.colour, s.expected.raster.width, s.expected.raster.height)).empty());
}

}  // namespace
