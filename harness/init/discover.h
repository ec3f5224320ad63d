// `phongcheck init`, first part: find the shader stages in a folder or file
// — shader files at any depth (.vert .frag .glsl .vs .fs .vsh .fsh), strings
// in JavaScript, x-shader script tags in HTML — and pair them into the
// programs worth trying. Stages pair by interface: a fragment shader pairs
// with a vertex shader of the same folder (shader files), owner (JS
// VBObox2) or file (JS at top level, HTML) when the two link (glslang).
// Where a vertex shader has a linking partner with the same stem once the
// stage marks are taken out (vert.glsl + frag.glsl, LambertVS + LambertFS),
// only those pair. A pair that links once its page macros are defined is
// a program with those defines.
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

// A macro the page's JavaScript puts into a shader before compiling: a
// token the compiler calls undeclared, upper case, that a script of the
// project names outside any shader text.
// What init defines a page macro as, and why that value (the manifest says both).
struct MacroChoice {
  std::string value, why;
};

struct PageMacro {
  Define define;            // with the value init chose
  std::string mentionedIn;  // the script that names it
  std::string valueWhy;     // MacroChoice::why
};

struct FoundProgram {
  FoundStage vertex, fragment;  // sources with `macros` defined in them
  std::vector<PageMacro> macros;
  struct Copy {
    std::string vertex, fragment;  // refs, as FoundStage::ref
  };
  std::vector<Copy> copies;  // other pairs with the same two texts
};

// Pairing validates each different (vertex, fragment) text pair of a
// folder, owner or page once; past this many it stops and says so, so that
// a page of thousands of shaders costs init seconds, not hours.
inline constexpr std::size_t kMostPairValidations = 2000;

struct Discovery {
  std::vector<FoundProgram> programs;
  std::vector<std::string> unpaired;  // stages without a partner, and why
  std::vector<std::string> skipped;   // files or folders it did not read, and why
  int stages = 0;                     // stages found
};

[[nodiscard]] Discovery discoverPrograms(const std::filesystem::path& folderOrFile, const std::filesystem::path& folder,
                                         Validator& validator, const MacroChoice& macroValue);

}  // namespace phongcheck
