// A diagnosis is a claim about the student's code, apart from the verdict
// (a measurement). Each finding says what it claims in the lecture's words,
// the evidence (the pixels it explains, the values it saw), where in the
// code when that is known, and how sure it is: proven when a render
// isolates it, likely when it is the best reading of what was measured. A
// claim without evidence is not made: right or silent.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace phongcheck {

enum class Certainty { Proven, Likely };
[[nodiscard]] const char* certaintyName(Certainty c);
[[nodiscard]] Certainty certaintyFrom(const std::string& name);

// The kinds, each made by one pass of the diagnose stage.
namespace finding_kind {
inline constexpr const char* kUndefinedOperation = "undefined-operation";  // diagnose/undefined_ops.h
inline constexpr const char* kTermFit = "term-fit";                        // diagnose/term_fit.h
inline constexpr const char* kWrongModel = "wrong-model";                  // a catalogued wrong model matches the image
inline constexpr const char* kDoesNotArrive = "does-not-arrive";           // an input that changes nothing
inline constexpr const char* kNanSource = "nan-source";                    // where a NaN the image shows was made
inline constexpr const char* kFirstUse = "first-use";                      // an attribute not as sent where first transformed
inline constexpr const char* kDivergence = "divergence";                   // the first probed variable unlike every reference quantity
inline constexpr const char* kUnsetLocal = "unset-local";                  // a local read before anything is written to it (GlslUnsetRead)
}  // namespace finding_kind

struct Finding {
  std::string kind;
  std::string claim;  // one sentence
  std::string subject;  // what it is about: a wrong model's id, an input, an operation (one finding per kind and subject)
  Certainty certainty = Certainty::Likely;
  std::string scene;  // the scene the evidence comes from
  std::string file;   // where in the student's code, when known
  int line = 0;
  int pixelsExplained = 0;  // of the scene's failing pixels, the ones this accounts for
  int pixelsFailing = 0;
  std::vector<std::pair<std::string, std::vector<double>>> values;  // what was measured, by name
  // A reading that says what the image is (a term that adds nothing, a term
  // N× the lecture's) but not which code makes it so.
  bool describesImage = false;
  // A statement named with the input of its line that is the first suspect
  // (held with the other sign, not yet normalised, a varying that is wrong
  // as handed on) or a known wrong form its value equals (normalize(L − V)):
  // it says where the code goes wrong, so it is said before a reading that
  // only describes the image.
  bool namesSuspect = false;
};

// Proven before likely; then the larger share of failing pixels explained;
// stable otherwise. Then a finding that namesSuspect goes before the first
// that only describesImage.
void orderFindings(std::vector<Finding>& findings);

// As the terminal and JUnit say it: "finding (proven, scene front): …".
[[nodiscard]] std::string findingLine(const Finding& f);

}  // namespace phongcheck
