// The expected picture of one scene: per pixel, the coverage class, the
// unclamped colour a correct shader produces there, how far an fp32 shader
// may honestly land from it (conditioning.h), and whether it has an answer.
#pragma once

#include "reference/conditioning.h"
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
  std::vector<glm::dvec3> spread;    // image order; 0 where not covered; empty: 0 everywhere
  std::vector<Undefined> undefined;  // image order; None where not covered; empty: None everywhere
  glm::dvec3 background{0.0};
  std::string error;               // non-empty: the scene cannot be modelled
  [[nodiscard]] bool ok() const { return error.empty(); }
  [[nodiscard]] const glm::dvec3& colourAt(int x, int y) const { return colour[std::size_t(y) * raster.width + x]; }
  [[nodiscard]] glm::dvec3 spreadAt(int x, int y) const {
    return spread.empty() ? glm::dvec3(0.0) : spread[std::size_t(y) * raster.width + x];
  }
  [[nodiscard]] Undefined undefinedAt(int x, int y) const {
    return undefined.empty() ? Undefined::None : undefined[std::size_t(y) * raster.width + x];
  }
};

// The double reference against the same sum in long double at every point
// it evaluated the lighting (defined points only). Relative error is taken
// against max(|long double value|, 2⁻²⁴): below fp32's resolution it is
// absolute, since no shader could show a relative error there.
struct PrecisionAudit {
  double largestRelativeError = 0.0;
  int points = 0;
};

[[nodiscard]] ReferenceImage renderReference(const Scene& scene, const Mesh& mesh, const ShadingModel& model,
                                             double edgeBandPixels, PrecisionAudit* audit = nullptr);

}  // namespace reference
