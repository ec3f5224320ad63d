// Compiler logs (glslang's and Mesa's) turned into diagnostics at the user's
// file and line. Pure text handling: no compiler headers.
//
//   glslang:  "ERROR: shader:12: 'u_Kd' : undeclared identifier"
//             → file.frag:11:8: error: 'u_Kd' : undeclared identifier
//             (line 12 of the compiled text is user line 11 when a
//              `#version 100` line was inserted; glslang 12 prints no
//              column, so it is the quoted token's place in that line)
//   Mesa:     "0:12(8): error: `u_Kd' undeclared"
//             → file.frag:11:8: error: `u_Kd' undeclared
#pragma once

#include "harness/core/diagnostic.h"
#include "harness/source/shader_source.h"

#include <string>
#include <vector>

namespace phongcheck {

[[nodiscard]] std::vector<Diagnostic> parseGlslangLog(const std::string& log, const PreparedSource& source);
[[nodiscard]] std::vector<Diagnostic> parseMesaLog(const std::string& log, const PreparedSource& source);

// The user's line declaring `name` as a varying/uniform/attribute/in/out,
// 0 if none (glslang's AST keeps no place for a global's declaration).
[[nodiscard]] int declarationLine(const PreparedSource& source, const std::string& name);

// 1-based column of `token` in `line` as a whole word, else of the first
// non-blank character, else 1.
[[nodiscard]] int columnOf(const std::string& line, const std::string& token);

}  // namespace phongcheck
