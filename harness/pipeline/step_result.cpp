#include "harness/pipeline/step_result.h"

#include <fmt/format.h>

#include <algorithm>

namespace phongcheck {

std::string formatValues(const std::vector<double>& v, int decimals) {
  std::string s = v.size() > 1 ? "(" : "";
  for (std::size_t i = 0; i < v.size(); ++i) s += fmt::format("{}{:.{}f}", i ? ", " : "", v[i], decimals);
  return s + (v.size() > 1 ? ")" : "");
}

namespace {

// The reference's names for a direction before it is made unit (reference/intermediates.cpp).
bool isBeforeNormalising(const std::string& equals) {
  for (const char* name : {"L + V", "light − P", "eye − P"})
    if (equals.rfind(name, 0) == 0) return true;
  return false;
}

}  // namespace

std::string Divergence::sentence() const {
  std::string s = fmt::format("probed at ({}, {}):", x, y);
  for (const auto& v : variables) {
    if (!v.sameAs.empty()) {
      s += fmt::format(" {} (line {}) = {}, which {} already holds: a mix-up? the first value that diverges", v.name, v.line, v.equals, v.sameAs);
    } else if (!v.equals.empty()) {
      s += fmt::format(" {} = {};", v.name, v.equals);
    } else {
      s += fmt::format(" {} (line {}) = {} equals none of the reference's quantities", v.name, v.line, formatValues(v.value));
      if (!v.closest.empty()) s += fmt::format(" (nearest: {} = {})", v.closest, formatValues(v.closestValue));
      s += " — the first value that diverges";
      // A value held with the opposite sign passes for right (L from the
      // light, used consistently); where this line's result still diverges,
      // that sign is the first suspect.
      for (const auto& earlier : variables) {
        const auto flipped = earlier.equals.find(kOppositeSign);
        if (flipped == std::string::npos) continue;
        s += fmt::format("; {} holds {}: check whether line {} needs that sign", earlier.name, earlier.equals.substr(0, flipped), v.line);
        break;
      }
      // Likewise a vector held before normalising (H = L + V) that this
      // line reads: right as a step towards the unit one, wrong where it is
      // used as that.
      for (const auto& earlier : variables) {
        if (!isBeforeNormalising(earlier.equals) || std::find(v.reads.begin(), v.reads.end(), earlier.name) == v.reads.end()) continue;
        s += fmt::format("; {} holds {}, not yet normalised: check whether line {} needs it unit", earlier.name, earlier.equals, v.line);
        break;
      }
      if (v.suspectLine > 0)
        s += fmt::format("; it reads {} = {}, which equals none of the reference's quantities as the vertex shader hands them on: check "
                         "{}:{}, where it is written",
                         v.suspectVarying, formatValues(v.suspectValue), v.suspectFile, v.suspectLine);
      if (v.lostToLine > 0)
        s += fmt::format("; line {} declares another `{}` inside a block, and what that one is given never reaches this one", v.lostToLine,
                         v.name);
    }
  }
  return s;
}


Status worstOf(const std::vector<SceneResult>& scenes) {
  Status s = Status::Skipped;
  for (const auto& scene : scenes) s = worse(s, scene.status);
  return s;
}

Status worstOf(const std::vector<StepResult>& steps) {
  Status s = Status::Pass;
  for (const auto& step : steps) s = worse(s, step.status);
  return s;
}

}  // namespace phongcheck
