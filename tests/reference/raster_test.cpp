#include "reference/raster.h"

#include "reference/mesh.h"
#include "reference/reference_image.h"
#include "reference/transforms.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using reference::Coverage;

// Clip coordinates for a window position (y up) at a given w and window z.
glm::dvec4 clipAtWindow(double xw, double yw, double zw, double w, int width, int height) {
  return {(2.0 * xw / width - 1.0) * w, (2.0 * yw / height - 1.0) * w, (2.0 * zw - 1.0) * w, w};
}

reference::RasterResult rasterTriangles(const std::vector<glm::dvec4>& clip, const std::vector<std::uint32_t>& indices,
                                        int width, int height) {
  reference::RasterInput input;
  input.clipPositions = clip;
  input.indices = &indices;
  input.width = width;
  input.height = height;
  return reference::rasterize(input);
}

TEST(Raster, PerspectiveCorrectWeightsMatchTheRayHit) {
  // A triangle with vertices at different depths (w). The weights at a pixel
  // must be the 3D barycentric coordinates of the point the pixel's ray hits,
  // which follow from w: a point (xw, yw) on screen lies on the segment
  // between the vertices in proportion λ_i/w_i (normalised).
  const int size = 64;
  const std::vector<glm::dvec4> clip{clipAtWindow(4, 4, 0.2, 1.0, size, size), clipAtWindow(60, 8, 0.5, 4.0, size, size),
                                     clipAtWindow(10, 60, 0.8, 2.0, size, size)};
  const std::vector<std::uint32_t> indices{0, 1, 2};
  const auto result = rasterTriangles(clip, indices, size, size);
  ASSERT_TRUE(result.ok());
  // The eye-space point is clip.xyw up to a projection; barycentrics of the
  // hit point in clip space (homogeneous) reproduce its window position.
  const auto& frag = result.raster.at(20, size - 1 - 20);  // window (20.5, 20.5)
  ASSERT_EQ(frag.triangle, 0);
  const glm::dvec4 hit = frag.weights[0] * clip[0] + frag.weights[1] * clip[1] + frag.weights[2] * clip[2];
  EXPECT_NEAR((hit.x / hit.w + 1.0) * 0.5 * size, 20.5, 1e-9);
  EXPECT_NEAR((hit.y / hit.w + 1.0) * 0.5 * size, 20.5, 1e-9);
  EXPECT_NEAR(frag.weights[0] + frag.weights[1] + frag.weights[2], 1.0, 1e-12);
}

TEST(Raster, SharedEdgeThroughPixelCentresIsDrawnExactlyOnce) {
  // Two triangles split the square [0,8]² along x = 4.5, a vertical line of
  // pixel centres. The left edge rule gives those centres to the right-hand
  // triangle (for which the line is a left edge); none is lost or doubled.
  const int size = 8;
  const std::vector<glm::dvec4> clip{clipAtWindow(0, 0, 0.5, 1, size, size), clipAtWindow(4.5, 0, 0.5, 1, size, size),
                                     clipAtWindow(4.5, 8, 0.5, 1, size, size), clipAtWindow(0, 8, 0.5, 1, size, size),
                                     clipAtWindow(8, 0, 0.5, 1, size, size), clipAtWindow(8, 8, 0.5, 1, size, size)};
  // left quad (0,1,2),(0,2,3); right quad (1,4,5),(1,5,2)
  const std::vector<std::uint32_t> indices{0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 5, 2};
  const auto result = rasterTriangles(clip, indices, size, size);
  ASSERT_TRUE(result.ok());
  for (int y = 0; y < size; ++y) {
    const int tri = result.raster.at(4, y).triangle;
    EXPECT_TRUE(tri == 2 || tri == 3) << "centre x=4.5 on the shared edge belongs to the right triangle, row " << y;
  }
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) EXPECT_GE(result.raster.at(x, y).triangle, 0) << x << "," << y;
}

