// What a program computes, read from glslang's AST (validate/glsl_facts.h),
// not from patterns: in which stage it lights (dot products), whether it
// makes a highlight (pow), measures a distance, reads several lights, and
// which uniforms choose a branch with the values its own comparisons name.
// Init uses it only to decide which steps are worth a render: the render
// decides what the program serves (init/step_mapping.h).
#pragma once

#include "harness/suite/suite.h"
#include "harness/validate/validator.h"

#include <map>
#include <string>
#include <vector>

namespace phongcheck {

// A uniform the source compares with constants (`u_Mode == 2`, `u_isBlinn <
// 0.5`) or a bool: one value per distinct branch outcome, the GL default 0 first.
struct ModeSwitch {
  std::string name;
  std::vector<double> values;
};

struct ProgramReading {
  bool readsNormal = false;  // an attribute that holds the normal
  bool vertexLights = false;  // dot() in the vertex shader
  bool pixelLights = false;   // dot() in the fragment shader
  bool highlight = false;     // pow() in a stage that lights
  bool distance = false;      // length(), distance() or a division where it lights
  int lights = 0;             // distinct lights its uniforms name (0: none found)
  std::vector<ModeSwitch> switches;
  [[nodiscard]] bool lit() const { return vertexLights || pixelLights; }
  [[nodiscard]] std::string describe() const;  // "dot() in the fragment shader, pow() where it lights; switch u_Mode (0, 1, 2)"
};

[[nodiscard]] ProgramReading readProgram(const ValidationResult& validated);

// Whether a render of `step` could pass for this program: what the step's
// model asks (ladder.toml) against what the program computes. No step id here.
[[nodiscard]] bool mayServe(const ProgramReading& reading, const StepSpec& step);

// Each combination of the switches' values (the first is all defaults), at most `limit`.
[[nodiscard]] std::vector<std::map<std::string, double>> switchSettings(const ProgramReading& reading, std::size_t limit);

}  // namespace phongcheck
