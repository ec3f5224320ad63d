#include "harness/suite/suite.h"

#include "harness/suite/toml_reader.h"

#include <algorithm>
#include <cstdlib>

#ifndef PHONGCHECK_SOURCE_SHADERS_DIR
#define PHONGCHECK_SOURCE_SHADERS_DIR "shaders"
#endif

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

// Keys a scene and [defaults] share; a scene starts from the defaults.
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
    r.allowOnly(*sphere, {"slices", "stacks"});
    spec.slices = int(r.number(sphere->get("slices"), spec.slices));
    spec.stacks = int(r.number(sphere->get("stacks"), spec.stacks));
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

const std::initializer_list<std::string_view> kSceneKeys{
    "image", "background", "sphere", "camera", "model", "lights", "material",
    "tolerance", "strict_tolerance", "edge_band_px", "allowed_failing_pixels"};

StepSpec readStep(Reader& r, const toml::table& t, const SceneSpec& defaults, const toml::table* materials,
                  const std::filesystem::path& directory) {
  r.allowOnly(t, {"id", "title", "lecture", "model", "evaluation", "specular", "variants", "requires", "bind", "caught_later", "vertex",
                  "fragment", "scene"});
  StepSpec step;
  step.id = r.string(t.get("id"), "");
  if (step.id.empty()) r.error(&t, "a step needs an id");
  step.title = r.string(t.get("title"), step.id);
  step.lecture = r.string(t.get("lecture"), "");
  const std::string model = r.string(t.get("model"), "");
  if (auto kind = reference::modelKindFromName(model)) step.model.kind = *kind;
  else r.error(t.get("model") ? t.get("model") : &t, "unknown model '" + model + "'");
  const std::string evaluation = r.string(t.get("evaluation"), "per-vertex");
  if (evaluation == "per-vertex") step.model.evaluation = reference::Evaluation::PerVertex;
  else if (evaluation == "per-pixel") step.model.evaluation = reference::Evaluation::PerPixel;
  else r.error(t.get("evaluation"), "evaluation is per-vertex or per-pixel");
  const std::string specular = r.string(t.get("specular"), "none");
  if (specular == "none") step.model.lighting.specular = reference::Specular::None;
  else if (specular == "phong") step.model.lighting.specular = reference::Specular::Phong;
  else if (specular == "blinn-phong") step.model.lighting.specular = reference::Specular::BlinnPhong;
  else r.error(t.get("specular"), "specular is none, phong or blinn-phong");
  step.variants = r.strings(t.get("variants"));
  for (const auto& v : step.variants) {
    const auto accepted = reference::acceptedVariants();
    if (std::none_of(accepted.begin(), accepted.end(), [&](const auto& c) { return c.id == v; }))
      r.error(t.get("variants"), "unknown accepted variant '" + v + "'");
  }
  if (const auto* bind = t.get_as<toml::table>("bind")) {
    for (const auto& [name, node] : *bind) {
      const std::string quantity = r.string(&node, "");
      if (!parseQuantity(quantity)) r.error(&node, "unknown quantity '" + quantity + "'");
      step.bundledBindings[std::string(name.str())] = quantity;
    }
  }
  if (const auto* later = t.get_as<toml::table>("caught_later")) {
    for (const auto& [wrong, node] : *later) {
      if (!reference::findChange(wrong.str())) r.error(&node, "unknown wrong model '" + std::string(wrong.str()) + "'");
      step.caughtLater[std::string(wrong.str())] = r.string(&node, "");
    }
  }
  for (const auto& name : r.strings(t.get("requires"))) {
    if (auto q = parseQuantity(name)) step.required.push_back(*q);
    else r.error(t.get("requires"), "unknown quantity '" + name + "' in requires");
  }
  step.vertexShader = directory / r.string(t.get("vertex"), "");
  step.fragmentShader = directory / r.string(t.get("fragment"), "");
  if (const auto* scenes = t.get_as<toml::array>("scene")) {
    for (const auto& node : *scenes) {
      const auto* st = node.as_table();
      if (!st) { r.error(&node, "each [[step.scene]] is a table"); continue; }
      std::vector<std::string_view> keys(kSceneKeys);
      keys.insert(keys.end(), {"name", "purpose"});
      r.allowOnly(*st, keys);
      SceneSpec scene = defaults;
      scene.name = r.string(st->get("name"), "");
      if (scene.name.empty()) r.error(st, "a scene needs a name");
      scene.purpose = r.string(st->get("purpose"), "");
      readSceneSettings(r, *st, materials, scene);
      step.scenes.push_back(std::move(scene));
    }
  }
  if (step.scenes.empty()) r.error(&t, "step '" + step.id + "' has no [[step.scene]]");
  return step;
}

}  // namespace

reference::StepTraits StepSpec::traits() const {
  reference::StepTraits t;
  for (const auto& s : scenes) {
    t.severalLights = t.severalLights || s.scene.lights.size() > 1;
    t.emissive = t.emissive || s.scene.material.emissive != glm::dvec3(0.0);
    for (const auto& l : s.scene.lights) {
      t.attenuated = t.attenuated || l.attenuation != reference::Attenuation::None;
      t.ambient = t.ambient || l.ambient * s.scene.material.ambient != glm::dvec3(0.0);
    }
  }
  return t;
}

const StepSpec* Suite::find(const std::string& id) const {
  auto it = std::find_if(steps.begin(), steps.end(), [&](const StepSpec& s) { return s.id == id; });
  return it == steps.end() ? nullptr : &*it;
}

std::vector<std::string> Suite::ids() const {
  std::vector<std::string> out;
  for (const auto& s : steps) out.push_back(s.id);
  return out;
}

SuiteOrError loadSuite(const std::filesystem::path& file) {
  SuiteOrError out;
  out.suite.file = file;
  Reader r(file.string());
  const auto root = r.parseFile(file);
  if (!root) {
    out.errors = r.errors();
    return out;
  }
  std::vector<std::string_view> topKeys{"version", "defaults", "materials", "bind", "step"};
  r.allowOnly(*root, topKeys);
  SceneSpec defaults;
  const toml::table* materials = root->get_as<toml::table>("materials");
  if (const auto* d = root->get_as<toml::table>("defaults")) {
    r.allowOnly(*d, kSceneKeys);
    readSceneSettings(r, *d, materials, defaults);
  }
  if (const auto* steps = root->get_as<toml::array>("step")) {
    for (const auto& node : *steps) {
      if (const auto* t = node.as_table()) out.suite.steps.push_back(readStep(r, *t, defaults, materials, file.parent_path()));
    }
  }
  if (out.suite.steps.empty()) r.error(root.get(), "the suite has no [[step]]");
  // [bind]: names the bundled shaders share; a step's own bind wins.
  if (const auto* bind = root->get_as<toml::table>("bind")) {
    for (const auto& [name, node] : *bind) {
      const std::string quantity = r.string(&node, "");
      if (!parseQuantity(quantity)) r.error(&node, "unknown quantity '" + quantity + "'");
      for (auto& step : out.suite.steps) step.bundledBindings.try_emplace(std::string(name.str()), quantity);
    }
  }
  out.errors = r.errors();
  return out;
}

std::filesystem::path defaultSuitePath() {
  if (const char* env = std::getenv("PHONGCHECK_SUITE"); env && *env) return env;
  return std::filesystem::path(PHONGCHECK_SOURCE_SHADERS_DIR) / "ladder.toml";
}

}  // namespace phongcheck
