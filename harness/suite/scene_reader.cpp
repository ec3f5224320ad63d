#include "harness/suite/scene_reader.h"

namespace phongcheck {
namespace {

using toml_reader::Reader;

reference::Attenuation attenuationFrom(Reader& r, const toml::node* node) {
  const std::string name = r.string(node, "none");
  if (name == "none") return reference::Attenuation::None;
  if (name == "inverse-distance") return reference::Attenuation::InverseDistance;
  if (name == "inverse-square") return reference::Attenuation::InverseSquare;
  if (name == "opengl") return reference::Attenuation::OpenGL;
  r.error(node, "attenuation must be none, inverse-distance, inverse-square or opengl, not '" + name + "'");
  return reference::Attenuation::None;
}

void readCamera(Reader& r, const toml::table& t, reference::Camera& camera) {
  r.allowOnly(t, {"eye", "target", "up", "fovy", "near", "far"});
  camera.eyeWorld = r.vec3(t.get("eye"), camera.eyeWorld);
  camera.targetWorld = r.vec3(t.get("target"), camera.targetWorld);
  camera.upWorld = r.vec3(t.get("up"), camera.upWorld);
  camera.fovyDegrees = r.number(t.get("fovy"), camera.fovyDegrees);
  camera.nearPlane = r.number(t.get("near"), camera.nearPlane);
  camera.farPlane = r.number(t.get("far"), camera.farPlane);
  if (!(camera.nearPlane > 0.0 && camera.farPlane > camera.nearPlane)) r.error(&t, "camera needs 0 < near < far");
}

void readPlacement(Reader& r, const toml::table& t, reference::ModelPlacement& model) {
  r.allowOnly(t, {"translate", "axis", "rotate_deg", "scale"});
  model.translateWorld = r.vec3(t.get("translate"), model.translateWorld);
  model.rotationAxis = r.vec3(t.get("axis"), model.rotationAxis);
  model.rotationDegrees = r.number(t.get("rotate_deg"), model.rotationDegrees);
  model.scale = r.vec3(t.get("scale"), model.scale);
}

reference::Light readLight(Reader& r, const toml::table& t) {
  r.allowOnly(t, {"position_world", "ambient", "diffuse", "specular", "attenuation", "coefficients"});
  reference::Light light;
  light.positionWorld = r.vec3(t.get("position_world"), light.positionWorld);
  light.ambient = r.vec3(t.get("ambient"), light.ambient);
  light.diffuse = r.vec3(t.get("diffuse"), light.diffuse);
  light.specular = r.vec3(t.get("specular"), light.specular);
  light.attenuation = attenuationFrom(r, t.get("attenuation"));
  light.attenuationCoefficients = r.vec3(t.get("coefficients"), light.attenuationCoefficients);
  return light;
}

reference::Material readMaterial(Reader& r, const toml::table& t) {
  r.allowOnly(t, {"emissive", "ambient", "diffuse", "specular", "shininess"});
  reference::Material m;
  m.emissive = r.vec3(t.get("emissive"), m.emissive);
  m.ambient = r.vec3(t.get("ambient"), m.ambient);
  m.diffuse = r.vec3(t.get("diffuse"), m.diffuse);
  m.specular = r.vec3(t.get("specular"), m.specular);
  m.shininess = r.number(t.get("shininess"), m.shininess);
  return m;
}

}  // namespace

void readSceneSettings(Reader& r, const toml::table& t, const toml::table* materials, SceneSpec& spec) {
  if (const auto* image = t.get("image")) {
    const auto size = r.intPair(image, {spec.scene.width, spec.scene.height});
    spec.scene.width = size.first;
    spec.scene.height = size.second;
    if (spec.scene.width < 1 || spec.scene.height < 1 || spec.scene.width > 4096 || spec.scene.height > 4096)
      r.error(image, "image size must be between 1 and 4096");
  }
  spec.scene.background = r.vec3(t.get("background"), spec.scene.background);
  if (const auto* sphere = t.get_as<toml::table>("sphere")) {
    r.allowOnly(*sphere, {"slices", "stacks", "zero_normal_every"});
    spec.slices = int(r.number(sphere->get("slices"), spec.slices));
    spec.stacks = int(r.number(sphere->get("stacks"), spec.stacks));
    spec.zeroNormalEvery = int(r.number(sphere->get("zero_normal_every"), spec.zeroNormalEvery));
    if (spec.zeroNormalEvery < 0) r.error(sphere, "zero_normal_every is a vertex count ≥ 1 (0: none)");
    if (spec.slices < 3 || spec.stacks < 2) r.error(sphere, "a sphere needs at least 3 slices and 2 stacks");
  }
  if (const auto* camera = t.get_as<toml::table>("camera")) readCamera(r, *camera, spec.scene.camera);
  if (const auto* model = t.get_as<toml::table>("model")) readPlacement(r, *model, spec.scene.model);
  if (const auto* lights = t.get_as<toml::array>("lights")) {
    spec.scene.lights.clear();
    for (const auto& light : *lights) {
      if (const auto* lt = light.as_table()) spec.scene.lights.push_back(readLight(r, *lt));
      else r.error(&light, "each light is a table");
    }
  }
  if (const auto* material = t.get("material")) {
    if (const auto* name = material->as_string()) {
      const auto* named = materials ? materials->get_as<toml::table>(name->get()) : nullptr;
      if (named) spec.scene.material = readMaterial(r, *named);
      else r.error(material, "no material named '" + name->get() + "' in [materials]");
    } else if (const auto* mt = material->as_table()) {
      spec.scene.material = readMaterial(r, *mt);
    } else {
      r.error(material, "material is a name from [materials] or a table");
    }
  }
  spec.compare.tolerance = r.number(t.get("tolerance"), spec.compare.tolerance);
  spec.strictTolerance = r.number(t.get("strict_tolerance"), spec.strictTolerance);
  spec.edgeBandPixels = r.number(t.get("edge_band_px"), spec.edgeBandPixels);
  spec.compare.allowedFailingPixels = int(r.number(t.get("allowed_failing_pixels"), spec.compare.allowedFailingPixels));
}



}  // namespace phongcheck
