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

bool reads(const ProbedVariable& v, const ProbedVariable& earlier) {
  return std::find(v.reads.begin(), v.reads.end(), earlier.name) != v.reads.end();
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
      if (!v.closest.empty() && v.mistakenAs.empty()) s += fmt::format(" (nearest: {} = {})", v.closest, formatValues(v.closestValue));
      s += " — the first value that diverges";
      if (!v.mistakenAs.empty()) s += fmt::format("; it equals {}", v.mistakenAs);
      // A value held with the opposite sign passes for right (L from the
      // light, used consistently); where this line's result still diverges,
      // that sign is the first suspect.
      if (const auto* flipped = oppositeSignRead(v))
        s += fmt::format("; {} holds {}: check whether line {} needs that sign", flipped->name,
                         flipped->equals.substr(0, flipped->equals.find(kOppositeSign)), v.line);
      // Likewise a vector held before normalising (H = L + V) that this
      // line reads: right as a step towards the unit one, wrong where it is
      // used as that.
      if (const auto* unnormalised = unnormalisedRead(v))
        s += fmt::format("; {} holds {}, not yet normalised: check whether line {} needs it unit", unnormalised->name, unnormalised->equals, v.line);
      if (v.suspectLine > 0 && !v.suspectEquals.empty())
        s += fmt::format("; it reads {} = {}, which equals {}, in the model's own space before the model matrix, and none of the "
                         "lighting's quantities as the vertex shader hands them on: check {}:{}, where it is written",
                         v.suspectVarying, formatValues(v.suspectValue), v.suspectEquals, v.suspectFile, v.suspectLine);
      else if (v.suspectLine > 0 && !v.suspectPerVertex.empty())
        s += fmt::format("; it reads {} = {}, which equals {} worked out at the vertices and interpolated (as Gouraud shading does), "
                         "where this step asks for it per pixel: check {}:{}, where it is written",
                         v.suspectVarying, formatValues(v.suspectValue), v.suspectPerVertex, v.suspectFile, v.suspectLine);
      else if (v.suspectLine > 0)
        s += fmt::format("; it reads {} = {}, which equals none of the reference's quantities as the vertex shader hands them on: check "
                         "{}:{}, where it is written",
                         v.suspectVarying, formatValues(v.suspectValue), v.suspectFile, v.suspectLine);
      if (v.helperReturnLine > 0)
        s += fmt::format("; its value is made by {}(), in its return at line {}, from what line {} hands it: check that return",
                         v.helperCalled, v.helperReturnLine, v.line);
      if (v.lostToLine > 0)
        s += fmt::format("; line {} declares another `{}` inside a block, and what that one is given never reaches this one", v.lostToLine,
                         v.name);
    }
  }
  return s;
}

const ProbedVariable* Divergence::oppositeSignRead(const ProbedVariable& v) const {
  for (const auto& earlier : variables)
    if (&earlier != &v && earlier.equals.find(kOppositeSign) != std::string::npos && reads(v, earlier)) return &earlier;
  return nullptr;
}

const ProbedVariable* Divergence::unnormalisedRead(const ProbedVariable& v) const {
  for (const auto& earlier : variables)
    if (&earlier != &v && isBeforeNormalising(earlier.equals) && reads(v, earlier) &&
        std::find(v.measures.begin(), v.measures.end(), earlier.name) == v.measures.end())
      return &earlier;
  return nullptr;
}

bool Divergence::namesSuspect() const {
  const ProbedVariable* first = firstDiverging();
  return first && first->sameAs.empty() && (oppositeSignRead(*first) || unnormalisedRead(*first) || first->suspectLine > 0 || !first->mistakenAs.empty());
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
