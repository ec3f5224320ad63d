// Which step each found program serves, decided by rendering: for every
// program, every setting of its switches (init/program_reading.h) and every
// step its reading allows, the step's first scene is drawn with the
// bindings the manifest will have; a (program, setting) whose image passes
// serves the step ("verified"). A wrong shader cannot pass, so where no
// render could be judged (inputs that bind to nothing, a program Mesa
// refuses) the static reading is all there is and the step is "guessed".
#pragma once

#include "harness/init/discover.h"
#include "harness/init/program_reading.h"
#include "harness/render/renderer.h"
#include "harness/suite/suite.h"
#include "harness/validate/validator.h"

#include <map>
#include <string>
#include <vector>

namespace phongcheck {

using SwitchSetting = std::map<std::string, double>;

[[nodiscard]] std::string settingText(const SwitchSetting& setting);  // "u_Mode = 2, u_isBlinn = 1"; "" for none

struct ProgramServes {
  std::size_t program = 0;  // index in Discovery::programs
  SwitchSetting setting;
};

struct MappedStep {
  std::string step;
  ProgramServes chosen;
  bool verified = false;        // its first scene passed; else a guess from the reading
  std::string scene;            // the scene that passed
  std::vector<ProgramServes> alsoPassing;  // other programs that pass it too
};

// A light on/off flag bound by its name (u_LightOn → light[0].enabled),
// tried at 0 on a render that passed with it at 1: the image must change,
// or the flag is not that light's switch.
struct FlagCheck {
  std::string variable, quantity;
  std::string step, scene;  // the render it was tried on
  bool switchesOff = false;  // 0 changed the image
};

struct ProgramVerdicts {
  ProgramReading reading;
  bool judged = false;   // at least one render could be judged (pass or fail)
  std::string whyNot;    // when none could: the first reason
  std::vector<FlagCheck> flags;
};

// An input no name places, bound because one quantity of its type — or the
// neutral constant 1, for a gain the page sets — makes more steps pass in
// every scene than any other value (found by rendering, not by its name).
struct FoundBinding {
  std::string variable;
  std::string quantity;          // empty: a constant
  std::vector<double> constant;  // [set] values, when no quantity
  std::string step;              // the step that passed with it
};

struct StepMapping {
  std::vector<MappedStep> steps;          // in the ladder's order
  std::vector<ProgramVerdicts> programs;  // one per Discovery::programs
  std::vector<FoundBinding> bindings;     // the manifest's [bind] lines
};

// Settings tried per program: the switches' combinations beyond it are not drawn.
inline constexpr std::size_t kSettingsPerProgram = 27;
// Whole-step checks one program's binding search may make (values × steps).
inline constexpr std::size_t kBindingChecksPerProgram = 96;

[[nodiscard]] StepMapping mapSteps(const Discovery& found, const Suite& suite, Validator& validator, Renderer* renderer);

}  // namespace phongcheck
