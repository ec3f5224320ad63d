#include "harness/diagnose/undefined_ops.h"

#include "harness/compare/compare.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace phongcheck {
namespace {

constexpr const char* kFlag = "pc_ubf";      // pc_ubfK: operation K's flag, a global
constexpr const char* kWrapper = "pc_ubw";   // pc_ubwK: operation K's wrapper
constexpr const char* kVarying = "pc_ubv";   // pc_ubvJ: vertex flags 4J…4J+3 on their way to the fragment shader
constexpr const char* kEmit = "pc_ubemit";   // writes the flags out at every exit of main

struct Edit {
  std::size_t at = 0;
  std::size_t erase = 0;
  std::string insert;
  int rank = 0;  // among insertions at one offset, the higher rank ends up later in the text
};

std::string applyEdits(std::string text, std::vector<Edit> edits) {
  std::sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) {
    if (a.at != b.at) return a.at > b.at;
    if ((a.erase > 0) != (b.erase > 0)) return a.erase > 0;  // a replaced name first, then what wraps it
    return a.rank > b.rank;
  });
  for (const auto& e : edits) text.replace(e.at, e.erase, e.insert);
  return text;
}

bool isVector(const std::string& type) { return type.rfind("vec", 0) == 0; }

// Per component, 1.0 where the comparison with 0 holds: `float(a < 0.0)` or `vec3(lessThan(a, vec3(0.0)))`.
std::string compareZero(const std::string& type, const std::string& a, const char* scalarOp, const char* vectorFunction) {
  if (isVector(type)) return type + "(" + vectorFunction + "(" + a + ", " + type + "(0.0)))";
  return "float(" + a + " " + scalarOp + " 0.0)";
}
std::string anyOf(const std::string& type, const std::string& perComponent) { return "dot(" + perComponent + ", " + type + "(1.0)) > 0.0"; }

// The condition under which operation `kind` on (a[, b]) of `type` is undefined.
std::string undefinedWhen(UndefinedOpKind kind, const std::string& type) {
  const auto lt = [&](const std::string& x) { return compareZero(type, x, "<", "lessThan"); };
  const auto eq = [&](const std::string& x) { return compareZero(type, x, "==", "equal"); };
  const auto le = [&](const std::string& x) { return compareZero(type, x, "<=", "lessThanEqual"); };
  switch (kind) {
    case UndefinedOpKind::Normalize: return "dot(a, a) == 0.0";
    case UndefinedOpKind::Pow: return anyOf(type, lt("a") + " + " + eq("a") + " * " + le("b"));
    case UndefinedOpKind::Sqrt: return anyOf(type, lt("a"));
    case UndefinedOpKind::InverseSqrt: case UndefinedOpKind::Log: case UndefinedOpKind::Log2: return anyOf(type, le("a"));
    case UndefinedOpKind::Division: return anyOf(type, eq("a"));
  }
  return "false";
}

bool watchable(const GlslOperation& op) {
  if (!op.name.found() || !op.operands.found() || op.operandTypes.empty()) return false;
  const std::string& t = op.operandTypes.front();
  if (t != "float" && !(isVector(t) && t.size() == 4)) return false;
  return op.kind != UndefinedOpKind::Pow || (op.operandTypes.size() == 2 && op.operandTypes[1] == t);
}

// The wrapper for operation `k`: raises its flag, then does what the student wrote.
std::string wrapperFor(const GlslOperation& op, int k) {
  const std::string p = (op.precision.empty() ? std::string("highp") : op.precision) + " ";
  const std::string& t = op.operandTypes.front();
  const std::string name = kWrapper + std::to_string(k);
  const std::string raise = "if (" + undefinedWhen(op.kind, t) + ") " + kFlag + std::to_string(k) + " = 1.0; ";
  if (op.kind == UndefinedOpKind::Division) return p + t + " " + name + "(" + p + t + " a) { " + raise + "return a; } ";
  if (op.kind == UndefinedOpKind::Pow) return p + t + " " + name + "(" + p + t + " a, " + p + t + " b) { " + raise + "return pow(a, b); } ";
  return p + t + " " + name + "(" + p + t + " a) { " + raise + "return " + undefinedOpName(op.kind) + "(a); } ";
}

