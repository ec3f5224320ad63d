// The comparison rules (ours, DESIGN.md): the canvas values a user would see
// (RGB clamped to [0, 1]) against the reference on the surely-covered and
// surely-background pixels. A pixel passes when each channel lies within the
// canvas tolerance of the range the reference allows there: its colour ± the
// conditioning spread (reference/conditioning.h), clamped as the canvas
// clamps. Edge pixels are not compared but must hold no NaN and a plausible
// colour; pixels with no defined answer are not compared and are counted.
#pragma once

#include "harness/core/float_image.h"
#include "reference/reference_image.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

namespace phongcheck {

// An alpha this close to 1 counts as 1 (half an 8-bit step): a canvas would not blend it.
inline constexpr float kAlphaOneTolerance = 0.5f / 255.0f;

struct CompareSettings {
  double tolerance = 1.0 / 255.0;  // per channel, absolute
  int allowedFailingPixels = 0;
  // Only the verdict is wanted: stop at the first pixel past the allowance.
  // A failing comparison's counts, error mask and worst pixel are then
  // partial (Comparison::partial); a passing one is always whole.
  bool stopOnceFailed = false;
};

struct PixelDifference {
  int x = 0, y = 0;  // image coordinates, origin top-left
  std::array<double, 3> expected{};  // canvas RGB
  std::array<double, 3> actual{};    // canvas RGB; NaN stays NaN
  double error = 0.0;                // largest channel difference
  double allowed = 0.0;              // the tolerance this pixel had (canvas tolerance + spread)
  // How far beyond its allowance the pixel lies, in its worst channel (each
  // channel against its own range); > 0 exactly when the pixel fails.
  double excess = 0.0;
  [[nodiscard]] bool fails() const { return excess > 0.0; }
};

enum class PixelVerdict : std::uint8_t { NotCompared, Ok, Fails, NotANumber, ImplausibleEdge, Undefined };

struct Comparison {
  int comparedPixels = 0;
  int failingPixels = 0;          // compared or edge pixels that are wrong, NaN included
  int nanPixels = 0;
  int infPixels = 0;              // ±Inf in some channel (compared as the canvas clamps it)
  int outOfRangePixels = 0;       // a channel < 0 or > 1 before clamping (not an error)
  int edgePixels = 0;             // uncertain, not compared
  int implausibleEdgePixels = 0;  // edge pixels neither background nor nearby surface
  int alphaNotOnePixels = 0;
  int undefinedPixels = 0;        // no defined answer there: not compared
  int surfacePixels = 0;          // compared pixels the sphere surely covers
  int surfaceShowingBackground = 0;  // of those, the ones that show the background colour (nothing drawn there)
  std::array<int, reference::kUndefinedKinds> undefinedByCause{};
  double maxError = 0.0;
  double minAllowed = 0.0, maxAllowed = 0.0;  // the per-pixel tolerance's range over compared pixels
  // Where the conditioning spread exceeds the canvas tolerance (stiff
  // pixels): the largest error as a share of the spread; how tight it is.
  double largestShareOfSpread = 0.0;
  int stiffPixels = 0;
  double rmse = 0.0;
  std::optional<PixelDifference> worst;  // the pixel furthest beyond its allowance, per channel (a passing stiff pixel never outranks a failing one)
  std::optional<PixelDifference> firstNan;
  std::vector<PixelVerdict> verdicts;    // image order: the error mask
  bool partial = false;                  // stopped once failed (CompareSettings::stopOnceFailed)
  [[nodiscard]] bool passed(const CompareSettings& s) const { return failingPixels <= s.allowedFailingPixels; }
};

// A channel as an 8-bit canvas stores it: NaN becomes 0, the rest clamps to [0, 1].
[[nodiscard]] inline double canvasStored(double v) { return std::isnan(v) ? 0.0 : v < 0.0 ? 0.0 : v > 1.0 ? 1.0 : v; }

// A reference as the image a perfect renderer would read back (alpha 1):
// for comparing two models with each other.
[[nodiscard]] FloatImage imageOf(const reference::ReferenceImage& image);

[[nodiscard]] Comparison compareImages(const FloatImage& actual, const reference::ReferenceImage& expected,
                                       const CompareSettings& settings);

}  // namespace phongcheck
