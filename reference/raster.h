// A double-precision rasteriser that draws what GL draws: pixel centres at
// +0.5, llvmpipe's fill rule, perspective-correct interpolation, depth test
// LESS against a buffer cleared to 1, no culling. It returns, per pixel, the
// front-most triangle and its perspective-correct weights; the caller decides
// what to interpolate. Pixels are in image order (row 0 at the top).
#pragma once

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace reference {

enum class Coverage : std::uint8_t {
  Background,  // surely not covered
  Covered,     // surely covered
  Uncertain,   // centre within the edge band of a silhouette: not compared
};

struct Fragment {
  int triangle = -1;                    // index into the triangle list, -1 if none
  std::array<double, 3> weights{};      // perspective-correct, sum to 1
  double depth = 1.0;                   // window z in [0, 1]
};

struct Raster {
  int width = 0;
  int height = 0;
  std::vector<Fragment> fragments;  // width·height, image order
  std::vector<Coverage> coverage;
  [[nodiscard]] const Fragment& at(int x, int y) const { return fragments[std::size_t(y) * width + x]; }
  [[nodiscard]] Coverage coverageAt(int x, int y) const { return coverage[std::size_t(y) * width + x]; }
};

struct RasterInput {
  std::vector<glm::dvec4> clipPositions;        // one per vertex
  const std::vector<std::uint32_t>* indices = nullptr;
  int width = 0;
  int height = 0;
  // Centres closer than this (in pixels) to a silhouette edge are Uncertain.
  // The GPU snaps vertices to 1/256 px, so its edges move by ~0.002 px.
  double edgeBandPixels = 0.01;
};

struct RasterResult {
  Raster raster;
  std::string error;  // non-empty when the scene is outside what this models
  [[nodiscard]] bool ok() const { return error.empty(); }
};

[[nodiscard]] RasterResult rasterize(const RasterInput& input);

// The one place that relates image rows to GL window coordinates (y up).
[[nodiscard]] inline double windowYOfRowCentre(int row, int height) { return double(height - row) - 0.5; }

}  // namespace reference
