#include "reference/reference_image.h"

#include "reference/transforms.h"

namespace reference {
namespace {

SurfacePoint vertexPoint(const Mesh& mesh, std::uint32_t v) {
  return {glm::dvec3(mesh.positionsModel[v]), glm::dvec3(mesh.normalsModel[v])};
}

template <typename T>
T blend(const std::array<double, 3>& w, const T& a, const T& b, const T& c) {
  return w[0] * a + w[1] * b + w[2] * c;
}

}  // namespace

ReferenceImage renderReference(const Scene& scene, const Mesh& mesh, const ShadingModel& model,
                               double edgeBandPixels) {
  const SceneTransforms transforms = deriveTransforms(scene);
  RasterInput input;
  input.clipPositions.reserve(mesh.positionsModel.size());
  for (const auto& p : mesh.positionsModel) input.clipPositions.push_back(transforms.clipFromModel * glm::dvec4(glm::dvec3(p), 1.0));
  input.indices = &mesh.indices;
  input.width = scene.width;
  input.height = scene.height;
  input.edgeBandPixels = edgeBandPixels;

  RasterResult rasterResult = rasterize(input);
  ReferenceImage image;
  image.error = rasterResult.error;
  if (!image.ok()) return image;
  image.raster = std::move(rasterResult.raster);
  image.colour.assign(image.raster.fragments.size(), scene.background);

  // Gouraud needs one evaluation per vertex; per-pixel models evaluate lazily.
  std::vector<glm::dvec3> vertexColour;
  if (model.evaluation == Evaluation::PerVertex) {
    vertexColour.reserve(mesh.positionsModel.size());
    for (std::uint32_t v = 0; v < mesh.positionsModel.size(); ++v) {
      vertexColour.push_back(shade(model, vertexPoint(mesh, v), scene, transforms));
    }
  }
  for (std::size_t i = 0; i < image.raster.fragments.size(); ++i) {
    const Fragment& frag = image.raster.fragments[i];
    if (frag.triangle < 0) continue;
    const std::uint32_t* tri = &mesh.indices[3 * std::size_t(frag.triangle)];
    if (model.evaluation == Evaluation::PerVertex) {
      image.colour[i] = blend(frag.weights, vertexColour[tri[0]], vertexColour[tri[1]], vertexColour[tri[2]]);
    } else {
      const SurfacePoint a = vertexPoint(mesh, tri[0]), b = vertexPoint(mesh, tri[1]), c = vertexPoint(mesh, tri[2]);
      const SurfacePoint interpolated{blend(frag.weights, a.positionModel, b.positionModel, c.positionModel),
                                      blend(frag.weights, a.normalModel, b.normalModel, c.normalModel)};
      image.colour[i] = shade(model, interpolated, scene, transforms);
    }
  }
  return image;
}

}  // namespace reference