// The edits that route operation `k` through its wrapper.
void wrapOperation(const GlslOperation& op, int k, std::vector<Edit>& edits) {
  const std::string name = kWrapper + std::to_string(k);
  if (op.kind == UndefinedOpKind::Division) {
    edits.push_back({op.operands.begin, 0, name + "(", 0});
    edits.push_back({op.operands.end, 0, ")", 0});
  } else {
    edits.push_back({op.name.begin, op.name.end - op.name.begin, name, 0});
  }
}

// Every exit of main runs the emit first: `return` becomes `{ emit(); return; }`, and the closing brace gets one.
bool routeExits(const GlslFacts& facts, const std::string& text, std::vector<Edit>& edits) {
  const GlslFunction* main = facts.function("main");
  if (!main || !main->body.found()) return false;
  for (const std::size_t at : facts.mainReturns) {
    const std::size_t semicolon = text.find(';', at);
    if (semicolon == std::string::npos || semicolon >= main->body.end) return false;
    edits.push_back({at, 0, std::string("{ ") + kEmit + "(); ", 0});
    edits.push_back({semicolon + 1, 0, " }", 0});
  }
  edits.push_back({main->body.end - 1, 0, std::string(" ") + kEmit + "(); ", 0});
  return true;
}

std::string textOf(const GlslOperation& op, const std::string& text) {
  std::string out = op.kind == UndefinedOpKind::Division
                        ? "… / " + text.substr(op.operands.begin, op.operands.end - op.operands.begin)
                        : text.substr(op.name.begin, op.operands.end + 1 - op.name.begin);
  for (char& c : out)
    if (c == '\n' || c == '\t') c = ' ';
  if (out.size() > 80) out = out.substr(0, 77) + "…";
  return out;
}

struct StagePlan {
  std::vector<Edit> edits;
  std::string prelude;  // globals and wrappers, before the first function
};

}  // namespace

std::optional<WatchedProgram> watchUndefinedOperations(const ValidationResult& validated) {
  WatchedProgram out;
  StagePlan vertex, fragment;
  int k = 0;
  for (Stage stage : {Stage::Vertex, Stage::Fragment}) {
    const GlslFacts& facts = stage == Stage::Vertex ? validated.vertexFacts : validated.fragmentFacts;
    const PreparedSource& source = stage == Stage::Vertex ? validated.vertex : validated.fragment;
    StagePlan& plan = stage == Stage::Vertex ? vertex : fragment;
    for (const auto& op : facts.operations) {
      if (op.dead) continue;  // its result reaches no pixel: undefined or not, it decides nothing
      if (k >= kMaxWatchedOperations) break;
      if (!watchable(op)) return std::nullopt;  // a macro made it, or a type not wrapped: do not watch half of them
      plan.prelude += std::string("highp float ") + kFlag + std::to_string(k) + " = 0.0; " + wrapperFor(op, k);
      wrapOperation(op, k, plan.edits);
      out.operations.push_back({stage, op.kind, source.map(op.line), textOf(op, source.text), op.hiddenBy});
      ++k;
    }
  }
  if (out.operations.empty()) return std::nullopt;

  int vertexCount = 0;
  for (const auto& op : out.operations) vertexCount += op.stage == Stage::Vertex;
  const int varyings = (vertexCount + 3) / 4;
  const auto varyingDeclaration = [&](bool vertexStage, int es) {
    std::string d;
    const char* storage = es == 300 ? (vertexStage ? "out" : "in") : "varying";
    for (int j = 0; j < varyings; ++j) d += std::string(storage) + " highp vec4 " + kVarying + std::to_string(j) + "; ";
    return d;
  };
  const auto flagOrZero = [&](int i) { return i < vertexCount ? kFlag + std::to_string(i) : std::string("0.0"); };

  // Vertex stage: its flags go out in varyings at every exit of main.
  std::string vertexEmit = std::string("void ") + kEmit + "() { ";
  for (int j = 0; j < varyings; ++j)
    vertexEmit += kVarying + std::to_string(j) + " = vec4(" + flagOrZero(4 * j) + ", " + flagOrZero(4 * j + 1) + ", " +
                  flagOrZero(4 * j + 2) + ", " + flagOrZero(4 * j + 3) + "); ";
  vertexEmit += "} ";
  // Fragment stage: its own flags and the vertex ones, summed as bits into alpha.
  std::string colour = validated.fragmentFacts.colourOutput;
  if (colour.empty()) {
    if (validated.fragment.esVersion != 100) return std::nullopt;
    colour = "gl_FragColor";
  }
  std::string bits = "0.0";
  for (int i = 0; i < int(out.operations.size()); ++i) {
    const std::string weight = std::to_string(1 << i) + ".0";
    if (i < vertexCount) {
      const std::string component = kVarying + std::to_string(i / 4) + "." + "xyzw"[i % 4];
      bits += " + " + weight + " * float(" + component + " > 0.0)";
    } else {
      bits += " + " + weight + " * " + kFlag + std::to_string(i);
    }
  }
  std::string fragmentEmit = std::string("void ") + kEmit + "() { highp float pc_ubbits = " + bits + "; " + colour + ".a = 4.0 * pc_ubbits + (abs(" +
                             colour + ".a - 1.0) <= " + fmt::format("{:.9g}", kAlphaOneTolerance) + " ? 1.0 : 2.0); } ";

  for (Stage stage : {Stage::Vertex, Stage::Fragment}) {
    const GlslFacts& facts = stage == Stage::Vertex ? validated.vertexFacts : validated.fragmentFacts;
    const PreparedSource& source = stage == Stage::Vertex ? validated.vertex : validated.fragment;
    StagePlan& plan = stage == Stage::Vertex ? vertex : fragment;
    if (facts.functions.empty() || !facts.functions.front().definition.found()) return std::nullopt;
    const GlslFunction* main = facts.function("main");
    if (!main || !main->definition.found()) return std::nullopt;
    const std::size_t first = std::min_element(facts.functions.begin(), facts.functions.end(), [](const auto& a, const auto& b) {
                                return a.definition.begin < b.definition.begin;
                              })->definition.begin;
    plan.edits.push_back({first, 0, varyingDeclaration(stage == Stage::Vertex, source.esVersion) + plan.prelude, 0});
    plan.edits.push_back({main->definition.begin, 0, stage == Stage::Vertex ? vertexEmit : fragmentEmit, 1});
    if (!routeExits(facts, source.text, plan.edits)) return std::nullopt;
  }
  out.vertexText = applyEdits(validated.vertex.text, std::move(vertex.edits));
  out.fragmentText = applyEdits(validated.fragment.text, std::move(fragment.edits));
  return out;
}

