// The triangle mesh that both the renderer and the reference draw. Vertex
// data is single precision because that is what the GPU receives; the
// reference widens these same floats to double.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace reference {

struct Mesh {
  std::vector<glm::vec3> positionsModel;
  std::vector<glm::vec3> normalsModel;
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside
  [[nodiscard]] std::size_t triangleCount() const { return indices.size() / 3; }
};

// Unit UV sphere at the origin: `slices` around the y axis, `stacks` from
// pole to pole. The seam and the poles repeat vertices (one per slice) so
// every vertex has one normal; triangles that collapse at a pole are left out.
[[nodiscard]] Mesh makeUvSphere(int slices, int stacks);

}  // namespace reference
