#include "harness/compare/compare.h"

#include <algorithm>
#include <cmath>

namespace phongcheck {
namespace {

using reference::Coverage;

std::array<double, 3> canvas(const glm::dvec3& c) {
  return {std::clamp(c.r, 0.0, 1.0), std::clamp(c.g, 0.0, 1.0), std::clamp(c.b, 0.0, 1.0)};
}

// NaN stays NaN (the canvas would show black; we say NaN), the rest clamps.
std::array<double, 3> canvas(const std::array<float, 4>& rgba) {
  std::array<double, 3> out{};
  for (int c = 0; c < 3; ++c) out[std::size_t(c)] = std::isnan(rgba[std::size_t(c)]) ? rgba[std::size_t(c)] : std::clamp(double(rgba[std::size_t(c)]), 0.0, 1.0);
  return out;
}

// How far each channel lies outside [low, high] (0 inside).
double largestExcess(const std::array<double, 3>& a, const std::array<double, 3>& low, const std::array<double, 3>& high) {
  double worst = 0.0;
  for (std::size_t k = 0; k < 3; ++k) worst = std::max({worst, low[k] - a[k], a[k] - high[k]});
  return worst;
}

double largestDifference(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  double worst = 0.0;
  for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a[std::size_t(c)] - b[std::size_t(c)]));
  return worst;
}

bool within(const std::array<double, 3>& a, const std::array<double, 3>& low, const std::array<double, 3>& high, double slack) {
  for (std::size_t k = 0; k < 3; ++k)
    if (a[k] < low[k] - slack || a[k] > high[k] + slack) return false;
  return true;
}

// An edge pixel may show the background, or the surface as it is near there.
// Its centre lies within the edge band of the silhouette, where the surface
// colour can run past its covered neighbours' by up to about one pixel's
// change: the neighbours' range is widened by its own spread.
bool plausibleAtEdge(const std::array<double, 3>& actual, const reference::ReferenceImage& ref, int x, int y, double tolerance) {
  if (largestDifference(actual, canvas(ref.background)) <= tolerance) return true;
  std::array<double, 3> low{1e300, 1e300, 1e300}, high{-1e300, -1e300, -1e300};
  bool anySurface = false;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int nx = x + dx, ny = y + dy;
      if (nx < 0 || ny < 0 || nx >= ref.raster.width || ny >= ref.raster.height || ref.raster.at(nx, ny).triangle < 0) continue;
      const auto c = canvas(ref.colourAt(nx, ny));
      anySurface = true;
      for (std::size_t k = 0; k < 3; ++k) low[k] = std::min(low[k], c[k]), high[k] = std::max(high[k], c[k]);
    }
  }
  if (!anySurface) return false;
  for (std::size_t k = 0; k < 3; ++k) {
    const double spread = high[k] - low[k];
    low[k] -= spread;
    high[k] += spread;
  }
  return within(actual, low, high, tolerance);
}

}  // namespace

FloatImage imageOf(const reference::ReferenceImage& ref) {
  FloatImage img{ref.raster.width, ref.raster.height, {}};
  img.rgba.reserve(ref.colour.size() * 4);
  for (const auto& c : ref.colour) img.rgba.insert(img.rgba.end(), {float(c.r), float(c.g), float(c.b), 1.0f});
  return img;
}

Comparison compareImages(const FloatImage& actual, const reference::ReferenceImage& expected, const CompareSettings& settings) {
  Comparison result;
  const int width = expected.raster.width, height = expected.raster.height;
  result.verdicts.assign(std::size_t(width) * height, PixelVerdict::NotCompared);
  if (actual.width != width || actual.height != height) {
    result.failingPixels = width * height;
    return result;
  }
  double sumSquares = 0.0;
  for (int y = 0; y < height && !result.partial; ++y) {
    for (int x = 0; x < width; ++x) {
      if (settings.stopOnceFailed && result.failingPixels > settings.allowedFailingPixels) {
        result.partial = true;
        break;
      }
      const auto rgba = actual.at(x, y);
      const auto shown = canvas(rgba);
      const auto want = canvas(expected.colourAt(x, y));
      PixelVerdict& verdict = result.verdicts[std::size_t(y) * width + x];
      const bool nan = std::isnan(rgba[0]) || std::isnan(rgba[1]) || std::isnan(rgba[2]);
      if (std::isinf(rgba[0]) || std::isinf(rgba[1]) || std::isinf(rgba[2])) ++result.infPixels;
      if (!nan && std::any_of(rgba.begin(), rgba.begin() + 3, [](float v) { return v < 0.0f || v > 1.0f; })) ++result.outOfRangePixels;
      // Interpolating a constant 1 can give 0.99999994: count what a canvas would show.
      if (!(std::abs(rgba[3] - 1.0f) <= kAlphaOneTolerance)) ++result.alphaNotOnePixels;
      if (const auto cause = expected.undefinedAt(x, y); cause != reference::Undefined::None) {
        verdict = PixelVerdict::Undefined;  // no answer to compare with; a NaN here is the shader's right
        ++result.undefinedPixels;
        ++result.undefinedByCause[std::size_t(cause)];
        if (nan) ++result.nanPixels;
        continue;
      }
      if (nan) {
        verdict = PixelVerdict::NotANumber;
        ++result.nanPixels;
        ++result.failingPixels;
        if (!result.firstNan) result.firstNan = PixelDifference{x, y, want, shown, NAN};
        continue;
      }
      if (expected.raster.coverageAt(x, y) == Coverage::Uncertain) {
        ++result.edgePixels;
        if (!plausibleAtEdge(shown, expected, x, y, settings.tolerance)) {
          verdict = PixelVerdict::ImplausibleEdge;
          ++result.implausibleEdgePixels;
          ++result.failingPixels;
        }
        continue;
      }
      const double error = largestDifference(shown, want);
      const glm::dvec3 spread = expected.spreadAt(x, y);
      const auto low = canvas(expected.colourAt(x, y) - spread), high = canvas(expected.colourAt(x, y) + spread);
      const double excess = largestExcess(shown, low, high) - settings.tolerance;
      const double allowed = settings.tolerance + std::max(largestDifference(high, want), largestDifference(want, low));
      result.minAllowed = result.comparedPixels == 0 ? allowed : std::min(result.minAllowed, allowed);
      result.maxAllowed = std::max(result.maxAllowed, allowed);
      ++result.comparedPixels;
      if (expected.raster.coverageAt(x, y) == Coverage::Covered) {
        ++result.surfacePixels;
        if (largestDifference(shown, canvas(expected.background)) <= settings.tolerance) ++result.surfaceShowingBackground;
      }
      for (int c = 0; c < 3; ++c) sumSquares += (shown[std::size_t(c)] - want[std::size_t(c)]) * (shown[std::size_t(c)] - want[std::size_t(c)]);
      verdict = excess > 0.0 ? PixelVerdict::Fails : PixelVerdict::Ok;
      if (verdict == PixelVerdict::Fails) ++result.failingPixels;
      result.maxError = std::max(result.maxError, error);
      if (const double widest = std::max({spread.r, spread.g, spread.b}); widest > settings.tolerance) {
        ++result.stiffPixels;
        result.largestShareOfSpread = std::max(result.largestShareOfSpread, error / widest);
      }
      if (!result.worst || excess > result.worst->excess) result.worst = PixelDifference{x, y, want, shown, error, allowed, excess};
    }
  }
  result.rmse = result.comparedPixels > 0 ? std::sqrt(sumSquares / (3.0 * result.comparedPixels)) : 0.0;
  return result;
}

}  // namespace phongcheck
