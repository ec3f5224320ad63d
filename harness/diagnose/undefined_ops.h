// Undefined operations, watched in the very program that is checked. GLSL
// ES leaves pow of a negative base, normalize of a zero vector, sqrt of a
// negative, log of a non-positive and division by zero undefined; a real
// GPU may show NaN where llvmpipe's max(NaN, 0) = 0 hides it. So every such
// operation of both stages is wrapped in a function that raises its own
// flag when its operands make the result undefined, and the flags travel
// out in the alpha channel of the same draw: no extra program, no extra
// draw, and the RGB the compare sees is untouched.
//
// Alpha encoding, always written by the watched program (never guessed
// from the student's alpha): a = 4·flags + (alpha was 1 ? 1 : 2). Flags are
// bits, vertex-shader operations first; a vertex flag reaches a pixel
// through a varying, so it marks the pixels of a triangle with a vertex
// where the operation was undefined (interpolation would carry the NaN
// across the whole triangle).
#pragma once

#include "harness/compare/compare.h"
#include "harness/core/float_image.h"
#include "harness/diagnose/finding.h"
#include "harness/source/shader_source.h"
#include "harness/validate/validator.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace phongcheck {

// At most this many operations are watched in one draw (fp32 holds
// 4·2^20 + 2 exactly); any after them, in source order, are not.
inline constexpr int kMaxWatchedOperations = 20;

struct WatchedOperation {
  Stage stage = Stage::Fragment;
  UndefinedOpKind kind = UndefinedOpKind::Pow;
  SourceLine where;      // the user's file and line
  std::string text;      // "pow(dot(R, V), u_Shiny)", "… / d"
  std::string hiddenBy;  // the built-in its result goes straight into, if one that drops NaN ("max")
};

struct WatchedProgram {
  std::string vertexText;    // the prepared texts with the operations wrapped; same lines
  std::string fragmentText;
  std::vector<WatchedOperation> operations;  // bit i of the flags is operations[i]
};

// Empty when there is nothing to watch, or the shaders' shape is not one
// this can rewrite safely (an operation made by a macro, no known colour
// output): then the program is checked as it is, unwatched.
[[nodiscard]] std::optional<WatchedProgram> watchUndefinedOperations(const ValidationResult& validated);

// Takes the flags out of a watched draw's alpha channel, per pixel (image
// order), and puts back an alpha of 1 or of 0 (for "was not 1"), so the
// compare counts alpha as it would for the unwatched program.
[[nodiscard]] std::vector<std::uint32_t> takeUndefinedFlags(FloatImage& image);

// A watched operation undefined at some compared pixels of one scene.
struct UndefinedUse {
  int operation = 0;  // index into WatchedProgram::operations
  int pixels = 0;     // compared pixels where it was undefined (for a vertex-shader one: pixels of a triangle with such a vertex)
  int shown = 0;      // of those, the ones whose colour shows NaN or Inf
  // Of those, the ones whose (finite) colour fails the compare: a fact, not a
  // cause (another mistake may make the same pixels wrong), so "the image
  // does not show it" is said only where none fails.
  int wrong = 0;
  int x = 0, y = 0;   // the first (image coordinates)
};

// `flags` from takeUndefinedFlags; only the pixels the compare compared count.
[[nodiscard]] std::vector<UndefinedUse> undefinedUses(const std::vector<std::uint32_t>& flags, const Comparison& comparison,
                                                      const FloatImage& image, std::size_t operations);

// "pow(dot(R, V), u_Shiny) at a.frag:22 has a negative base … at 14230 of 40213 pixels compared; …"
[[nodiscard]] std::string undefinedSentence(const WatchedProgram& program, const std::vector<UndefinedUse>& uses,
                                            int comparedPixels);

// One proven finding per operation (the flag is the render that isolates it).
[[nodiscard]] std::vector<Finding> undefinedFindings(const WatchedProgram& program, const std::vector<UndefinedUse>& uses,
                                                     const std::string& scene);

// What an operation does wrong, and the fix, in the lecture's words.
[[nodiscard]] std::string undefinedBecause(UndefinedOpKind kind);
[[nodiscard]] std::string undefinedFix(UndefinedOpKind kind);

}  // namespace phongcheck
