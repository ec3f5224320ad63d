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

struct ProgramVerdicts {
  ProgramReading reading;
  bool judged = false;   // at least one render could be judged (pass or fail)
  std::string whyNot;    // when none could: the first reason
};

struct StepMapping {
  std::vector<MappedStep> steps;          // in the ladder's order
  std::vector<ProgramVerdicts> programs;  // one per Discovery::programs
};

// Settings tried per program: the switches' combinations beyond it are not drawn.
inline constexpr std::size_t kSettingsPerProgram = 8;

[[nodiscard]] StepMapping mapSteps(const Discovery& found, const Suite& suite, Validator& validator, Renderer* renderer);

}  // namespace phongcheck
