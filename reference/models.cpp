#include "reference/models.h"

namespace reference {

std::optional<ModelKind> modelKindFromName(std::string_view name) {
  if (name == "normals") return ModelKind::NormalsAsColour;
  return std::nullopt;
}

std::string_view modelKindName(ModelKind kind) {
  switch (kind) {
    case ModelKind::NormalsAsColour: return "normals";
  }
  return "?";
}

glm::dvec3 shade(const ShadingModel& model, const SurfacePoint& point, const Scene& /*scene*/,
                 const SceneTransforms& /*transforms*/) {
  switch (model.kind) {
    case ModelKind::NormalsAsColour:
      return (point.normalModel + glm::dvec3(1.0)) * 0.5;  // the lecture's step-1 test colour
  }
  return glm::dvec3(0.0);
}

}  // namespace reference
