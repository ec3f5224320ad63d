// What checking one step produced: its status, every diagnostic and warning,
// per-stage timings, and one result per scene. Plain data for the reports.
#pragma once

#include "harness/compare/compare.h"
#include "harness/core/diagnostic.h"
#include "harness/core/float_image.h"
#include "harness/core/status.h"
#include "harness/diagnose/finding.h"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace phongcheck {

// The divergence probe's findings (harness/probe/divergence.h): the
// student's variables at a failing pixel, each with the reference quantity
// it equals, up to the first that equals none.
// Said after the quantity a variable equals with its sign reversed ("−V (eye)").
inline constexpr std::string_view kOppositeSign = " (the opposite sign convention)";

struct ProbedVariable {
  std::string name;
  std::string file;
  int line = 0;  // the user's line of its declaration
  std::vector<double> value;
  std::string equals;   // the reference quantity it equals ("N (world)"); empty: none
  std::string sameAs;   // it equals what an earlier variable already holds: that variable (a mix-up, like V = L)
  std::string closest;  // when it equals none: the nearest of the same size, and its value
  std::vector<double> closestValue;
  // The first diverging variable's value lost to a second declaration of its
  // name inside a block (GlslHiddenLocal): that declaration's line; 0: none.
  int lostToLine = 0;
  std::vector<std::string> reads;  // the variables probed before it that its line names
  // A varying its line reads that equals none of the reference's quantities
  // as the vertex shader hands them on, and where the vertex shader writes it.
  std::string suspectVarying, suspectFile;
  int suspectLine = 0;
  std::vector<double> suspectValue;
  std::string suspectEquals;  // the one quantity it equals, in the model's own space ("N (model)"); empty: none
  // Or the lighting quantity it equals as worked out at the vertices and
  // interpolated ("specular"), in a step that asks for it per pixel; empty: none.
  std::string suspectPerVertex;
  // The helper its line calls, where that helper makes its value in one
  // return statement, and that statement's line; 0: none.
  std::string helperCalled;
  int helperReturnLine = 0;
  std::vector<std::string> measures;  // of `reads`, the ones its line reads only as their length (length(v), dot(v, v))
  std::string mistakenAs;  // when it equals none: a known wrong form it equals ("normalize(L − V) (world), H made with −V")
};

struct Divergence {
  int x = 0, y = 0;  // the pixel probed (image coordinates)
  std::vector<ProbedVariable> variables;  // in source order, up to and including the first that diverges
  [[nodiscard]] const ProbedVariable* firstDiverging() const {
    return !variables.empty() && (variables.back().equals.empty() || !variables.back().sameAs.empty()) ? &variables.back() : nullptr;
  }
  [[nodiscard]] std::string sentence() const;
  // The earlier variable the first diverging line reads that is the first
  // suspect: one held with the other sign, or one not yet normalised that it
  // reads as more than its length; null: none.
  [[nodiscard]] const ProbedVariable* oppositeSignRead(const ProbedVariable& v) const;
  [[nodiscard]] const ProbedVariable* unnormalisedRead(const ProbedVariable& v) const;
  // The sentence names such a suspect, a varying wrong as handed on, or a
  // known wrong form the first diverging value equals (Finding::namesSuspect).
  [[nodiscard]] bool namesSuspect() const;
};

// A failing scene's three images as PNG bytes, read in by the parent for
// the HTML report (never sent by a worker, never in the JSON report).
struct ScenePictures {
  std::string actualPng, expectedPng, errorPng;
  int width = 0, height = 0;
};

struct SceneResult {
  std::string name;
  Status status = Status::Error;
  std::string reason;                     // why, when not pass
  std::optional<Comparison> comparison;   // when it was drawn and compared
  double tolerance = 0.0;
  double drawMs = 0.0;
  double referenceMs = 0.0;
  double compareMs = 0.0;
  double readbackMs = 0.0;
  std::vector<std::string> artifacts;  // image files written for this scene
  std::string variant;    // the accepted variant that matched ("" for the model itself)
  std::string diagnosis;  // a hypothesis, when it failed: which wrong model the image looks like
  std::string nanSource;  // where NaN or Inf was first made, when searched (explainHiddenNan) and found
  int nanSourcePixels = 0;  // where that operation makes NaN or Inf, shown in the output or not
  std::optional<Divergence> probes;  // for the step's first failing scene, per-pixel steps
  std::optional<ScenePictures> pictures;  // with --html, for a failing scene
};

// A shader as the user sees it in their file, for the HTML report: the
// file's lines `firstLine`… that hold it (a .js file's string lines, not the
// joined text), so that every diagnostic's line is one of them.
struct CheckedSource {
  // What a page a browser still opens at once holds of one source.
  static constexpr std::size_t kMostLines = 4000, kLongestLine = 2000;
  std::string stage;  // "vertex" or "fragment"
  std::string file;   // as diagnostics name it
  int firstLine = 1;
  std::vector<std::string> lines;
  bool cut = false;   // longer than the report shows
};

struct StepTimings {
  double validateMs = 0.0;
  double compileMs = 0.0;    // Mesa compile + link
  double firstDrawMs = 0.0;  // includes the LLVM JIT of the new program
};

struct StepResult {
  std::string id;
  Status status = Status::Error;
  std::string reason;  // one line, for invalid / error / skipped
  std::vector<Diagnostic> diagnostics;
  std::vector<std::string> warnings;
  StepTimings timings;
  std::vector<SceneResult> scenes;
  std::string diagnosis;  // the first failing scene's, if any
  std::vector<Finding> findings;  // every pass's, best first (diagnose/finding.h); none for a passing step
  // Where the two shaders came from, as the manifest or command line named
  // them ("ProjC.js:VBObox2.VERT_SRC"); empty where no pair was planned.
  std::string vertexSource, fragmentSource;
  std::vector<CheckedSource> checkedSources;  // only when asked for (--html)
  // The program's active attributes and uniforms (glslang's reflection),
  // once it validated: the run checks that each name a manifest binds or
  // sets is one of some program's. The worker's answer only, like checkedSources.
  std::vector<std::string> inputsDeclared;
};

struct RunResult {
  Status status = Status::Pass;
  std::vector<StepResult> steps;
  std::string renderer;  // which GL implementation drew
  // About the submission as a whole, at the manifest's lines (a name it
  // binds that no program has); the steps' own are in each step.
  std::vector<Diagnostic> warnings;
};

[[nodiscard]] Status worstOf(const std::vector<SceneResult>& scenes);
// A probed or measured value as the reports write it: "0.5000" or "(0.1000, 0.2000)".
[[nodiscard]] std::string formatValues(const std::vector<double>& v, int decimals = 4);
[[nodiscard]] Status worstOf(const std::vector<StepResult>& steps);

}  // namespace phongcheck
