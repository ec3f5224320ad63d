#include "reference/mesh.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace reference {

Mesh makeUvSphere(int slices, int stacks) {
  if (slices < 3 || stacks < 2) throw std::invalid_argument("sphere needs at least 3 slices and 2 stacks");
  Mesh mesh;
  const int columns = slices + 1;  // the seam column repeats the first
  for (int stack = 0; stack <= stacks; ++stack) {
    const double polar = std::numbers::pi * stack / stacks;  // 0 at +y
    // sin(π) is 1.2e-16, not 0: make each pole one exact point; and cos(π/2)
    // is 6e-17: make the equator exact, so a vertex can sit exactly where a
    // stress scene puts a singularity.
    const double ringRadius = (stack == 0 || stack == stacks) ? 0.0 : std::sin(polar);
    const double height = 2 * stack == stacks ? 0.0 : std::cos(polar);
    for (int slice = 0; slice <= slices; ++slice) {
      const double azimuth = 2.0 * std::numbers::pi * (slice % slices) / slices;
      const glm::dvec3 p{ringRadius * std::sin(azimuth), height, ringRadius * std::cos(azimuth)};
      mesh.positionsModel.emplace_back(p);
      mesh.normalsModel.emplace_back(p);  // unit sphere: normal = position
    }
  }
  for (int stack = 0; stack < stacks; ++stack) {
    for (int slice = 0; slice < slices; ++slice) {
      const auto upperLeft = std::uint32_t(stack * columns + slice);
      const auto upperRight = upperLeft + 1;
      const auto lowerLeft = upperLeft + std::uint32_t(columns);
      const auto lowerRight = lowerLeft + 1;
      if (stack != 0) mesh.indices.insert(mesh.indices.end(), {upperLeft, lowerLeft, upperRight});
      if (stack != stacks - 1) mesh.indices.insert(mesh.indices.end(), {upperRight, lowerLeft, lowerRight});
    }
  }
  return mesh;
}

}  // namespace reference
