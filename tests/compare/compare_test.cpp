#include "harness/compare/compare.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using reference::Coverage;

// A 4×3 reference: left half covered with colour (0.2, 0.4, 0.6), right half
// background (0, 0.2, 0.1), column 2 uncertain.
reference::ReferenceImage makeReference() {
  reference::ReferenceImage ref;
  ref.raster.width = 4;
  ref.raster.height = 3;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) {
      ref.raster.coverage.push_back(x < 2 ? Coverage::Covered : x == 2 ? Coverage::Uncertain : Coverage::Background);
      ref.colour.push_back(x < 2 ? glm::dvec3(0.2, 0.4, 0.6) : glm::dvec3(0.0, 0.2, 0.1));
    }
  ref.raster.fragments.resize(12);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 2; ++x) ref.raster.fragments[std::size_t(y) * 4 + x].triangle = 0;  // covered by a surface
  ref.background = {0.0, 0.2, 0.1};
  return ref;
}

phongcheck::FloatImage imageFrom(const reference::ReferenceImage& ref) {
  phongcheck::FloatImage img{ref.raster.width, ref.raster.height, {}};
  for (const auto& c : ref.colour) img.rgba.insert(img.rgba.end(), {float(c.r), float(c.g), float(c.b), 1.0f});
  return img;
}

void set(phongcheck::FloatImage& img, int x, int y, float r, float g, float b) {
  float* p = &img.rgba[(std::size_t(y) * img.width + x) * 4];
  p[0] = r, p[1] = g, p[2] = b;
}

TEST(Compare, MatchingImagePasses) {
  const auto ref = makeReference();
  const auto c = phongcheck::compareImages(imageFrom(ref), ref, {});
  EXPECT_EQ(c.failingPixels, 0);
  EXPECT_EQ(c.comparedPixels, 9);  // 12 less the uncertain column
  EXPECT_EQ(c.edgePixels, 3);
  EXPECT_LT(c.maxError, 1e-7);
}

TEST(Compare, OnePixelOffIsLocatedInImageCoordinates) {
  const auto ref = makeReference();
  auto img = imageFrom(ref);
  set(img, 1, 2, 0.2f, 0.5f, 0.6f);  // green off by 0.1 at x=1, y=2 (bottom row)
  const auto c = phongcheck::compareImages(img, ref, {});
  EXPECT_EQ(c.failingPixels, 1);
  ASSERT_TRUE(c.worst);
  EXPECT_EQ(c.worst->x, 1);
  EXPECT_EQ(c.worst->y, 2);
  EXPECT_NEAR(c.worst->error, 0.1, 1e-6);
  EXPECT_NEAR(c.worst->expected[1], 0.4, 1e-9);
  EXPECT_NEAR(c.worst->actual[1], 0.5, 1e-6);
  // RMSE over 9 pixels · 3 channels with one channel off by 0.1.
  EXPECT_NEAR(c.rmse, std::sqrt(0.01 / 27.0), 1e-6);
}

// Init asks only pass or fail: a comparison told to stop once failed stops
// at the first pixel past the allowance and says it is partial; one that
// passes is the whole comparison all the same.
TEST(Compare, StoppingOnceFailedKeepsTheVerdictAndSaysTheRestIsPartial) {
  const auto ref = makeReference();
  auto img = imageFrom(ref);
  set(img, 0, 0, 0.9f, 0.4f, 0.6f);
  set(img, 1, 2, 0.9f, 0.4f, 0.6f);
  phongcheck::CompareSettings verdictOnly;
  verdictOnly.stopOnceFailed = true;
  const auto stopped = phongcheck::compareImages(img, ref, verdictOnly);
  EXPECT_FALSE(stopped.passed(verdictOnly));
  EXPECT_TRUE(stopped.partial);
  EXPECT_EQ(stopped.failingPixels, 1);  // the second wrong pixel was never reached
  EXPECT_EQ(phongcheck::compareImages(img, ref, {}).failingPixels, 2);

  verdictOnly.allowedFailingPixels = 2;  // now both are allowed: the whole image is read
  const auto whole = phongcheck::compareImages(img, ref, verdictOnly);
  EXPECT_TRUE(whole.passed(verdictOnly));
  EXPECT_FALSE(whole.partial);
  EXPECT_EQ(whole.failingPixels, 2);
  EXPECT_EQ(whole.comparedPixels, 9);
}

TEST(Compare, WithinToleranceIsNotFailing) {
  const auto ref = makeReference();
  auto img = imageFrom(ref);
  set(img, 0, 0, 0.2f + 0.003f, 0.4f, 0.6f);
  EXPECT_EQ(phongcheck::compareImages(img, ref, {}).failingPixels, 0);
  phongcheck::CompareSettings strict;
  strict.tolerance = 1e-4;
  EXPECT_EQ(phongcheck::compareImages(img, ref, strict).failingPixels, 1);
}

TEST(Compare, CanvasClampsBeforeComparing) {
  // Expected 1.0 (clamped from 1.3); the shader's 2.0 also shows as 1.0.
  auto ref = makeReference();
  ref.colour[0] = {1.3, 0.4, 0.6};
  auto img = imageFrom(ref);
  set(img, 0, 0, 2.0f, 0.4f, 0.6f);
  const auto c = phongcheck::compareImages(img, ref, {});
  EXPECT_EQ(c.failingPixels, 0);
  EXPECT_EQ(c.outOfRangePixels, 1);
}

