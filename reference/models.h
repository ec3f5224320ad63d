// What a step's correct shader computes, as the reference evaluates it:
// which quantity becomes the colour, per vertex (Gouraud) or per pixel
// (Phong shading), and with which reading of the lighting formula. Accepted
// variants and the catalogue of wrong models (catalogue.h) are switches on
// this description, so each is one change away from the correct model.
#pragma once

#include "reference/lighting.h"
#include "reference/scene.h"
#include "reference/transforms.h"

#include <array>
#include <optional>
#include <string_view>

namespace reference {

enum class Evaluation {
  PerVertex,  // Gouraud: evaluate at vertices, interpolate the colour
  PerPixel,   // Phong shading: interpolate N and P, evaluate per pixel
};

enum class ModelKind {
  NormalsAsColour,  // step 1: (N + 1) / 2 of the model-space normal attribute
  NDotL,            // step 2: N·L of the first light as a grey
  Lighting,         // steps 3–5: the lecture's Phong sum
};

struct ShadingModel {
  ModelKind kind = ModelKind::NormalsAsColour;
  Evaluation evaluation = Evaluation::PerVertex;
  LightingOptions lighting;
  bool normaliseAtVertex = true;      // N normalised in the vertex shader (per pixel: before interpolating)
  bool renormalisePerPixel = true;    // wrong model when false
  bool modelMatrixForNormals = false; // wrong model: N by the model-view matrix, not its inverse transpose
  bool directionsPerVertex = false;   // per pixel: L and V made unit at the vertices and interpolated (accepted)
  bool normalsUnmapped = false;       // step 1's wrong model: the normal itself as the colour, not (N + 1) / 2
  bool normalsAbsolute = false;       // step 1's wrong model: |N| as the colour, not (N + 1) / 2
  bool operator==(const ShadingModel&) const = default;  // whole: the reference cache's key
};


[[nodiscard]] std::optional<ModelKind> modelKindFromName(std::string_view name);

// What the vertex shader hands on, in eye space.
struct VertexOutput {
  glm::dvec3 positionEye{0.0};
  glm::dvec3 normalEye{0.0};  // as the vertex stage left it (unit when normaliseAtVertex)
  glm::dvec3 colour{0.0};     // per-vertex models
};

// The per-scene inputs every evaluation shares, derived once per image.
struct ShadingContext {
  const Scene* scene = nullptr;
  SceneTransforms transforms;
  std::vector<EyeLight> lights;
};

[[nodiscard]] ShadingContext makeShadingContext(const Scene& scene);

// A per-pixel model's L and V at a pixel under directionsPerVertex: made
// unit at the triangle's three vertices (eye space), blended with its weights.
[[nodiscard]] InterpolatedDirections directionsAt(const std::array<glm::dvec3, 3>& vertexPositionsEye,
                                                  const std::array<double, 3>& weights, const ShadingContext& context,
                                                  const LightingOptions& options);

[[nodiscard]] VertexOutput shadeVertex(const ShadingModel& model, const glm::dvec3& positionModel,
                                       const glm::dvec3& normalModel, const ShadingContext& context);
// Per-pixel models: the colour from interpolated vertex outputs.
[[nodiscard]] glm::dvec3 shadePixel(const ShadingModel& model, const VertexOutput& interpolated,
                                    const ShadingContext& context);

// The exact colour at a point of the unit sphere (model space), lit with its
// true normal, per pixel whatever the model's evaluation.
[[nodiscard]] glm::dvec3 shadeExact(const ShadingModel& model, const glm::dvec3& pointModel, const ShadingContext& context);

}  // namespace reference
