#include "harness/pipeline/arrival.h"

#include "harness/bind/delivery.h"
#include "harness/compare/compare.h"
#include "reference/reference_image.h"

#include <fmt/format.h>

#include <cmath>
#include <optional>

namespace phongcheck {
namespace {

glm::dvec3 nudged(const glm::dvec3& colour) { return colour * 0.5 + glm::dvec3(0.25, 0.2, 0.15); }

// The scene with one quantity changed, or nothing for quantities not nudged
// (matrices and the camera move everything; attributes are the mesh).
std::optional<reference::Scene> nudge(reference::Scene scene, const Quantity& q) {
  auto& m = scene.material;
  if (infoOf(q.kind).perLight && q.light >= int(scene.lights.size())) return std::nullopt;
  reference::Light* l = infoOf(q.kind).perLight ? &scene.lights[std::size_t(q.light)] : nullptr;
  switch (q.kind) {
    case QuantityKind::MaterialEmissive: m.emissive = nudged(m.emissive); break;
    case QuantityKind::MaterialAmbient: m.ambient = nudged(m.ambient); break;
    case QuantityKind::MaterialDiffuse: m.diffuse = nudged(m.diffuse); break;
    case QuantityKind::MaterialSpecular: m.specular = nudged(m.specular); break;
    case QuantityKind::MaterialShininess: m.shininess = m.shininess * 1.5 + 1.0; break;
    case QuantityKind::LightAmbient: l->ambient = nudged(l->ambient); break;
    case QuantityKind::LightDiffuse: l->diffuse = nudged(l->diffuse); break;
    case QuantityKind::LightSpecular: l->specular = nudged(l->specular); break;
    case QuantityKind::LightColor: l->diffuse = l->specular = nudged(l->diffuse); break;
    case QuantityKind::LightPositionWorld: case QuantityKind::LightPositionEye:
      l->positionWorld += glm::dvec3(0.6, 0.4, 0.3);
      break;
    case QuantityKind::LightAttenuation: l->attenuationCoefficients += glm::dvec3(0.0, 0.2, 0.1); break;
    default: return std::nullopt;
  }
  return scene;
}

// The colours the canvas would show (alpha may carry the watch's flags).
bool sameColours(const FloatImage& a, const FloatImage& b) {
  if (a.rgba.size() != b.rgba.size()) return false;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    if (!(std::abs(a.rgba[i] - b.rgba[i]) <= 1e-6f) && !(std::isnan(a.rgba[i]) && std::isnan(b.rgba[i]))) return false;
  }
  return true;
}

// Each light or material quantity of the lecture, and every semantic
// quantity that carries it to a shader (Kd also comes in Id·Kd, or as the
// per-vertex colour).
struct Carriers {
  const char* lecture;
  Quantity nudged;  // the one the reference is nudged through
  std::vector<QuantityKind> kinds;
};

std::vector<Carriers> carriersFor(int light) {
  using K = QuantityKind;
  return {
      {"Kd", {K::MaterialDiffuse, 0}, {K::MaterialDiffuse, K::LightDiffuseProduct, K::Color}},
      {"Ka", {K::MaterialAmbient, 0}, {K::MaterialAmbient, K::LightAmbientProduct, K::Color}},
      {"Ks", {K::MaterialSpecular, 0}, {K::MaterialSpecular, K::LightSpecularProduct}},
      {"Ke", {K::MaterialEmissive, 0}, {K::MaterialEmissive}},
      {"Se", {K::MaterialShininess, 0}, {K::MaterialShininess}},
      {"Id", {K::LightDiffuse, light}, {K::LightDiffuse, K::LightDiffuseProduct, K::LightColor}},
      {"Ia", {K::LightAmbient, light}, {K::LightAmbient, K::LightAmbientProduct, K::AmbientGlobal}},
      {"Is", {K::LightSpecular, light}, {K::LightSpecular, K::LightSpecularProduct, K::LightColor}},
      {"the light position", {K::LightPositionWorld, light}, {K::LightPositionWorld, K::LightPositionEye}},
      {"the attenuation coefficients", {K::LightAttenuation, light}, {K::LightAttenuation}},
  };
}

bool carried(const BindingPlan& plan, const Carriers& c) {
  for (const auto& input : plan.inputs) {
    if (!input.quantity) continue;
    const bool perLight = infoOf(input.quantity->kind).perLight;
    for (QuantityKind k : c.kinds)
      if (input.quantity->kind == k && (!perLight || input.quantity->light == c.nudged.light || k == QuantityKind::AmbientGlobal)) return true;
  }
  return false;
}

// A quantity the scene leaves at its neutral value is not asked for.
bool setByScene(const reference::Scene& scene, const Quantity& q) {
  using K = QuantityKind;
  const auto& m = scene.material;
  const glm::dvec3 zero(0.0);
  if (infoOf(q.kind).perLight && q.light >= int(scene.lights.size())) return false;
  switch (q.kind) {
    case K::MaterialEmissive: return m.emissive != zero;
    case K::MaterialAmbient: return m.ambient != zero;
    case K::MaterialDiffuse: return m.diffuse != zero;
    case K::MaterialSpecular: return m.specular != zero;
    case K::LightAmbient: return scene.lights[std::size_t(q.light)].ambient != zero;
    case K::LightDiffuse: return scene.lights[std::size_t(q.light)].diffuse != zero;
    case K::LightSpecular: return scene.lights[std::size_t(q.light)].specular != zero;
    case K::LightAttenuation: return scene.lights[std::size_t(q.light)].attenuation == reference::Attenuation::OpenGL;
    default: return true;
  }
}

bool mattersHere(const reference::Scene& scene, const Quantity& q, const reference::ShadingModel& model, const SceneSpec& spec,
                 const reference::Mesh& mesh, const reference::ReferenceImage& expected) {
  if (!setByScene(scene, q)) return false;
  const auto changed = nudge(scene, q);
  if (!changed) return false;
  const auto image = reference::renderReference(*changed, mesh, model, spec.edgeBandPixels);
  return image.ok() && compareImages(imageOf(image), expected, spec.compare).failingPixels > 0;
}

}  // namespace

