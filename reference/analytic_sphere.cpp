#include "reference/analytic_sphere.h"

#include <cmath>
#include <numbers>
#include <optional>

namespace reference {
namespace {

// The nearest intersection of the pixel ray through window (xw, yw) with the
// unit sphere, in model space; none if it misses or lies behind the near plane.
std::optional<glm::dvec3> hitAt(double xw, double yw, const glm::dmat4& modelFromClip, int width, int height) {
  const double ndcX = 2.0 * xw / width - 1.0, ndcY = 2.0 * yw / height - 1.0;
  const glm::dvec4 nearH = modelFromClip * glm::dvec4(ndcX, ndcY, -1.0, 1.0);
  const glm::dvec4 farH = modelFromClip * glm::dvec4(ndcX, ndcY, 1.0, 1.0);
  const glm::dvec3 origin = glm::dvec3(nearH) / nearH.w;  // on the near plane
  const glm::dvec3 direction = glm::dvec3(farH) / farH.w - origin;
  // |origin + t·direction|² = 1, for t in [0, 1] (near to far plane).
  const double a = glm::dot(direction, direction), b = glm::dot(origin, direction), c = glm::dot(origin, origin) - 1.0;
  const double discriminant = b * b - a * c;
  if (discriminant < 0.0) return std::nullopt;
  const double root = std::sqrt(discriminant);
  // The stable form of the smaller root: no cancellation when b ≈ ±root.
  const double q = -(b + std::copysign(root, b));
  double t0 = q / a, t1 = c / q;
  if (t0 > t1) std::swap(t0, t1);
  const double t = t0 >= 0.0 ? t0 : t1;
  if (t < 0.0 || t > 1.0) return std::nullopt;
  return origin + t * direction;
}

}  // namespace

ReferenceImage renderAnalyticSphere(const Scene& scene, const ShadingModel& model, double band) {
  const ShadingContext context = makeShadingContext(scene);
  const glm::dmat4 modelFromClip = glm::inverse(context.transforms.clipFromModel);
  ReferenceImage image;
  image.background = scene.background;
  image.raster.width = scene.width;
  image.raster.height = scene.height;
  const std::size_t pixels = std::size_t(scene.width) * scene.height;
  image.raster.fragments.assign(pixels, Fragment{});
  image.raster.coverage.assign(pixels, Coverage::Background);
  image.colour.assign(pixels, scene.background);
  // Offsets of band·√2 along the axes reach any edge within the band (to first order).
  const double reach = band * std::numbers::sqrt2;
  for (int y = 0; y < scene.height; ++y) {
    const double yw = windowYOfRowCentre(y, scene.height);
    for (int x = 0; x < scene.width; ++x) {
      const double xw = x + 0.5;
      const std::size_t i = std::size_t(y) * scene.width + x;
      const auto hit = hitAt(xw, yw, modelFromClip, scene.width, scene.height);
      const bool covered = hit.has_value();
      bool nearEdge = false;
      for (const auto& [dx, dy] : {std::pair{reach, 0.0}, {-reach, 0.0}, {0.0, reach}, {0.0, -reach}}) {
        nearEdge = nearEdge || hitAt(xw + dx, yw + dy, modelFromClip, scene.width, scene.height).has_value() != covered;
      }
      image.raster.coverage[i] = nearEdge ? Coverage::Uncertain : covered ? Coverage::Covered : Coverage::Background;
      if (!covered) continue;
      image.raster.fragments[i].triangle = 0;  // "the surface"
      image.colour[i] = shadeExact(model, *hit, context);
    }
  }
  return image;
}

}  // namespace reference
