#include "reference/analytic_sphere.h"

#include "reference/mesh.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

reference::Scene front(int size) {
  reference::Scene scene;
  scene.width = scene.height = size;
  scene.camera.eyeWorld = {0, 0, 3};
  scene.camera.nearPlane = 0.5;
  return scene;
}

TEST(AnalyticSphere, CoverageIsTheExactOutlineCircle) {
  // Seen from distance 3 with fovy 45°, the outline is a circle of radius
  // tan(asin(1/3)) / tan(22.5°) · H/2 pixels; every centre not within the
  // band is covered exactly when it lies inside that circle.
  const int size = 151;
  const auto image = reference::renderAnalyticSphere(front(size), {}, 0.01);
  const double radius = std::tan(std::asin(1.0 / 3.0)) / std::tan(glm::radians(22.5)) * size / 2.0;
  int uncertain = 0;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const auto c = image.raster.coverageAt(x, y);
      if (c == reference::Coverage::Uncertain) {
        ++uncertain;
        continue;
      }
      const double r = std::hypot(x + 0.5 - size / 2.0, y + 0.5 - size / 2.0);
      EXPECT_EQ(c == reference::Coverage::Covered, r < radius) << x << "," << y << " r=" << r;
    }
  EXPECT_LT(uncertain, 20);  // a 0.01 px band catches only centres almost on the circle
}

TEST(AnalyticSphere, ColourIsTheTrueNormal) {
  // The centre pixel sees (0,0,1); a pixel's colour is (N+1)/2 with N the
  // unit normal of the hit point: the blue channel is 0.5(1 + N.z) and N is
  // unit, so (2r−1)² + (2g−1)² + (2b−1)² = 1 exactly.
  const int size = 101;
  const auto image = reference::renderAnalyticSphere(front(size), {}, 0.01);
  EXPECT_NEAR(image.colourAt(50, 50).b, 1.0, 1e-12);
  for (int y = 10; y < size; y += 9)
    for (int x = 10; x < size; x += 9) {
      if (image.raster.coverageAt(x, y) != reference::Coverage::Covered) continue;
      const glm::dvec3 n = image.colourAt(x, y) * 2.0 - 1.0;
      EXPECT_NEAR(glm::length(n), 1.0, 1e-12);
    }
}

TEST(AnalyticSphere, TessellatedReferenceConvergesToIt) {
  // Per-pixel Phong on finer and finer meshes approaches the exact sphere:
  // the RMSE over pixels covered in both falls with each doubling.
  auto scene = front(128);
  scene.lights.push_back({{2, 2, 4}, {0.2, 0.2, 0.2}, {1, 1, 1}, {1, 1, 1}});
  scene.material = {{0, 0, 0}, {0.2, 0.2, 0.2}, {0.6, 0.5, 0.4}, {0.8, 0.8, 0.8}, 20.0};
  reference::ShadingModel model;
  model.kind = reference::ModelKind::Lighting;
  model.evaluation = reference::Evaluation::PerPixel;
  const auto exact = reference::renderAnalyticSphere(scene, model, 0.01);
  double previous = 1e9;
  for (int slices : {8, 16, 32, 64}) {
    const auto mesh = reference::makeUvSphere(slices, slices / 2);
    const auto approx = reference::renderReference(scene, mesh, model, 0.01);
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < exact.colour.size(); ++i) {
      if (exact.raster.coverage[i] != reference::Coverage::Covered || approx.raster.coverage[i] != reference::Coverage::Covered) continue;
      const glm::dvec3 d = exact.colour[i] - approx.colour[i];
      sum += glm::dot(d, d);
      ++n;
    }
    const double rmse = std::sqrt(sum / (3.0 * n));
    EXPECT_LT(rmse, previous) << slices;
    previous = rmse;
  }
  EXPECT_LT(previous, 0.01);
}

}  // namespace
