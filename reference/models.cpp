#include "reference/models.h"

namespace reference {
namespace {

glm::dvec3 colourAt(const ShadingModel& model, const glm::dvec3& positionEye, const glm::dvec3& normalEye,
                    const ShadingContext& context) {
  if (model.kind == ModelKind::NDotL) {
    if (context.lights.empty()) return glm::dvec3(0.0);
    const glm::dvec3 L = glm::normalize(towardsLight(positionEye, context.lights.front(), model.lighting));
    const double nDotL = glm::dot(normalEye, L);
    return glm::dvec3(model.lighting.clampNDotL ? std::max(0.0, nDotL) : nDotL);
  }
  return lightPoint(positionEye, normalEye, context.lights, context.scene->material, model.lighting).sum();
}

// Step 1's colour of a normal: the lecture's (N + 1) / 2, or a wrong model's.
glm::dvec3 normalAsColour(const ShadingModel& model, const glm::dvec3& normal) {
  if (model.normalsUnmapped) return normal;
  if (model.normalsAbsolute) return glm::abs(normal);
  return (normal + glm::dvec3(1.0)) * 0.5;
}

}  // namespace

std::optional<ModelKind> modelKindFromName(std::string_view name) {
  if (name == "normals") return ModelKind::NormalsAsColour;
  if (name == "n-dot-l") return ModelKind::NDotL;
  if (name == "lighting") return ModelKind::Lighting;
  return std::nullopt;
}

ShadingContext makeShadingContext(const Scene& scene) {
  ShadingContext c;
  c.scene = &scene;
  c.transforms = deriveTransforms(scene);
  for (const auto& light : scene.lights) {
    c.lights.push_back({light, glm::dvec3(c.transforms.eyeFromWorld * glm::dvec4(light.positionWorld, 1.0)),
                        glm::dvec3(c.transforms.eyeFromModel * glm::dvec4(light.positionWorld, 1.0)),
                        glm::dvec3(c.transforms.eyeFromWorld * glm::dvec4(0.0, 0.0, 0.0, 1.0))});
  }
  return c;
}

InterpolatedDirections directionsAt(const std::array<glm::dvec3, 3>& p, const std::array<double, 3>& w, const ShadingContext& context,
                                    const LightingOptions& options) {
  InterpolatedDirections d;
  for (const auto& light : context.lights) {
    glm::dvec3 sum(0.0);
    for (int k = 0; k < 3; ++k) sum += w[std::size_t(k)] * glm::normalize(towardsLight(p[std::size_t(k)], light, options));
    d.towardsLights.push_back(sum);
  }
  glm::dvec3 towardsEye(0.0);
  for (int k = 0; k < 3; ++k) towardsEye += w[std::size_t(k)] * glm::normalize(-p[std::size_t(k)]);
  d.towardsEye = towardsEye;
  return d;
}

VertexOutput shadeVertex(const ShadingModel& model, const glm::dvec3& positionModel, const glm::dvec3& normalModel,
                         const ShadingContext& context) {
  VertexOutput out;
  if (model.kind == ModelKind::NormalsAsColour) {
    out.colour = normalAsColour(model, normalModel);
    return out;
  }
  const SceneTransforms& t = context.transforms;
  out.positionEye = glm::dvec3(t.eyeFromModel * glm::dvec4(positionModel, 1.0));
  const glm::dmat3 normalMatrix = model.modelMatrixForNormals ? glm::dmat3(t.eyeFromModel) : t.normalEyeFromModel;
  out.normalEye = normalMatrix * normalModel;
  if (model.normaliseAtVertex) out.normalEye = glm::normalize(out.normalEye);
  if (model.evaluation == Evaluation::PerVertex) {
    out.colour = colourAt(model, out.positionEye, glm::normalize(out.normalEye), context);
  }
  return out;
}

glm::dvec3 shadePixel(const ShadingModel& model, const VertexOutput& interpolated, const ShadingContext& context) {
  const glm::dvec3 N = model.renormalisePerPixel ? glm::normalize(interpolated.normalEye) : interpolated.normalEye;
  return colourAt(model, interpolated.positionEye, N, context);
}

glm::dvec3 shadeExact(const ShadingModel& model, const glm::dvec3& pointModel, const ShadingContext& context) {
  if (model.kind == ModelKind::NormalsAsColour)  // normal = point on a unit sphere
    return normalAsColour(model, pointModel);
  const glm::dvec3 positionEye(context.transforms.eyeFromModel * glm::dvec4(pointModel, 1.0));
  const glm::dvec3 normalEye = glm::normalize(context.transforms.normalEyeFromModel * pointModel);
  return colourAt(model, positionEye, normalEye, context);
}

}  // namespace reference
