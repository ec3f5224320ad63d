// `phongcheck init`, last part: the starting phongcheck.toml. Each step says
// how it was decided: "# verified: passes STEP (SCENE) with SETTING" when a
// render passed, "# guessed: …" when only the static reading spoke. The
// inputs no convention names are listed under [bind] for the user to fill.
#pragma once

#include "harness/init/discover.h"
#include "harness/init/step_mapping.h"
#include "harness/suite/suite.h"

#include <string>

namespace phongcheck {

class Validator;

[[nodiscard]] std::string manifestText(const Discovery& found, const StepMapping& mapping, const Suite& suite, Validator& validator);

// What init prints: each program, what it computes and the steps it serves.
[[nodiscard]] std::string initListing(const Discovery& found, const StepMapping& mapping);

}  // namespace phongcheck
