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
    ModelChange{"directions-per-vertex", "L and V (or one of them) computed per vertex and interpolated, renormalised per pixel (the lecture's overview)",
                [](const ShadingModel& m, const StepTraits&) { return perPixel(m); },
                [](ShadingModel& m) { m.directionsPerVertex = true; }},
    ModelChange{"blinn-phong-highlights", "Blinn-Phong highlights (N·H)^Se, chosen at step 4 and carried on",
                [](const ShadingModel& m, const StepTraits&) { return specular(m) && m.lighting.specular == Specular::Phong; },
                [](ShadingModel& m) { m.lighting.specular = Specular::BlinnPhong; }},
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
                [](ShadingModel& m) { m.lighting.lightPositionsInWorld = true; }, "L"},
    ModelChange{"reflect-l-about-n", "R = reflect(L, N) instead of reflect(−L, N)",
                [](const ShadingModel& m, const StepTraits&) { return specular(m) && m.lighting.specular == Specular::Phong; },
                [](ShadingModel& m) { m.lighting.reflectLAboutN = true; }, "R"},
    ModelChange{"point-normalised", "the eye-space position P normalised before L = light − P",
                [](const ShadingModel& m, const StepTraits&) { return shaded(m); },
                [](ShadingModel& m) { m.lighting.pointNormalised = PointNormalised::InEye; }, "L"},
    ModelChange{"point-normalised-in-world", "the world-space position P normalised before L = light − P",
                [](const ShadingModel& m, const StepTraits&) { return shaded(m); },
                [](ShadingModel& m) { m.lighting.pointNormalised = PointNormalised::InWorld; }, "L"},
    ModelChange{"half-vector-not-unit", "the half vector H = L + V not normalised",
                [](const ShadingModel& m, const StepTraits&) { return specular(m) && m.lighting.specular == Specular::BlinnPhong; },
                [](ShadingModel& m) { m.lighting.halfVectorUnit = false; }, "H"},
    ModelChange{"normals-not-remapped", "the normal written as the colour as it is, not as (N + 1) / 2: its negative parts show black",
                [](const ShadingModel& m, const StepTraits&) { return m.kind == ModelKind::NormalsAsColour; },
                [](ShadingModel& m) { m.normalsUnmapped = true; }},
    ModelChange{"normals-as-absolute", "the normal written as |N| (abs), not as (N + 1) / 2: opposite normals show the same colour",
                [](const ShadingModel& m, const StepTraits&) { return m.kind == ModelKind::NormalsAsColour; },
                [](ShadingModel& m) { m.normalsAbsolute = true; }},
    ModelChange{"model-matrix-for-normals", "normals turned by the model(-view) matrix, not its inverse transpose",
                [](const ShadingModel& m, const StepTraits&) { return shaded(m); },
                [](ShadingModel& m) { m.modelMatrixForNormals = true; }, "N"},
    ModelChange{"shininess-fixed-20", "the shininess Se fixed at 20 instead of the material's",
                [](const ShadingModel& m, const StepTraits&) { return specular(m); },
                [](ShadingModel& m) { m.lighting.fixedShininess = 20.0; }},
    ModelChange{"attenuation-distance-to-eye", "attenuation by the distance to the eye, not to the light",
                [](const ShadingModel& m, const StepTraits& t) { return lit(m) && t.attenuated; },
                [](ShadingModel& m) { m.lighting.attenuationDistance = AttenuationDistance::ToEye; }},
    ModelChange{"attenuation-of-unit-vector", "no attenuation: Att is 1 everywhere (as when d is the length of the normalised L)",
                [](const ShadingModel& m, const StepTraits& t) { return lit(m) && t.attenuated; },
                [](ShadingModel& m) { m.lighting.attenuationDistance = AttenuationDistance::OfUnitVector; }},
    ModelChange{"ambient-attenuated", "the ambient term attenuated too",
                [](const ShadingModel& m, const StepTraits& t) { return lit(m) && t.attenuated && t.ambient; },
                [](ShadingModel& m) { m.lighting.ambientAttenuated = true; }},
    ModelChange{"light-as-viewer", "the light direction L used as the view direction V",
                [](const ShadingModel& m, const StepTraits&) { return specular(m); },
                [](ShadingModel& m) { m.lighting.lightAsViewer = true; }, "V"},
    ModelChange{"per-vertex-not-per-pixel", "lighting per vertex (Gouraud) where per-pixel (Phong) shading is asked",
                [](const ShadingModel& m, const StepTraits&) { return perPixel(m); },
                [](ShadingModel& m) { m.evaluation = Evaluation::PerVertex; }},
    ModelChange{"blinn-where-phong", "Blinn-Phong highlights (N·H)^Se where this step asks for Phong's (R·V)^Se",
                [](const ShadingModel& m, const StepTraits& t) { return specular(m) && m.lighting.specular == Specular::Phong && !t.blinnAccepted; },
                [](ShadingModel& m) { m.lighting.specular = Specular::BlinnPhong; }},
    ModelChange{"phong-where-blinn", "Phong highlights (R·V)^Se where this step asks for Blinn-Phong's (N·H)^Se",
                [](const ShadingModel& m, const StepTraits&) { return specular(m) && m.lighting.specular == Specular::BlinnPhong; },
                [](ShadingModel& m) { m.lighting.specular = Specular::Phong; }},
    ModelChange{"half-vector-from-unnormalised-l", "the half vector built from L = light − P before normalising L",
                [](const ShadingModel& m, const StepTraits&) { return specular(m) && m.lighting.specular == Specular::BlinnPhong; },
                [](ShadingModel& m) { m.lighting.halfFromUnnormalisedL = true; }, "H"},
    ModelChange{"light-moved-by-model-matrix", "the light position turned by the model matrix, as if the light were part of the object",
                [](const ShadingModel& m, const StepTraits&) { return lit(m); },
                [](ShadingModel& m) { m.lighting.lightMovedByModel = true; }, "L"},
    ModelChange{"attenuation-1-over-d-for-d-squared", "attenuation 1/d where 1/d² is asked",
                [](const ShadingModel& m, const StepTraits& t) { return lit(m) && t.inverseSquare; },
                [](ShadingModel& m) { m.lighting.attenuationChange = AttenuationChange::InverseDistanceForSquare; }},
    ModelChange{"attenuation-without-min", "OpenGL attenuation without its min(1, ·): Att above 1 brightens the near side",
                [](const ShadingModel& m, const StepTraits& t) { return lit(m) && t.openGlAttenuation; },
                [](ShadingModel& m) { m.lighting.attenuationChange = AttenuationChange::WithoutMin; }},
    ModelChange{"attenuation-c2-c3-swapped", "the attenuation coefficients c2 and c3 swapped: c1 + c3·d + c2·d²",
                [](const ShadingModel& m, const StepTraits& t) { return lit(m) && t.openGlAttenuation; },
                [](ShadingModel& m) { m.lighting.attenuationChange = AttenuationChange::LinearQuadraticSwapped; }},
    ModelChange{"emissive-attenuated", "the emissive term Ke attenuated with the light's terms",
                [](const ShadingModel& m, const StepTraits& t) { return lit(m) && t.attenuated && t.emissive; },
                [](ShadingModel& m) { m.lighting.emissiveAttenuated = true; }},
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
