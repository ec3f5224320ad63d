// `phongcheck init`: find the shader programs in a folder or file — .vert,
// .frag and .glsl files, strings in JavaScript, script tags in HTML — pair
// each vertex stage with its fragment stage, guess from what the code
// computes which steps of the ladder it can serve, and write a starting
// phongcheck.toml in which every guess is a comment the user can check.
#pragma once

#include "harness/source/shader_source.h"
#include "harness/suite/suite.h"

#include <filesystem>
#include <string>
#include <vector>

namespace phongcheck {

struct FoundStage {
  std::string ref;  // as a manifest names it, relative to the folder: "ProjC.js:VBObox1.VERT_SRC"
  int line = 0;     // where it starts
  ShaderSource source;
};

struct StepGuess {
  std::string step;
  std::string set;  // a mode-switch setting, as TOML: "{ u_isBlinn = 1 }", or ""
};

struct FoundProgram {
  FoundStage vertex, fragment;
  std::string looksLike;         // in the lecture's terms
  std::vector<StepGuess> steps;  // best first
  std::string modeSwitch;        // a uniform choosing the model, set per step
};

struct Discovery {
  std::vector<FoundProgram> programs;
  std::vector<std::string> unpaired;  // stages without a partner
  std::vector<std::string> skipped;   // files it would have read, and why it did not
};

[[nodiscard]] Discovery discoverPrograms(const std::filesystem::path& folderOrFile, const std::filesystem::path& folder);
class Validator;
// `validator` reflects each program, to list the inputs no convention names.
[[nodiscard]] std::string manifestFor(const Discovery& found, const Suite& suite, Validator& validator);

}  // namespace phongcheck