TEST(Raster, RightAndTopEdgesThroughCentresAreNotDrawn) {
  // Triangle (0.5,0.5)-(4.5,0.5)-(0.5,4.5): its bottom edge y = 0.5 and left
  // edge x = 0.5 pass through centres (drawn); its hypotenuse x + y = 5 is a
  // right/top edge, so the centre (2.5, 2.5) on it is not drawn.
  const int size = 8;
  const std::vector<glm::dvec4> clip{clipAtWindow(0.5, 0.5, 0.5, 1, size, size), clipAtWindow(4.5, 0.5, 0.5, 1, size, size),
                                     clipAtWindow(0.5, 4.5, 0.5, 1, size, size)};
  const std::vector<std::uint32_t> indices{0, 1, 2};
  const auto result = rasterTriangles(clip, indices, size, size);
  ASSERT_TRUE(result.ok());
  auto drawn = [&](int x, int wy) { return result.raster.at(x, size - 1 - wy).triangle == 0; };
  EXPECT_TRUE(drawn(0, 0));   // corner on left and bottom edges
  EXPECT_TRUE(drawn(2, 0));   // on the bottom edge
  EXPECT_TRUE(drawn(0, 2));   // on the left edge
  EXPECT_FALSE(drawn(2, 2));  // on the hypotenuse (top-right edge)
  EXPECT_TRUE(drawn(1, 2));   // inside
}

TEST(Raster, NearerTriangleWinsAndTiesKeepTheFirst) {
  // Same screen footprint; depth LESS keeps the smaller z, and on equal z the
  // first drawn (a later equal fragment fails LESS).
  const int size = 4;
  std::vector<glm::dvec4> clip;
  for (double z : {0.6, 0.3, 0.3}) {
    clip.push_back(clipAtWindow(0, 0, z, 1, size, size));
    clip.push_back(clipAtWindow(8, 0, z, 1, size, size));
    clip.push_back(clipAtWindow(0, 8, z, 1, size, size));
  }
  const std::vector<std::uint32_t> indices{0, 1, 2, 3, 4, 5, 6, 7, 8};
  const auto result = rasterTriangles(clip, indices, size, size);
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(result.raster.at(0, size - 1).triangle, 1);
  EXPECT_NEAR(result.raster.at(0, size - 1).depth, 0.3, 1e-12);
}

TEST(Raster, RefusesGeometryBehindTheCamera) {
  const std::vector<glm::dvec4> clip{{0, 0, 0, -1}, {1, 0, 0, 1}, {0, 1, 0, 1}};
  const std::vector<std::uint32_t> indices{0, 1, 2};
  EXPECT_FALSE(rasterTriangles(clip, indices, 4, 4).ok());
}

reference::Scene frontScene(int size, double distance, double fovyDegrees) {
  reference::Scene scene;
  scene.width = scene.height = size;
  scene.camera.eyeWorld = {0, 0, distance};
  scene.camera.fovyDegrees = fovyDegrees;
  scene.camera.nearPlane = 0.5;
  scene.camera.farPlane = 10.0;
  return scene;
}

TEST(Raster, SphereSilhouetteRadiusMatchesPerspectiveGeometry) {
  // A unit sphere seen from distance D subtends a half-angle asin(1/D), so its
  // outline is a circle of radius tan(asin(1/D)) / tan(fovy/2) · H/2 pixels.
  // The tessellated sphere is inscribed: its outline lies inside that circle
  // and outside the circle shrunk by cos(π/slices)·cos(π/stacks) (the worst
  // chord sag), so pixels well inside are covered and well outside are not.
  const int size = 201, slices = 128, stacks = 64;
  const double distance = 3.0, fovy = 45.0;
  const auto scene = frontScene(size, distance, fovy);
  const auto mesh = reference::makeUvSphere(slices, stacks);
  const double radius = std::tan(std::asin(1.0 / distance)) / std::tan(glm::radians(fovy) / 2.0) * size / 2.0;
  const double innerRadius = radius * std::cos(std::numbers::pi / slices) * std::cos(std::numbers::pi / stacks);
  const auto image = reference::renderReference(scene, mesh, {}, 0.01);
  ASSERT_TRUE(image.ok()) << image.error;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double r = std::hypot(x + 0.5 - size / 2.0, y + 0.5 - size / 2.0);
      if (r > radius + 1e-6) {
        EXPECT_EQ(image.raster.coverageAt(x, y), Coverage::Background) << x << "," << y;
      }
      if (r < innerRadius - 0.02) {
        EXPECT_EQ(image.raster.coverageAt(x, y), Coverage::Covered) << x << "," << y;
      }
    }
  }
}

TEST(Raster, CentrePixelSeesTheNormalFacingTheCamera) {
  // Odd image: the centre pixel's ray runs along −z through the vertex at
  // (0, 0, 1), whose normal is +z, so the step-1 colour is (0.5, 0.5, 1).
  const int size = 101;
  const auto image = reference::renderReference(frontScene(size, 3.0, 45.0), reference::makeUvSphere(32, 16), {}, 0.01);
  ASSERT_TRUE(image.ok());
  const glm::dvec3 c = image.colourAt(size / 2, size / 2);
  EXPECT_NEAR(c.r, 0.5, 1e-7);
  EXPECT_NEAR(c.g, 0.5, 1e-7);
  EXPECT_NEAR(c.b, 1.0, 1e-7);
}

