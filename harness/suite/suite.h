// The ladder as data (shaders/ladder.toml): steps, each with the lecture's
// description, the reference model and its accepted variants, the inputs it
// requires, the bundled reference shaders and its scenes (image, sphere
// tessellation, camera, model placement, lights, material, tolerances).
#pragma once

#include "harness/bind/quantity.h"
#include "harness/compare/compare.h"
#include "harness/core/diagnostic.h"
#include "reference/catalogue.h"
#include "reference/mesh.h"
#include "reference/models.h"
#include "reference/scene.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace phongcheck {

struct SceneSpec {
  std::string name;
  std::string purpose;  // what this scene catches
  reference::Scene scene;
  int slices = 32;
  int stacks = 16;
  CompareSettings compare;
  double strictTolerance = 1e-4;
  double edgeBandPixels = 0.01;
  int zeroNormalEvery = 0;  // > 0: every n-th vertex gets a zero-length normal (a stress case)
};

// The sphere a scene draws, as both the renderer and the reference see it.
[[nodiscard]] reference::Mesh meshFor(const SceneSpec& scene);

struct StepSpec {
  std::string id;
  std::string title;
  std::string lecture;  // what it asks for, in the lecture's terms
  reference::ShadingModel model;
  std::vector<std::string> variants;  // accepted alternatives, from reference/catalogue.h
  std::vector<Quantity> required;
  std::map<std::string, std::string> bundledBindings;  // names the bundled pair uses
  std::map<std::string, std::string> caughtLater;      // wrong model → the later step whose scenes show it
  std::filesystem::path vertexShader;    // bundled reference pair, absolute
  std::filesystem::path fragmentShader;
  std::vector<SceneSpec> scenes;
  [[nodiscard]] reference::StepTraits traits() const;
};

// `phongcheck study`'s models ([study] in the suite): each drawn as its step draws it.
struct StudyModelSpec {
  std::string name;    // "Gouraud"
  std::string step;    // the step whose model and evaluation it is
  std::string colour;  // its series' colour in the chart
};

struct Suite {
  std::filesystem::path file;
  SceneSpec defaults;  // [defaults]: where every scene starts
  std::vector<StepSpec> steps;
  std::vector<StudyModelSpec> studyModels;  // empty: the suite has no [study]
  std::string studySceneStep;               // the step whose first scene the study sweeps
  [[nodiscard]] const StepSpec* find(const std::string& id) const;
  [[nodiscard]] std::vector<std::string> ids() const;
};

struct SuiteOrError {
  Suite suite;
  std::vector<Diagnostic> errors;  // any error: the suite cannot be used
};

[[nodiscard]] SuiteOrError loadSuite(const std::filesystem::path& file);

// Where the bundled suite lives: PHONGCHECK_SUITE, else beside the binary's
// install, else the source tree it was built from.
[[nodiscard]] std::filesystem::path defaultSuitePath();

}  // namespace phongcheck
