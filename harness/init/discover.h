// `phongcheck init`, first part: find the shader stages in a folder or file
// — shader files at any depth (.vert .frag .glsl .vs .fs .vsh .fsh), strings
// in JavaScript, x-shader script tags in HTML — and pair them into the
// programs worth trying. Stages pair by interface: a fragment shader pairs
// with a vertex shader of the same folder (shader files), owner (JS
// VBObox2) or file (JS at top level, HTML) when the two link (glslang).
// Where a vertex shader has a linking partner with the same stem once the
// stage marks are taken out (vert.glsl + frag.glsl, LambertVS + LambertFS),
// only those pair.
#pragma once

#include "harness/source/shader_source.h"

#include <filesystem>
#include <string>
#include <vector>

namespace phongcheck {

class Validator;

struct FoundStage {
  std::string ref;  // as a manifest names it, relative to the folder: "ProjC.js:VBObox1.VERT_SRC"
  int line = 0;     // where it starts
  ShaderSource source;
  bool vertex = false;
};

struct FoundProgram {
  FoundStage vertex, fragment;
  struct Copy {
    std::string vertex, fragment;  // refs, as FoundStage::ref
  };
  std::vector<Copy> copies;  // other pairs with the same two texts
};

struct Discovery {
  std::vector<FoundProgram> programs;
  std::vector<std::string> unpaired;  // stages without a partner, and why
  std::vector<std::string> skipped;   // files or folders it did not read, and why
  int stages = 0;                     // stages found
};

[[nodiscard]] Discovery discoverPrograms(const std::filesystem::path& folderOrFile, const std::filesystem::path& folder,
                                         Validator& validator);

}  // namespace phongcheck
