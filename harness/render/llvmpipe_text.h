// The fragment shader as llvmpipe is given it. llvmpipe evaluates a
// fragment shader's `mediump int` (the default) in 16 bits, so a loop
// counter of 32,768 or more wraps and the loop never ends as written (a
// bound of 40000 ran no iteration); a desktop browser's ints are 32-bit.
// Every int is drawn highp: `precision highp int;` before the first
// declaration, on its line (after every directive, so that #extension still
// comes first, and every line keeps its number), and each `mediump`/`lowp`
// int type spelled `highp`. Floats are made fp32 elsewhere (GALLIUM_OVERRIDE_CPU_CAPS).
#pragma once

#include <string>

namespace phongcheck {

[[nodiscard]] std::string withHighpInts(const std::string& fragmentText);

}  // namespace phongcheck