TEST(Compare, NanIsCountedLocatedAndFailing) {
  const auto ref = makeReference();
  auto img = imageFrom(ref);
  set(img, 3, 1, NAN, 0.2f, 0.1f);
  const auto c = phongcheck::compareImages(img, ref, {});
  EXPECT_EQ(c.nanPixels, 1);
  EXPECT_EQ(c.failingPixels, 1);
  ASSERT_TRUE(c.firstNan);
  EXPECT_EQ(c.firstNan->x, 3);
  EXPECT_EQ(c.firstNan->y, 1);
  EXPECT_TRUE(std::isfinite(c.rmse));
}

TEST(Compare, EdgePixelMayBeBackgroundOrSurfaceButNotAnythingElse) {
  const auto ref = makeReference();
  auto img = imageFrom(ref);
  set(img, 2, 0, 0.0f, 0.2f, 0.1f);  // background: fine
  set(img, 2, 1, 0.2f, 0.4f, 0.6f);  // neighbouring surface: fine
  set(img, 2, 2, 1.0f, 0.0f, 1.0f);  // magenta: neither
  const auto c = phongcheck::compareImages(img, ref, {});
  EXPECT_EQ(c.implausibleEdgePixels, 1);
  EXPECT_EQ(c.failingPixels, 1);
}

TEST(Compare, AlphaOtherThanOneIsCounted) {
  const auto ref = makeReference();
  auto img = imageFrom(ref);
  img.rgba[3] = 0.5f;
  const auto c = phongcheck::compareImages(img, ref, {});
  EXPECT_EQ(c.alphaNotOnePixels, 1);
  EXPECT_EQ(c.failingPixels, 0);
}

}  // namespace

namespace {

// The conditioning spread widens a pixel's allowed range; nothing else does.
TEST(Compare, ASpreadWidensOnlyItsPixel) {
  auto ref = makeReference();
  ref.spread.assign(12, glm::dvec3(0.0));
  ref.spread[0] = glm::dvec3(0.05);  // (0, 0): stiff
  auto img = imageFrom(ref);
  set(img, 0, 0, 0.24f, 0.44f, 0.64f);  // 0.04 off: inside 0.05 + 1/255
  set(img, 1, 0, 0.24f, 0.44f, 0.64f);  // the same, where the spread is 0
  const auto c = phongcheck::compareImages(img, ref, {});
  EXPECT_EQ(c.failingPixels, 1);
  ASSERT_TRUE(c.worst);
  EXPECT_EQ(c.worst->x, 1);  // the one beyond its own tolerance
  EXPECT_NEAR(c.maxAllowed, 0.05 + 1.0 / 255.0, 1e-9);
  EXPECT_NEAR(c.minAllowed, 1.0 / 255.0, 1e-9);
}

TEST(Compare, AClampedReferenceStaysCheckedDespiteItsSpread) {
  // Expected 1.5 ± 0.2 is 1 on the canvas whatever the rounding: 0.9 fails.
  auto ref = makeReference();
  ref.colour[0] = glm::dvec3(1.5, 0.4, 0.6);
  ref.spread.assign(12, glm::dvec3(0.0));
  ref.spread[0] = glm::dvec3(0.2, 0.0, 0.0);
  auto img = imageFrom(ref);
  set(img, 0, 0, 0.9f, 0.4f, 0.6f);
  EXPECT_EQ(phongcheck::compareImages(img, ref, {}).failingPixels, 1);
  set(img, 0, 0, 1.7f, 0.4f, 0.6f);  // shown as 1: passes
  EXPECT_EQ(phongcheck::compareImages(img, ref, {}).failingPixels, 0);
}

TEST(Compare, AnUndefinedPixelIsNotComparedAndItsNanIsNotAFailure) {
  auto ref = makeReference();
  ref.undefined.assign(12, reference::Undefined::None);
  ref.undefined[4] = reference::Undefined::HalfVectorZero;  // (0, 1)
  auto img = imageFrom(ref);
  set(img, 0, 1, NAN, NAN, NAN);
  const auto c = phongcheck::compareImages(img, ref, {});
  EXPECT_EQ(c.failingPixels, 0);
  EXPECT_EQ(c.undefinedPixels, 1);
  EXPECT_EQ(c.undefinedByCause[std::size_t(reference::Undefined::HalfVectorZero)], 1);
  EXPECT_EQ(c.nanPixels, 1);  // still counted
  EXPECT_EQ(c.comparedPixels, 8);
  set(img, 1, 1, NAN, NAN, NAN);  // a defined pixel's NaN fails
  EXPECT_EQ(phongcheck::compareImages(img, ref, {}).failingPixels, 1);
}

}  // namespace

namespace {

// A pixel fails in the channel whose allowance is narrow while another
// channel is stiff: ranked per channel, it is the worst, not a passing
// pixel whose single allowance happens to be tighter.
TEST(Compare, TheWorstPixelIsRankedPerChannelBeyondItsAllowance) {
  auto ref = makeReference();
  ref.spread.assign(12, glm::dvec3(0.0));
  ref.spread[0] = glm::dvec3(0.3, 0.0, 0.0);  // (0, 0): red stiff, green not
  auto img = imageFrom(ref);
  set(img, 0, 0, 0.2f, 0.42f, 0.6f);   // green 0.02 off: fails (its allowance is 1/255)
  set(img, 1, 0, 0.2f, 0.403f, 0.6f);  // 0.003 off: passes
  const auto c = phongcheck::compareImages(img, ref, {});
  EXPECT_EQ(c.failingPixels, 1);
  ASSERT_TRUE(c.worst);
  EXPECT_EQ(c.worst->x, 0);
  EXPECT_TRUE(c.worst->fails());
  EXPECT_NEAR(c.worst->excess, 0.02 - 1.0 / 255.0, 1e-6);
}

}  // namespace
