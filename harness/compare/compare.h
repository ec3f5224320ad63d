// The comparison rules (ours, DESIGN.md): the canvas values a user would see
// (RGB clamped to [0, 1]) against the reference on the surely-covered and
// surely-background pixels, within a per-channel tolerance. Edge pixels are
// not compared but must hold no NaN and a plausible colour.
#pragma once

#include "harness/core/float_image.h"
#include "reference/reference_image.h"

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace phongcheck {

struct CompareSettings {
  double tolerance = 1.0 / 255.0;  // per channel, absolute
  int allowedFailingPixels = 0;
};

struct PixelDifference {
  int x = 0, y = 0;  // image coordinates, origin top-left
  std::array<double, 3> expected{};  // canvas RGB
  std::array<double, 3> actual{};    // canvas RGB; NaN stays NaN
  double error = 0.0;                // largest channel difference
};

enum class PixelVerdict : std::uint8_t { NotCompared, Ok, Fails, NotANumber, ImplausibleEdge };

struct Comparison {
  int comparedPixels = 0;
  int failingPixels = 0;          // compared or edge pixels that are wrong, NaN included
  int nanPixels = 0;
  int infPixels = 0;              // ±Inf in some channel (compared as the canvas clamps it)
  int outOfRangePixels = 0;       // a channel < 0 or > 1 before clamping (not an error)
  int edgePixels = 0;             // uncertain, not compared
  int implausibleEdgePixels = 0;  // edge pixels neither background nor nearby surface
  int alphaNotOnePixels = 0;
  double maxError = 0.0;
  double rmse = 0.0;
  std::optional<PixelDifference> worst;  // largest error among compared pixels
  std::optional<PixelDifference> firstNan;
  std::vector<PixelVerdict> verdicts;    // image order: the error mask
  [[nodiscard]] bool passed(const CompareSettings& s) const { return failingPixels <= s.allowedFailingPixels; }
};

// A reference as the image a perfect renderer would read back (alpha 1):
// for comparing two models with each other.
[[nodiscard]] FloatImage imageOf(const reference::ReferenceImage& image);

[[nodiscard]] Comparison compareImages(const FloatImage& actual, const reference::ReferenceImage& expected,
                                       const CompareSettings& settings);

}  // namespace phongcheck