TEST(Raster, PixelColourIsTheInterpolatedNormalOfThePointHit) {
  // Away from vertices the colour is (N+1)/2 of the normal interpolated at the
  // ray's hit point on the flat triangle. Check against an independent ray
  // cast: intersect the pixel's ray with the triangle's plane and take the 3D
  // barycentric blend of the vertex normals there.
  const int size = 64;
  const auto scene = frontScene(size, 3.0, 45.0);
  const auto mesh = reference::makeUvSphere(8, 4);  // coarse: big flat faces
  const auto image = reference::renderReference(scene, mesh, {}, 0.01);
  ASSERT_TRUE(image.ok());
  const auto t = reference::deriveTransforms(scene);
  const glm::dmat4 modelFromClip = glm::inverse(t.clipFromModel);
  int compared = 0;
  for (int y = 8; y < size - 8; y += 7) {
    for (int x = 8; x < size - 8; x += 5) {
      if (image.raster.coverageAt(x, y) != Coverage::Covered) continue;
      const auto& frag = image.raster.at(x, y);
      const std::uint32_t* tri = &mesh.indices[3 * std::size_t(frag.triangle)];
      const glm::dvec3 a(mesh.positionsModel[tri[0]]), b(mesh.positionsModel[tri[1]]), c(mesh.positionsModel[tri[2]]);
      const double ndcX = 2.0 * (x + 0.5) / size - 1.0, ndcY = 2.0 * reference::windowYOfRowCentre(y, size) / size - 1.0;
      const glm::dvec4 nearH = modelFromClip * glm::dvec4(ndcX, ndcY, -1, 1), farH = modelFromClip * glm::dvec4(ndcX, ndcY, 1, 1);
      const glm::dvec3 origin = glm::dvec3(nearH) / nearH.w, dir = glm::dvec3(farH) / farH.w - origin;
      const glm::dvec3 n = glm::cross(b - a, c - a);
      const glm::dvec3 hit = origin + dir * (glm::dot(a - origin, n) / glm::dot(dir, n));
      const double area = glm::dot(glm::cross(b - a, c - a), n);
      const double wa = glm::dot(glm::cross(b - hit, c - hit), n) / area, wb = glm::dot(glm::cross(c - hit, a - hit), n) / area;
      const glm::dvec3 normal = wa * glm::dvec3(mesh.normalsModel[tri[0]]) + wb * glm::dvec3(mesh.normalsModel[tri[1]]) +
                                (1 - wa - wb) * glm::dvec3(mesh.normalsModel[tri[2]]);
      const glm::dvec3 expected = (normal + 1.0) * 0.5;
      const glm::dvec3 got = image.colourAt(x, y);
      EXPECT_NEAR(got.r, expected.r, 1e-9);
      EXPECT_NEAR(got.g, expected.g, 1e-9);
      EXPECT_NEAR(got.b, expected.b, 1e-9);
      ++compared;
    }
  }
  EXPECT_GT(compared, 20);
}

TEST(Raster, UncertainBandFollowsTheOutlineOnly) {
  // Every uncertain pixel lies within band + the polygon's sag of the outline
  // circle; interior edges between front faces never make a pixel uncertain.
  const int size = 129;
  const double distance = 3.0, fovy = 45.0;
  const auto image = reference::renderReference(frontScene(size, distance, fovy), reference::makeUvSphere(16, 8), {}, 0.5);
  ASSERT_TRUE(image.ok());
  const double radius = std::tan(std::asin(1.0 / distance)) / std::tan(glm::radians(fovy) / 2.0) * size / 2.0;
  const double innerRadius = radius * std::cos(std::numbers::pi / 16) * std::cos(std::numbers::pi / 8);
  int uncertain = 0;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      if (image.raster.coverageAt(x, y) != Coverage::Uncertain) continue;
      ++uncertain;
      const double r = std::hypot(x + 0.5 - size / 2.0, y + 0.5 - size / 2.0);
      EXPECT_GT(r, innerRadius - 0.5 - 1e-9) << x << "," << y;
      EXPECT_LT(r, radius + 0.5 + 1e-9) << x << "," << y;
    }
  EXPECT_GT(uncertain, 100);  // a 0.5 px band around a ~100 px circle
}

}  // namespace
