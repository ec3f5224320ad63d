#include "harness/suite/suite.h"

#include "harness/suite/scene_reader.h"
#include "harness/suite/toml_reader.h"

#include <algorithm>
#include <cstdlib>

#ifndef PHONGCHECK_SOURCE_SHADERS_DIR
#define PHONGCHECK_SOURCE_SHADERS_DIR "shaders"
#endif

namespace phongcheck {
namespace {

using toml_reader::Reader;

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
      std::vector<std::string_view> keys(kSceneKeys.begin(), kSceneKeys.end());
      keys.insert(keys.end(), {"name", "purpose"});
      r.allowOnly(*st, keys);
      SceneSpec scene = defaults;
      scene.name = r.string(st->get("name"), "");
      if (scene.name.empty()) r.error(st, "a scene needs a name");
      scene.purpose = r.string(st->get("purpose"), "");
      readSceneSettings(r, *st, materials, scene);
      // The neutral values (DESIGN.md): a step without specular sends Ks = Is = 0
      // whatever a preset material holds, so a shader with one colour for Id
      // and Is, or a later shader of the family, shows no highlight here.
      if (step.model.lighting.specular == reference::Specular::None) {
        scene.scene.material.specular = glm::dvec3(0.0);
        for (auto& light : scene.scene.lights) light.specular = glm::dvec3(0.0);
      }
      step.scenes.push_back(std::move(scene));
    }
  }
  if (step.scenes.empty()) r.error(&t, "step '" + step.id + "' has no [[step.scene]]");
  return step;
}

}  // namespace

reference::Mesh meshFor(const SceneSpec& scene) {
  reference::Mesh mesh = reference::makeUvSphere(scene.slices, scene.stacks);
  if (scene.zeroNormalEvery > 0)
    for (std::size_t v = 0; v < mesh.normalsModel.size(); v += std::size_t(scene.zeroNormalEvery)) mesh.normalsModel[v] = glm::vec3(0.0f);
  return mesh;
}

reference::StepTraits StepSpec::traits() const {
  reference::StepTraits t;
  for (const auto& s : scenes) {
    t.severalLights = t.severalLights || s.scene.lights.size() > 1;
    t.emissive = t.emissive || s.scene.material.emissive != glm::dvec3(0.0);
    for (const auto& l : s.scene.lights) {
      t.attenuated = t.attenuated || l.attenuation != reference::Attenuation::None;
      t.inverseSquare = t.inverseSquare || l.attenuation == reference::Attenuation::InverseSquare;
      t.openGlAttenuation = t.openGlAttenuation || l.attenuation == reference::Attenuation::OpenGL;
      t.ambient = t.ambient || l.ambient * s.scene.material.ambient != glm::dvec3(0.0);
    }
  }
  t.blinnAccepted = std::find(variants.begin(), variants.end(), "blinn-phong-highlights") != variants.end();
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

namespace {

// [study]: scene_step, and models = [{ name, step, colour }], every step one of the suite's.
void readStudy(Reader& r, const toml::node& node, Suite& suite) {
  const auto* t = node.as_table();
  if (!t) {
    r.error(&node, "[study] is a table with scene_step and models");
    return;
  }
  r.allowOnly(*t, {"scene_step", "models"});
  auto knownStep = [&](const toml::node* at, const std::string& id) {
    if (suite.find(id)) return true;
    r.error(at, "[study]: no step '" + id + "' in this suite");
    return false;
  };
  suite.studySceneStep = r.string(t->get("scene_step"), "");
  if (!knownStep(t->get("scene_step") ? t->get("scene_step") : &node, suite.studySceneStep)) suite.studySceneStep.clear();
  const auto* models = t->get_as<toml::array>("models");
  if (!models) r.error(&node, "[study] needs models = [{ name, step, colour }, …]");
  static const toml::array kNone;  // iterated in place: a copy loses the source lines
  for (const auto& m : models ? *models : kNone) {
    const auto* mt = m.as_table();
    if (!mt) {
      r.error(&m, "each study model is { name, step, colour }");
      continue;
    }
    r.allowOnly(*mt, {"name", "step", "colour"});
    StudyModelSpec spec{r.string(mt->get("name"), ""), r.string(mt->get("step"), ""), r.string(mt->get("colour"), "#000000")};
    if (spec.name.empty()) r.error(&m, "a study model needs a name");
    if (knownStep(mt->get("step") ? mt->get("step") : &m, spec.step)) suite.studyModels.push_back(std::move(spec));
  }
}

}  // namespace

SuiteOrError loadSuite(const std::filesystem::path& file) {
  SuiteOrError out;
  out.suite.file = file;
  Reader r(file.string());
  const auto root = r.parseFile(file);
  if (!root) {
    out.errors = r.errors();
    return out;
  }
  std::vector<std::string_view> topKeys{"version", "defaults", "materials", "bind", "step", "study"};
  r.allowOnly(*root, topKeys);
  SceneSpec defaults;
  const toml::table* materials = root->get_as<toml::table>("materials");
  if (const auto* d = root->get_as<toml::table>("defaults")) {
    r.allowOnly(*d, std::vector<std::string_view>(kSceneKeys.begin(), kSceneKeys.end()));
    readSceneSettings(r, *d, materials, defaults);
  }
  out.suite.defaults = defaults;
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
  if (const auto* study = root->get("study")) readStudy(r, *study, out.suite);
  out.errors = r.errors();
  return out;
}

std::filesystem::path defaultSuitePath() {
  if (const char* env = std::getenv("PHONGCHECK_SUITE"); env && *env) return env;
  return std::filesystem::path(PHONGCHECK_SOURCE_SHADERS_DIR) / "ladder.toml";
}

}  // namespace phongcheck
