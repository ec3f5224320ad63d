#include "harness/suite/stress.h"

#include "harness/suite/scene_reader.h"

#include <algorithm>

namespace phongcheck {

StressCatalogueOrError loadStressCatalogue(const std::filesystem::path& file, const Suite& suite) {
  StressCatalogueOrError out;
  out.catalogue.file = file;
  toml_reader::Reader r(file.string());
  const auto root = r.parseFile(file);
  if (!root) {
    out.errors = r.errors();
    return out;
  }
  r.allowOnly(*root, {"version", "materials", "scene"});
  const toml::table* materials = root->get_as<toml::table>("materials");
  const auto* scenes = root->get_as<toml::array>("scene");
  if (!scenes || scenes->empty()) r.error(root.get(), "the stress catalogue has no [[scene]]");
  if (scenes) {
    for (const auto& node : *scenes) {
      const auto* t = node.as_table();
      if (!t) {
        r.error(&node, "each [[scene]] is a table");
        continue;
      }
      std::vector<std::string_view> keys(kSceneKeys.begin(), kSceneKeys.end());
      keys.insert(keys.end(), {"step", "name", "purpose", "expect"});
      r.allowOnly(*t, keys);
      const std::string stepId = r.string(t->get("step"), "");
      const StepSpec* step = suite.find(stepId);
      if (!step) {
        r.error(t->get("step") ? t->get("step") : t, "no step '" + stepId + "' in " + suite.file.string());
        continue;
      }
      SceneSpec scene = suite.defaults;
      scene.name = r.string(t->get("name"), "");
      if (scene.name.empty()) r.error(t, "a scene needs a name");
      scene.purpose = r.string(t->get("purpose"), "");
      if (scene.purpose.empty()) r.error(t, "a stress scene says what it exercises: purpose = \"…\"");
      readSceneSettings(r, *t, materials, scene);
      const std::string expect = r.string(t->get("expect"), "pass");
      Status expected = Status::Pass;
      if (expect == "fail") expected = Status::Fail;
      else if (expect == "skipped") expected = Status::Skipped;
      else if (expect != "pass") r.error(t->get("expect"), "expect is pass, fail or skipped");

      auto& steps = out.catalogue.steps;
      auto it = std::find_if(steps.begin(), steps.end(), [&](const StressStep& s) { return s.step.id == stepId; });
      if (it == steps.end()) {
        StressStep fresh{*step, {}};
        fresh.step.scenes.clear();
        steps.push_back(std::move(fresh));
        it = steps.end() - 1;
      }
      if (std::any_of(it->step.scenes.begin(), it->step.scenes.end(), [&](const SceneSpec& s) { return s.name == scene.name; }))
        r.error(t, "step '" + stepId + "' already has a stress scene named '" + scene.name + "'");
      it->step.scenes.push_back(std::move(scene));
      it->expected.push_back(expected);
    }
  }
  out.errors = r.errors();
  return out;
}

std::filesystem::path defaultStressPath(const Suite& suite) { return suite.file.parent_path() / "stress.toml"; }

}  // namespace phongcheck
