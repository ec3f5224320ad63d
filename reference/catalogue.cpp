#include "reference/catalogue.h"

#include <algorithm>
#include <array>

namespace reference {
namespace {

bool lit(const ShadingModel& m) { return m.kind == ModelKind::Lighting; }
bool shaded(const ShadingModel& m) { return m.kind == ModelKind::Lighting || m.kind == ModelKind::NDotL; }
bool specular(const ShadingModel& m) { return lit(m) && m.lighting.specular != Specular::None; }
bool perPixel(const ShadingModel& m) { return lit(m) && m.evaluation == Evaluation::PerPixel; }

constexpr std::array kVariants{
    ModelChange{"specular-gated", "no highlight where N·L ≤ 0",
                [](const ShadingModel& m, const StepTraits&) { return specular(m); },
                [](ShadingModel& m) { m.lighting.gateSpecularByNDotL = true; }},
    ModelChange{"emissive-per-light", "Ke counted once per light (the lecture's Σ read literally)",
                [](const ShadingModel& m, const StepTraits& t) { return lit(m) && t.emissive && t.severalLights; },
                [](ShadingModel& m) { m.lighting.emissivePerLight = true; }},
    ModelChange{"n-dot-l-unclamped", "N·L without max(0, ·) at the vertex",
                [](const ShadingModel& m, const StepTraits&) { return m.kind == ModelKind::NDotL; },
                [](ShadingModel& m) { m.lighting.clampNDotL = false; }},
    ModelChange{"normal-not-normalised-at-vertex", "N normalised only in the fragment shader",
                [](const ShadingModel& m, const StepTraits&) { return perPixel(m); },
                [](ShadingModel& m) { m.normaliseAtVertex = false; }},
};

constexpr std::array kWrongModels{
    ModelChange{"normal-not-renormalised", "the interpolated normal N is not renormalised in the fragment shader",
                [](const ShadingModel& m, const StepTraits&) { return perPixel(m); },
                [](ShadingModel& m) { m.renormalisePerPixel = false; }},
    ModelChange{"no-max-on-n-dot-l", "max(0, N·L) is missing, so light from behind the surface subtracts",
                [](const ShadingModel& m, const StepTraits&) { return lit(m); },
                [](ShadingModel& m) { m.lighting.clampNDotL = false; }},
    ModelChange{"light-in-world-space", "eye-space positions used with the light's world-space position",
                [](const ShadingModel& m, const StepTraits&) { return shaded(m); },
                [](ShadingModel& m) { m.lighting.lightPositionsInWorld = true; }},
    ModelChange{"reflect-l-about-n", "R = reflect(L, N) instead of reflect(−L, N)",
                [](const ShadingModel& m, const StepTraits&) { return specular(m) && m.lighting.specular == Specular::Phong; },
                [](ShadingModel& m) { m.lighting.reflectLAboutN = true; }},
    ModelChange{"point-normalised", "the position P normalised before L = light − P",
                [](const ShadingModel& m, const StepTraits&) { return shaded(m); },
                [](ShadingModel& m) { m.lighting.pointNormalised = true; }},
    ModelChange{"half-vector-not-unit", "the half vector H = L + V not normalised",
                [](const ShadingModel& m, const StepTraits&) { return specular(m) && m.lighting.specular == Specular::BlinnPhong; },
                [](ShadingModel& m) { m.lighting.halfVectorUnit = false; }},
    ModelChange{"model-matrix-for-normals", "normals turned by the model(-view) matrix, not its inverse transpose",
                [](const ShadingModel& m, const StepTraits&) { return shaded(m); },
                [](ShadingModel& m) { m.modelMatrixForNormals = true; }},
    ModelChange{"shininess-fixed-20", "the shininess Se fixed at 20 instead of the material's",
                [](const ShadingModel& m, const StepTraits&) { return specular(m); },
                [](ShadingModel& m) { m.lighting.fixedShininess = 20.0; }},
    ModelChange{"attenuation-distance-to-eye", "attenuation by the distance to the eye, not to the light",
                [](const ShadingModel& m, const StepTraits& t) { return lit(m) && t.attenuated; },
                [](ShadingModel& m) { m.lighting.attenuationDistance = AttenuationDistance::ToEye; }},
    ModelChange{"attenuation-of-unit-vector", "attenuation by the length of the normalised L (always 1)",
                [](const ShadingModel& m, const StepTraits& t) { return lit(m) && t.attenuated; },
                [](ShadingModel& m) { m.lighting.attenuationDistance = AttenuationDistance::OfUnitVector; }},
    ModelChange{"ambient-attenuated", "the ambient term attenuated too",
                [](const ShadingModel& m, const StepTraits& t) { return lit(m) && t.attenuated && t.ambient; },
                [](ShadingModel& m) { m.lighting.ambientAttenuated = true; }},
    ModelChange{"light-as-viewer", "the light direction L used as the view direction V",
                [](const ShadingModel& m, const StepTraits&) { return specular(m); },
                [](ShadingModel& m) { m.lighting.lightAsViewer = true; }},
    ModelChange{"per-vertex-not-per-pixel", "lighting per vertex (Gouraud) where per-pixel (Phong) shading is asked",
                [](const ShadingModel& m, const StepTraits&) { return perPixel(m); },
                [](ShadingModel& m) { m.evaluation = Evaluation::PerVertex; }},
    ModelChange{"per-pixel-not-per-vertex", "lighting per pixel where per-vertex (Gouraud) shading is asked",
                [](const ShadingModel& m, const StepTraits&) { return lit(m) && m.evaluation == Evaluation::PerVertex; },
                [](ShadingModel& m) { m.evaluation = Evaluation::PerPixel; }},
};

}  // namespace

std::span<const ModelChange> acceptedVariants() { return kVariants; }
std::span<const ModelChange> wrongModels() { return kWrongModels; }

const ModelChange* findChange(std::string_view id) {
  for (const auto& list : {acceptedVariants(), wrongModels()})
    for (const auto& c : list)
      if (c.id == id) return &c;
  return nullptr;
}

std::vector<NamedModel> acceptedModels(const ShadingModel& correct, const std::vector<std::string>& variants) {
  std::vector<NamedModel> out{{"", correct}};
  for (const auto& name : variants) {
    const ModelChange* change = findChange(name);
    if (!change) continue;
    const std::size_t existing = out.size();
    for (std::size_t i = 0; i < existing; ++i) {  // every combination: the power set
      NamedModel m = out[i];
      change->apply(m.model);
      m.name = m.name.empty() ? name : m.name + "+" + name;
      out.push_back(std::move(m));
    }
  }
  return out;
}

}  // namespace reference