std::vector<std::uint32_t> takeUndefinedFlags(FloatImage& image) {
  std::vector<std::uint32_t> flags(std::size_t(image.width) * std::size_t(image.height), 0);
  for (std::size_t i = 0; i < flags.size(); ++i) {
    float& alpha = image.rgba[i * 4 + 3];
    // Finite and 4·bits + 1 or + 2: written by the emit. Anything else (the
    // background's clear alpha is 1 = 4·0 + 1) is left as it is.
    if (!(alpha >= 1.0f && alpha <= float(4 << kMaxWatchedOperations))) continue;
    const float bits = std::floor(alpha / 4.0f);
    const float code = alpha - 4.0f * bits;
    if (code != 1.0f && code != 2.0f) continue;
    flags[i] = std::uint32_t(bits);
    alpha = code == 1.0f ? 1.0f : 0.0f;
  }
  return flags;
}

std::vector<UndefinedUse> undefinedUses(const std::vector<std::uint32_t>& flags, const Comparison& comparison,
                                        const FloatImage& image, std::size_t operations) {
  std::vector<UndefinedUse> uses(operations);
  for (std::size_t i = 0; i < operations; ++i) uses[i].operation = int(i);
  for (std::size_t p = 0; p < flags.size() && p < comparison.verdicts.size(); ++p) {
    if (flags[p] == 0) continue;
    const PixelVerdict v = comparison.verdicts[p];
    if (v != PixelVerdict::Ok && v != PixelVerdict::Fails && v != PixelVerdict::NotANumber) continue;
    const float* rgba = &image.rgba[p * 4];
    const bool shown = !std::isfinite(rgba[0]) || !std::isfinite(rgba[1]) || !std::isfinite(rgba[2]);
    for (std::size_t i = 0; i < operations; ++i) {
      if (!(flags[p] >> i & 1u)) continue;
      if (uses[i].pixels++ == 0) uses[i].x = int(p % std::size_t(image.width)), uses[i].y = int(p / std::size_t(image.width));
      uses[i].shown += shown;
      uses[i].wrong += !shown && v == PixelVerdict::Fails;
    }
  }
  std::erase_if(uses, [](const UndefinedUse& u) { return u.pixels == 0; });
  return uses;
}

