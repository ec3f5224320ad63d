// One diagnostic format for the whole tool, made in one place:
//   file:line:col: error: message
// so editors and CI annotate it. Line and column are the user's own (1-based;
// 0 when unknown).
#pragma once

#include <string>
#include <vector>

namespace phongcheck {

enum class Severity { Error, Warning, Note };

struct Diagnostic {
  std::string file;
  int line = 0;
  int column = 0;
  Severity severity = Severity::Error;
  std::string message;
  std::string origin;  // who said it: "glslang", "mesa", "phongcheck"
};

[[nodiscard]] std::string severityName(Severity severity);
[[nodiscard]] std::string formatDiagnostic(const Diagnostic& d);
[[nodiscard]] bool hasErrors(const std::vector<Diagnostic>& diagnostics);

}  // namespace phongcheck