std::set<std::string> coefficientsNotCarried(const BindingPlan& plan, int lights) {
  std::set<std::string> out;
  for (int light = 0; light < lights; ++light)
    for (const auto& c : carriersFor(light)) {
      const bool perLight = infoOf(c.nudged.kind).perLight;
      if ((!perLight && light > 0) || (c.lecture[0] != 'K' && c.lecture[0] != 'I') || carried(plan, c)) continue;
      out.insert(perLight ? fmt::format("{}[{}]", c.lecture, light) : std::string(c.lecture));
    }
  return out;
}

std::vector<Finding> inputsThatDoNotArrive(const SceneSpec& spec, const reference::ShadingModel& model, const BindingPlan& plan,
                                           const reference::Mesh& mesh, const reference::ReferenceImage& expected,
                                           const FloatImage& drawn, Renderer& renderer, std::vector<std::string>* arrived) {
  std::vector<Finding> silent;
  const reference::Scene scene = sceneAsDelivered(plan, spec.scene);
  // What the scene uses but no input of the shaders carries at all: a fact of
  // the binding, but phongcheck may not know the name that carries it.
  for (int light = 0; light < int(scene.lights.size()); ++light) {
    for (const auto& c : carriersFor(light)) {
      if (infoOf(c.nudged.kind).perLight == false && light > 0) continue;
      if (carried(plan, c) || !mattersHere(scene, c.nudged, model, spec, mesh, expected)) continue;
      Finding f{finding_kind::kDoesNotArrive,
                std::string(c.lecture) + (infoOf(c.nudged.kind).perLight ? " of light " + std::to_string(light) : "") +
                    " never reaches the shaders: no active input is bound to " + quantityName(c.nudged) +
                    " (declared but unused, or named in a way phongcheck does not know?)",
                quantityName(c.nudged), Certainty::Likely, spec.name};
      silent.push_back(std::move(f));
    }
  }
  for (const auto& input : plan.inputs) {
    if (input.attribute || !input.quantity) continue;
    const auto changed = nudge(scene, *input.quantity);
    // Does the input matter here? Only if the matched model says so.
    if (!changed || !mattersHere(scene, *input.quantity, model, spec, mesh, expected)) continue;
    const Delivery inputs = deliver(plan, *changed, mesh);
    DrawRequest request{scene.width, scene.height,
                        {float(scene.background.r), float(scene.background.g), float(scene.background.b)},
                        &inputs, &mesh.indices};
    const DrawResult redrawn = renderer.draw(request);
    if (redrawn.error.empty() && !sameColours(redrawn.image, drawn) && arrived) arrived->push_back(input.variable);
    if (redrawn.error.empty() && sameColours(redrawn.image, drawn)) {
      // The render with it changed isolates it: proven.
      Finding f{finding_kind::kDoesNotArrive,
                input.variable + " (" + quantityName(*input.quantity) + ") never reaches the colour: changing it changed no pixel",
                input.variable, Certainty::Proven, spec.name};
      silent.push_back(std::move(f));
    }
  }
  return silent;
}

}  // namespace phongcheck
