// The lighting models the ladder checks, evaluated in double precision.
// Each step names one model; later steps add kinds here, never plumbing.
#pragma once

#include "reference/scene.h"
#include "reference/transforms.h"

#include <optional>
#include <string_view>

namespace reference {

enum class Evaluation {
  PerVertex,  // Gouraud: evaluate at vertices, interpolate the colour
  PerPixel,   // Phong shading: interpolate N and P, evaluate per pixel
};

enum class ModelKind {
  NormalsAsColour,  // step 1: (N + 1) / 2 of the model-space normal attribute
};

struct ShadingModel {
  ModelKind kind = ModelKind::NormalsAsColour;
  Evaluation evaluation = Evaluation::PerVertex;
};

[[nodiscard]] std::optional<ModelKind> modelKindFromName(std::string_view name);
[[nodiscard]] std::string_view modelKindName(ModelKind kind);

// What a model may read at one surface point (a vertex, or an interpolated pixel).
struct SurfacePoint {
  glm::dvec3 positionModel{0.0};
  glm::dvec3 normalModel{0.0};
};

[[nodiscard]] glm::dvec3 shade(const ShadingModel& model, const SurfacePoint& point, const Scene& scene,
                               const SceneTransforms& transforms);

}  // namespace reference
