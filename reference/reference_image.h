// The expected picture of one scene: per pixel, the coverage class and the
// unclamped colour a correct shader produces there.
#pragma once

#include "reference/mesh.h"
#include "reference/models.h"
#include "reference/raster.h"
#include "reference/scene.h"

#include <string>
#include <vector>

namespace reference {

struct ReferenceImage {
  Raster raster;
  std::vector<glm::dvec3> colour;  // image order; background where not covered
  glm::dvec3 background{0.0};
  std::string error;               // non-empty: the scene cannot be modelled
  [[nodiscard]] bool ok() const { return error.empty(); }
  [[nodiscard]] const glm::dvec3& colourAt(int x, int y) const { return colour[std::size_t(y) * raster.width + x]; }
};

[[nodiscard]] ReferenceImage renderReference(const Scene& scene, const Mesh& mesh, const ShadingModel& model,
                                             double edgeBandPixels);

}  // namespace reference
