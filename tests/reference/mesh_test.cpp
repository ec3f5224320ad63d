#include "reference/mesh.h"

#include <gtest/gtest.h>

namespace {

TEST(UvSphere, EveryTriangleFacesOutward) {
  // For a convex mesh around the origin, a counter-clockwise (outward) face
  // has its geometric normal pointing away from the origin: n · centroid > 0.
  const auto mesh = reference::makeUvSphere(16, 8);
  ASSERT_GT(mesh.triangleCount(), 0u);
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const glm::dvec3 a(mesh.positionsModel[mesh.indices[3 * t]]);
    const glm::dvec3 b(mesh.positionsModel[mesh.indices[3 * t + 1]]);
    const glm::dvec3 c(mesh.positionsModel[mesh.indices[3 * t + 2]]);
    EXPECT_GT(glm::dot(glm::cross(b - a, c - a), a + b + c), 0.0) << "triangle " << t;
  }
}

TEST(UvSphere, CountsAndUnitNormals) {
  // (slices+1)·(stacks+1) vertices; 2 triangles per quad less one at each pole row.
  const int slices = 12, stacks = 6;
  const auto mesh = reference::makeUvSphere(slices, stacks);
  EXPECT_EQ(mesh.positionsModel.size(), std::size_t((slices + 1) * (stacks + 1)));
  EXPECT_EQ(mesh.triangleCount(), std::size_t(2 * slices * stacks - 2 * slices));
  for (const auto& n : mesh.normalsModel) EXPECT_NEAR(glm::length(glm::dvec3(n)), 1.0, 1e-7);
}

TEST(UvSphere, RejectsTooFewSlices) {
  EXPECT_THROW((void)reference::makeUvSphere(2, 8), std::invalid_argument);
}

}  // namespace

namespace {

TEST(UvSphere, EachPoleIsOneExactPoint) {
  // The rasteriser welds vertices by exact position to find silhouette edges;
  // a pole that drifts by sin(π) ≈ 1e-16 per slice would look like an open
  // boundary and make interior pixels uncertain.
  const int slices = 8, stacks = 4;
  const auto mesh = reference::makeUvSphere(slices, stacks);
  for (int slice = 0; slice <= slices; ++slice) {
    EXPECT_EQ(mesh.positionsModel[std::size_t(slice)], glm::vec3(0, 1, 0));
    EXPECT_EQ(mesh.positionsModel[std::size_t(stacks * (slices + 1) + slice)], glm::vec3(0, -1, 0));
  }
}

}  // namespace
