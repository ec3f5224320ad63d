#include "reference/reference_image.h"

#include <algorithm>
#include <array>
#include <cmath>


namespace reference {
namespace {

template <typename T>
T blend(const std::array<double, 3>& w, const T& a, const T& b, const T& c) {
  return w[0] * a + w[1] * b + w[2] * c;
}

void auditPoint(PrecisionAudit* audit, const ShadingModel& model, const glm::dvec3& positionEye, const glm::dvec3& normalEye,
                const ShadingContext& context) {
  if (!audit || model.kind != ModelKind::Lighting) return;
  const glm::dvec3 inDouble = lightPoint(positionEye, normalEye, context.lights, context.scene->material, model.lighting).sum();
  const glm::dvec3 inLongDouble = lightPointLongDouble(positionEye, normalEye, context.lights, context.scene->material, model.lighting);
  for (int c = 0; c < 3; ++c) {
    const double error = std::abs(inDouble[c] - inLongDouble[c]) / std::max(std::abs(inLongDouble[c]), 1.0 / 16777216.0);
    if (std::isfinite(error)) audit->largestRelativeError = std::max(audit->largestRelativeError, error);
  }
  ++audit->points;
}

}  // namespace

ReferenceImage renderReference(const Scene& scene, const Mesh& mesh, const ShadingModel& model,
                               double edgeBandPixels, PrecisionAudit* audit) {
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
  image.spread.assign(image.raster.fragments.size(), glm::dvec3(0.0));
  image.undefined.assign(image.raster.fragments.size(), Undefined::None);

  // The vertex stage runs once per vertex, as on the GPU.
  const bool perPixel = model.evaluation == Evaluation::PerPixel && model.kind != ModelKind::NormalsAsColour;
  std::vector<VertexOutput> vertices;
  std::vector<Conditioning> vertexConditioning(mesh.positionsModel.size());
  vertices.reserve(mesh.positionsModel.size());
  for (std::size_t v = 0; v < mesh.positionsModel.size(); ++v) {
    const glm::dvec3 normalModel(mesh.normalsModel[v]);
    vertices.push_back(shadeVertex(model, glm::dvec3(mesh.positionsModel[v]), normalModel, context));
    Conditioning& vc = vertexConditioning[v];
    if (!perPixel) {
      vc = conditionAt(model, vertices.back().positionEye, vertices.back().normalEye, true, context);
      if (vc.undefined == Undefined::None)
        auditPoint(audit, model, vertices.back().positionEye, glm::normalize(vertices.back().normalEye), context);
    } else if (model.normaliseAtVertex && normalModel == glm::dvec3(0.0)) {
      vc.undefined = Undefined::ZeroNormal;  // NaN leaves the vertex and spreads over its triangles
    }
  }
  for (std::size_t i = 0; i < image.raster.fragments.size(); ++i) {
    const Fragment& frag = image.raster.fragments[i];
    if (frag.triangle < 0) continue;
    const std::uint32_t* tri = &mesh.indices[3 * std::size_t(frag.triangle)];
    const VertexOutput &a = vertices[tri[0]], &b = vertices[tri[1]], &c = vertices[tri[2]];
    for (int k = 0; k < 3 && image.undefined[i] == Undefined::None; ++k) image.undefined[i] = vertexConditioning[tri[k]].undefined;
    if (!perPixel) {
      image.colour[i] = blend(frag.weights, a.colour, b.colour, c.colour);  // Gouraud: interpolate the colour
      image.spread[i] = blend(frag.weights, vertexConditioning[tri[0]].spread, vertexConditioning[tri[1]].spread,
                              vertexConditioning[tri[2]].spread) + kFp32InputError;
    } else {
      VertexOutput interpolated;  // varyings, perspective-correct
      interpolated.positionEye = blend(frag.weights, a.positionEye, b.positionEye, c.positionEye);
      interpolated.normalEye = blend(frag.weights, a.normalEye, b.normalEye, c.normalEye);
      if (image.undefined[i] != Undefined::None) {
        image.colour[i] = shadePixel(model, interpolated, context);
        continue;
      }
      const Conditioning pc = conditionAt(model, interpolated.positionEye, interpolated.normalEye, model.renormalisePerPixel, context);
      image.colour[i] = pc.colour ? *pc.colour : shadePixel(model, interpolated, context);  // the sum once per pixel
      glm::dvec3 mixSpread(0.0);
      if (model.directionsPerVertex && model.kind == ModelKind::Lighting) {
        // L, V or both from the vertices (a shader may make only one of them
        // there): the colour spans those three and P's own directions, so
        // each mix passes. The spread estimated at P's own directions is
        // close enough for a tolerance.
        const InterpolatedDirections both = directionsAt({a.positionEye, b.positionEye, c.positionEye}, frag.weights, context, model.lighting);
        InterpolatedDirections lightOnly = both, eyeOnly = both;
        lightOnly.towardsEye.reset();
        eyeOnly.towardsLights.clear();
        const glm::dvec3 N = model.renormalisePerPixel ? glm::normalize(interpolated.normalEye) : interpolated.normalEye;
        glm::dvec3 low = image.colour[i], high = image.colour[i];
        for (const InterpolatedDirections* d : std::array<const InterpolatedDirections*, 3>{&both, &lightOnly, &eyeOnly}) {
          const glm::dvec3 mix = lightPoint(interpolated.positionEye, N, context.lights, context.scene->material, model.lighting, nullptr, d).sum();
          low = glm::min(low, mix);
          high = glm::max(high, mix);
        }
        image.colour[i] = 0.5 * (low + high);
        mixSpread = 0.5 * (high - low);
      }
      image.spread[i] = pc.spread + mixSpread;
      image.undefined[i] = pc.undefined;
      if (pc.undefined == Undefined::None) {
        auditPoint(audit, model, interpolated.positionEye,
                   model.renormalisePerPixel ? glm::normalize(interpolated.normalEye) : interpolated.normalEye, context);
      }
    }
  }
  return image;
}

}  // namespace reference
