#include "reference/reference_image.h"


namespace reference {
namespace {

template <typename T>
T blend(const std::array<double, 3>& w, const T& a, const T& b, const T& c) {
  return w[0] * a + w[1] * b + w[2] * c;
}

}  // namespace

ReferenceImage renderReference(const Scene& scene, const Mesh& mesh, const ShadingModel& model,
                               double edgeBandPixels) {
  const ShadingContext context = makeShadingContext(scene);
  RasterInput input;
  input.clipPositions.reserve(mesh.positionsModel.size());
  for (const auto& p : mesh.positionsModel) {
    input.clipPositions.push_back(context.transforms.clipFromModel * glm::dvec4(glm::dvec3(p), 1.0));
  }
  input.indices = &mesh.indices;
  input.width = scene.width;
  input.height = scene.height;
  input.edgeBandPixels = edgeBandPixels;

  RasterResult rasterResult = rasterize(input);
  ReferenceImage image;
  image.error = rasterResult.error;
  if (!image.ok()) return image;
  image.raster = std::move(rasterResult.raster);
  image.background = scene.background;
  image.colour.assign(image.raster.fragments.size(), scene.background);

  // The vertex stage runs once per vertex, as on the GPU.
  std::vector<VertexOutput> vertices;
  vertices.reserve(mesh.positionsModel.size());
  for (std::size_t v = 0; v < mesh.positionsModel.size(); ++v) {
    vertices.push_back(shadeVertex(model, glm::dvec3(mesh.positionsModel[v]), glm::dvec3(mesh.normalsModel[v]), context));
  }
  const bool perPixel = model.evaluation == Evaluation::PerPixel && model.kind != ModelKind::NormalsAsColour;
  for (std::size_t i = 0; i < image.raster.fragments.size(); ++i) {
    const Fragment& frag = image.raster.fragments[i];
    if (frag.triangle < 0) continue;
    const std::uint32_t* tri = &mesh.indices[3 * std::size_t(frag.triangle)];
    const VertexOutput &a = vertices[tri[0]], &b = vertices[tri[1]], &c = vertices[tri[2]];
    if (!perPixel) {
      image.colour[i] = blend(frag.weights, a.colour, b.colour, c.colour);  // Gouraud: interpolate the colour
    } else {
      VertexOutput interpolated;  // varyings, perspective-correct
      interpolated.positionEye = blend(frag.weights, a.positionEye, b.positionEye, c.positionEye);
      interpolated.normalEye = blend(frag.weights, a.normalEye, b.normalEye, c.normalEye);
      image.colour[i] = shadePixel(model, interpolated, context);
    }
  }
  return image;
}

}  // namespace reference