std::string undefinedSentence(const WatchedProgram& program, const std::vector<UndefinedUse>& uses, int comparedPixels) {
  std::string out;
  constexpr std::size_t kNamed = 3;
  for (std::size_t i = 0; i < uses.size() && i < kNamed; ++i) {
    const UndefinedUse& u = uses[i];
    const WatchedOperation& op = program.operations[std::size_t(u.operation)];
    const std::string where = op.where.file + ":" + std::to_string(op.where.line);
    const std::string pixels = op.stage == Stage::Vertex
                                   ? fmt::format("at vertices of the triangles under {} of {} pixels compared", u.pixels, comparedPixels)
                                   : fmt::format("at {} of {} pixels compared", u.pixels, comparedPixels);
    if (i > 0) {
      out += fmt::format("; also {} at {} ({} pixels)", op.text, where, u.pixels);
      continue;
    }
    out = fmt::format("{} at {}: {} {}, first ({}, {}); GLSL ES leaves the result undefined (a GPU may show NaN)", op.text, where,
                      undefinedBecause(op.kind), pixels, u.x, u.y);
    if (u.shown > 0) out += fmt::format(" and it shows at {} of them", u.shown);
    else if (u.wrong > 0) out += fmt::format(" and {} of them fail the compare", u.wrong);
    else out += op.hiddenBy.empty() ? " and the image here does not show it" : " and " + op.hiddenBy + "(…) hides it here";
    out += ": " + undefinedFix(op.kind);
  }
  if (uses.size() > kNamed) out += fmt::format("; and {} more operations", uses.size() - kNamed);
  return out;
}

std::vector<Finding> undefinedFindings(const WatchedProgram& program, const std::vector<UndefinedUse>& uses, const std::string& scene) {
  std::vector<Finding> out;
  for (const auto& u : uses) {
    const WatchedOperation& op = program.operations[std::size_t(u.operation)];
    Finding f{finding_kind::kUndefinedOperation,
              fmt::format("{} at {}:{}: {}; GLSL ES leaves the result undefined (a GPU may show NaN){}: {}", op.text, op.where.file,
                          op.where.line, undefinedBecause(op.kind),
                          u.shown > 0   ? ""
                          : u.wrong > 0 ? fmt::format(", and {} of those pixels fail the compare", u.wrong)
                          : op.hiddenBy.empty() ? ", and the image does not show it"
                                                : ", and " + op.hiddenBy + "(…) hides it",
                          undefinedFix(op.kind)),
              op.text, Certainty::Proven, scene, op.where.file, op.where.line, u.pixels, u.pixels, {}};
    f.values.push_back({"first_pixel", {double(u.x), double(u.y)}});
    f.values.push_back({"pixels_shown", {double(u.shown)}});
    f.values.push_back({"pixels_wrong", {double(u.wrong)}});
    out.push_back(std::move(f));
  }
  return out;
}

std::string undefinedBecause(UndefinedOpKind kind) {
  switch (kind) {
    case UndefinedOpKind::Normalize: return "its argument has length zero";
    case UndefinedOpKind::Pow: return "its base is negative (or zero with an exponent ≤ 0)";
    case UndefinedOpKind::Sqrt: return "its argument is negative";
    case UndefinedOpKind::InverseSqrt: case UndefinedOpKind::Log: case UndefinedOpKind::Log2: return "its argument is ≤ 0";
    case UndefinedOpKind::Division: return "its divisor is zero";
  }
  return "it is undefined";
}

std::string undefinedFix(UndefinedOpKind kind) {
  switch (kind) {
    case UndefinedOpKind::Normalize: return "normalize only a vector that cannot be zero";
    case UndefinedOpKind::Pow: return "clamp the base, e.g. pow(max(x, 0.0), e)";
    case UndefinedOpKind::Sqrt: return "clamp the argument with max(x, 0.0)";
    case UndefinedOpKind::InverseSqrt: case UndefinedOpKind::Log: case UndefinedOpKind::Log2: return "keep the argument above 0";
    case UndefinedOpKind::Division: return "keep the divisor away from 0";
  }
  return "";
}

}  // namespace phongcheck
