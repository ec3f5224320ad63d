#include "harness/probe/divergence.h"

#include "harness/bind/delivery.h"
#include "harness/probe/agreement.h"
#include "harness/probe/instrument.h"
#include "harness/probe/probe_draw.h"
#include "harness/validate/glsl_text.h"
#include "reference/catalogue.h"
#include "reference/intermediates.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <functional>
#include <regex>
#include <set>
#include <string_view>

namespace phongcheck {
namespace {

std::string label(const reference::NamedValue& v) { return v.name + (v.space.empty() ? "" : " (" + v.space + ")"); }

bool isZero(const std::vector<double>& v) {
  for (double c : v)
    if (!(std::abs(c) <= kProbeAgreement)) return false;
  return true;
}

// A quantity the scene gives as it is (Ke, Ia of light 1, c1, c2, c3; the
// emissive term is Ke): a colour made from the lighting's vectors that is 0
// where only such an input is 0 (Ke at a step without emissive) is no term
// the lecture's sum has at 0 there.
bool sceneInput(const std::string& name) {
  static const std::array<std::string_view, 10> inputs{"Ke", "Ka", "Kd", "Ks", "Se", "Ia", "Id", "Is", "c1, c2, c3", "emissive"};
  return std::any_of(inputs.begin(), inputs.end(), [&](std::string_view input) {
    return name.rfind(input, 0) == 0 && (name.size() == input.size() || name.compare(input.size(), 4, " of ") == 0);
  });
}

// A per-pixel quantity of the lighting that varies over a triangle (a dot
// product, a term with N·L or a highlight in it, a sum of them, Att): worked
// out at the vertices and interpolated, it is Gouraud's, not this step's.
// Ambient and emissive do not vary, and a direction interpolated is an
// accepted variant.
bool variesOverATriangle(const reference::NamedValue& q) {
  if (!q.space.empty() || sceneInput(q.name)) return false;
  return q.name.find("diffuse") != std::string::npos || q.name.find("specular") != std::string::npos ||
         q.name.find("·") != std::string::npos || q.name.rfind("Att", 0) == 0;
}

// The name a line of code uses for an input: u_LampSet for u_LampSet[1].pos.
std::string baseName(const std::string& variable) { return variable.substr(0, variable.find_first_of("[.")); }

// Inputs that hold only lights the scene does not have (u_Lamp1Pos in a
// one-light scene): a value made from them matches no quantity of the
// scene, and that proves nothing about the code.
std::set<std::string> inputsOfAbsentLights(const BindingPlan& plan, std::size_t lightsInScene) {
  std::set<std::string> absent, present;
  for (const auto& b : plan.inputs) {
    const bool ofAbsentLight = b.quantity && infoOf(b.quantity->kind).perLight && std::size_t(b.quantity->light) >= lightsInScene;
    (ofAbsentLight ? absent : present).insert(baseName(b.variable));
  }
  for (const auto& name : present) absent.erase(name);
  return absent;
}

// The array elements that hold only lights the scene lacks (`u_LampSet[1]`
// in a one-light scene), where the array's other elements hold lights it has.
std::set<std::string> elementsOfAbsentLights(const BindingPlan& plan, std::size_t lightsInScene) {
  std::set<std::string> absent, present;
  for (const auto& b : plan.inputs) {
    const auto close = b.variable.find(']');
    if (close == std::string::npos) continue;
    const bool ofAbsentLight = b.quantity && infoOf(b.quantity->kind).perLight && std::size_t(b.quantity->light) >= lightsInScene;
    (ofAbsentLight ? absent : present).insert(b.variable.substr(0, close + 1));
  }
  for (const auto& element : present) absent.erase(element);
  return absent;
}

// Whether a line of code names any of `names` as an identifier.
bool names(const std::string& code, const std::set<std::string>& names) {
  for (std::size_t i = 0; i < code.size();) {
    if (!glsl_text::identifierChar(code[i])) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < code.size() && glsl_text::identifierChar(code[end])) ++end;
    if (names.count(code.substr(i, end - i))) return true;
    i = end;
  }
  return false;
}

// Whether a line reads `name` only as its length: length(v), dot(v, v) (a
// squared length). Such a line wants the vector before it is normalised.
bool readsOnlyAsLength(const std::string& code, const std::string& name) {
  std::string compact;
  for (const char c : code)
    if (!std::isspace(static_cast<unsigned char>(c))) compact += c;
  for (const std::string& use : {"length(" + name + ")", "dot(" + name + "," + name + ")"})
    for (auto at = compact.find(use); at != std::string::npos; at = compact.find(use, at))
      compact.replace(at, use.size(), "0.0");
  return names(code, {name}) && !names(compact, {name});
}

// Whether a line of code calls the function `name`: the name as an
// identifier, then an opening parenthesis.
bool calls(const std::string& code, const std::string& name) {
  for (std::size_t at = code.find(name); at != std::string::npos; at = code.find(name, at + 1)) {
    if (at > 0 && glsl_text::identifierChar(code[at - 1])) continue;
    std::size_t after = at + name.size();
    if (after < code.size() && glsl_text::identifierChar(code[after])) continue;
    while (after < code.size() && std::isspace(static_cast<unsigned char>(code[after]))) ++after;
    if (after < code.size() && code[after] == '(') return true;
  }
  return false;
}

// Whether a declaration gives its variable a constant (`float shine = 0.0;`,
// `vec3 sum = vec3(0.0);`): a start value, which a later line replaces.
// Probed where it is declared it matches no quantity, and that proves nothing.
bool constantInitialiser(const std::string& code) {
  const auto equals = code.find('=');
  if (equals == std::string::npos) return false;
  const auto end = code.find(';', equals);
  const std::string value = code.substr(equals + 1, end == std::string::npos ? std::string::npos : end - equals - 1);
  static const std::set<std::string> constructors{"float", "int", "vec2", "vec3", "vec4"};
  bool any = false;
  for (std::size_t i = 0; i < value.size();) {
    const char c = value[i];
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      std::size_t word = i;
      while (word < value.size() && glsl_text::identifierChar(value[word])) ++word;
      if (!constructors.count(value.substr(i, word - i))) return false;
      i = word;
      continue;
    }
    if (std::isdigit(static_cast<unsigned char>(c))) any = true;
    else if (!std::isspace(static_cast<unsigned char>(c)) && std::string_view("().,+-").find(c) == std::string_view::npos) return false;
    ++i;
  }
  return any;
}

// A reference quantity's values at a pixel near the one probed.
struct Nearby {
  int x = 0, y = 0;
  std::vector<reference::NamedValue> values;  // in the order of the probed pixel's
};
constexpr int kReach = 4;

bool isOne(const std::vector<double>& v) { return v.size() == 1 && std::abs(v[0] - 1.0) <= kProbeAgreement; }

// A probed 1 is the value of many quantities at one pixel: R·V at the
// highlight's centre, length(N) of every unit normal, Att where the
// lecture's min(1, ·) clamps it. So a 1 equals Att only where the scene's
// lights attenuate (elsewhere Att is the constant 1, no quantity at all),
// and any other quantity only where it agrees at the pixels around as well
// and changes there: a constant makes no "same as" claim (a factor that is
// 1 everywhere is not R·V, whatever R·V is at one pixel). Where no pixel
// around is on the surface, or the quantity agrees there without changing,
// nothing can be told: said as "1".
enum class OneMatch { Yes, No, Unchecked };
OneMatch sameOne(const reference::NamedValue& q, std::size_t index, const std::vector<Nearby>& nearby, const FloatImage& drawn,
                 bool attenuated) {
  if (q.name.rfind("Att", 0) == 0) return attenuated ? OneMatch::Yes : OneMatch::No;
  if (nearby.empty()) return OneMatch::Unchecked;
  double lowest = INFINITY, highest = -INFINITY;
  for (const auto& n : nearby) {
    const double there = n.values[index].value[0];
    if (!(std::abs(drawn.at(n.x, n.y)[0] - there) <= kProbeAgreement)) return OneMatch::No;
    lowest = std::min(lowest, there), highest = std::max(highest, there);
  }
  return highest - lowest > kProbeAgreement ? OneMatch::Yes : OneMatch::Unchecked;
}

// Whether the shader normalises the variable `name` (`normalize(v_Normal)`,
// `normalize(v_Position.xyz)`), from the AST's operations: then only its
// direction is what it is for.
bool normalisedIn(const GlslFacts& facts, const PreparedSource& prepared, const std::string& name) {
  return std::any_of(facts.operations.begin(), facts.operations.end(), [&](const GlslOperation& op) {
    if (op.kind != UndefinedOpKind::Normalize || !op.operands.found() || op.operands.end > prepared.text.size()) return false;
    std::string_view operand(prepared.text.data() + op.operands.begin, op.operands.end - op.operands.begin);
    while (!operand.empty() && std::isspace(static_cast<unsigned char>(operand.front()))) operand.remove_prefix(1);
    return operand.substr(0, name.size()) == name && (operand.size() == name.size() || !glsl_text::identifierChar(operand[name.size()]));
  });
}

// The components of a probed GLSL type: 4 for vec4 … 1 for float; 0 for others.
int componentsOf(const std::string& type) {
  return type == "vec4" ? 4 : type == "vec3" ? 3 : type == "vec2" ? 2 : type == "float" ? 1 : 0;
}

std::vector<double> unit(std::vector<double> v) {
  double length = 0.0;
  for (double c : v) length += c * c;
  length = std::sqrt(length);
  if (length > 0.0)
    for (double& c : v) c /= length;
  return v;
}

// Where the first diverging line of a per-pixel step reads a varying, the
// varying is probed too and set beside the reference's quantities evaluated
// at the vertices and interpolated, which is what a varying is. One that
// equals none of them (its direction, where the fragment shader normalises
// it) names the vertex shader's line that writes it as the suspect.
void suspectVaryings(ProbedVariable& first, const std::string& code, const SceneSpec& spec, const reference::Scene& scene,
                     const StepSpec& step, const ShaderPair& shaders, const ValidationResult& validated, const reference::Mesh& mesh,
                     const DrawRequest& request, int x, int y, Validator& validator, Renderer& renderer) {
  std::vector<reference::NamedValue> atVertices;
  bool evaluated = false;
  for (const auto& variable : validated.fragmentFacts.variables) {
    if (variable.storage != VariableStorage::Varying || !names(code, {variable.name})) continue;
    const int n = componentsOf(variable.type);
    if (n == 0) continue;
    const auto drawn = drawProbed(shaders, {Stage::Fragment, variable.name, first.line}, variable.type, request, validator, renderer);
    if (!drawn) continue;
    std::vector<double> value;
    for (int i = 0; i < n; ++i) value.push_back(drawn->at(x, y)[std::size_t(i)]);
    if (!evaluated) {
      evaluated = true;
      for (const auto& accepted : reference::acceptedModels(step.model, step.variants)) {
        auto values = reference::intermediatesAt(scene, mesh, accepted.model, x, y, spec.edgeBandPixels, true);
        if (!values.error.empty() || !values.covered) return;
        for (auto& v : values.values) atVertices.push_back(std::move(v));
      }
    }
    const bool point = n == 4 && std::abs(value[3] - 1.0) <= kProbeAgreement;
    const bool direction = n == 4 && std::abs(value[3]) <= kProbeAgreement;
    const std::vector<double> xyz = point || direction ? std::vector<double>(value.begin(), value.begin() + 3) : value;
    const bool onlyItsDirection = normalisedIn(validated.fragmentFacts, validated.fragment, variable.name);
    // A model-space quantity is right only where the model matrix is the
    // identity, and then equals its world twin: it proves nothing, but it
    // says what the varying holds (a normal never transformed).
    std::string onlyInModelSpace, perVertexTerm;
    const auto equalsOne = [&](const reference::NamedValue& q) {
      if (q.value.size() != xyz.size()) return false;
      if (onlyItsDirection && !q.space.empty()) {
        std::vector<double> negated = unit(q.value);
        for (double& c : negated) c = -c;
        return agrees(unit(xyz), unit(q.value)) || ((q.name == "L" || q.name == "V") && agrees(unit(xyz), negated));
      }
      return agrees(xyz, q.value);
    };
    const bool matches = std::any_of(atVertices.begin(), atVertices.end(), [&](const reference::NamedValue& q) {
      if (q.space == "model") {
        if (onlyInModelSpace.empty() && equalsOne(q)) onlyInModelSpace = q.name + " (model)";
        return false;
      }
      if (variesOverATriangle(q)) {
        if (perVertexTerm.empty() && !isZero(q.value) && equalsOne(q)) perVertexTerm = q.name;
        return false;
      }
      return equalsOne(q);
    });
    if (matches) continue;
    // Where the vertex shader writes it: its last assignment there.
    for (const auto& assignment : validated.vertexFacts.assignments)
      if (assignment.target == variable.name) {
        const SourceLine at = validated.vertex.map(assignment.line);
        first.suspectVarying = variable.name, first.suspectFile = at.file, first.suspectLine = at.line, first.suspectValue = value;
        first.suspectEquals = onlyInModelSpace;
        first.suspectPerVertex = onlyInModelSpace.empty() ? perVertexTerm : "";
      }
    if (first.suspectLine > 0) return;
  }
}

}  // namespace

std::optional<Divergence> findDivergence(const SceneSpec& spec, const reference::Scene& scene, const StepSpec& step,
                                         const ShaderPair& shaders, const BindingPlan& plan, const reference::Mesh& mesh, int x, int y,
                                         Validator& validator, Renderer& renderer) {
  if (step.model.kind == reference::ModelKind::NormalsAsColour) return std::nullopt;
  // Per vertex, the lighting lives in the vertex shader: its variables reach
  // the pixel interpolated, and so do the reference's quantities they meet.
  const bool perVertex = step.model.evaluation == reference::Evaluation::PerVertex;
  const Stage stage = perVertex ? Stage::Vertex : Stage::Fragment;
  const ShaderSource& source = perVertex ? shaders.vertex : shaders.fragment;
  // The quantities of every accepted variant: a value the student's accepted
  // reading computes (N before renormalising, a gated highlight) is right.
  // Around it, the same at a few pixels `kReach` away: where a probed
  // value is 1, it is checked there too (sameOne).
  reference::PixelIntermediates ref;
  std::vector<Nearby> nearby;
  {
    const int x0 = std::max(0, x - kReach), y0 = std::max(0, y - kReach);
    const int width = std::min(spec.scene.width - 1, x + kReach) - x0 + 1, height = std::min(spec.scene.height - 1, y + kReach) - y0 + 1;
    const std::array<std::pair<int, int>, 4> offsets{{{-kReach, 0}, {kReach, 0}, {0, -kReach}, {0, kReach}}};
    for (auto [dx, dy] : offsets)
      if (x + dx >= x0 && x + dx < x0 + width && y + dy >= y0 && y + dy < y0 + height) nearby.push_back({x + dx, y + dy, {}});
    for (const auto& accepted : reference::acceptedModels(step.model, step.variants)) {
      auto region = reference::intermediatesIn(scene, mesh, accepted.model, x0, y0, width, height, spec.edgeBandPixels, perVertex);
      auto at = [&](int px, int py) -> reference::PixelIntermediates& { return region[std::size_t((py - y0) * width + (px - x0))]; };
      if (region.size() != std::size_t(width) * height || !at(x, y).covered) return std::nullopt;
      ref.covered = true;
      for (auto& n : nearby) {
        if (n.x >= 0 && !at(n.x, n.y).covered) n.x = -1;  // off the surface: not a pixel to check at
        for (const auto& v : at(n.x < 0 ? x : n.x, n.x < 0 ? y : n.y).values) n.values.push_back(v);
      }
      for (auto& v : at(x, y).values) ref.values.push_back(std::move(v));
      for (auto& v : at(x, y).wrongForms) ref.wrongForms.push_back(std::move(v));
    }
    std::erase_if(nearby, [](const Nearby& n) { return n.x < 0; });
  }
  static const std::regex declaration(R"(\b(float|vec2|vec3|vec4)\s+([A-Za-z_]\w*)\s*=)");
  const Delivery inputs = deliver(plan, spec.scene, mesh);
  const DrawRequest request{spec.scene.width, spec.scene.height, {0.0f, 0.0f, 0.0f}, &inputs, &mesh.indices};
  struct Candidate {
    int line;
    std::string type, name, code;
  };
  std::vector<Candidate> candidates;
  const ValidationResult validated = validator.validate(shaders);  // cheap beside a draw: the facts below
  const PreparedSource& prepared = perVertex ? validated.vertex : validated.fragment;
  const GlslFacts& facts = perVertex ? validated.vertexFacts : validated.fragmentFacts;
  // A start value is worth probing only where an inner declaration of its
  // name keeps it from changing (GlslHiddenLocal): then it is the value that stays.
  std::set<std::pair<std::string, int>> keptByAHidingOne;
  for (const auto& hidden : facts.hiddenLocals) keptByAHidingOne.insert({hidden.name, prepared.map(hidden.outerLine).line});
  // A value nothing live reads reaches no pixel: however wrong, it is not why the colour is.
  std::set<std::pair<std::string, int>> dead;
  for (const auto& [name, line] : facts.deadLocals) dead.insert({name, prepared.map(line).line});
  // Variables made from lights the scene lacks, and from those: not probed.
  std::set<std::string> ofAbsentLights = inputsOfAbsentLights(plan, scene.lights.size());
  const std::set<std::string> absentElements = elementsOfAbsentLights(plan, scene.lights.size());
  // A helper's lines are probed where main first calls it, before the
  // value of the line that calls it: in the order they run.
  const std::vector<HelperLines> helpers = linesOfHelpers(source);
  std::set<std::string> expanded;
  std::function<void(const std::vector<MainLine>&)> scan = [&](const std::vector<MainLine>& lines) {
    for (const auto& [line, code] : lines) {
      for (const auto& helper : helpers)
        if (!expanded.count(helper.name) && calls(code, helper.name)) {
          expanded.insert(helper.name);
          scan(helper.lines);
        }
      std::smatch m;
      if (!std::regex_search(code, m, declaration)) continue;
      const std::string& text = code;  // clang 14 does not capture a structured binding
      if (std::any_of(absentElements.begin(), absentElements.end(), [&](const std::string& e) { return text.find(e) != std::string::npos; })) {
        ofAbsentLights.insert(m[2]);
        continue;
      }
      if (constantInitialiser(code) && !keptByAHidingOne.count({m[2], line})) continue;
      if (dead.count({m[2], line})) continue;
      if (!ofAbsentLights.empty() && names(code, ofAbsentLights)) {
        ofAbsentLights.insert(m[2]);
        continue;
      }
      candidates.push_back({line, m[1], m[2], code});
    }
  };
  scan(linesOfMain(source));
  if (candidates.empty()) return std::nullopt;
  // After the last line probed: a pixel it reaches, every earlier line in
  // straight code reaches too. A declaration in a branch, a loop or after a
  // return may be passed by (a mode the setting does not choose): its
  // probe would show whatever the pixel holds, so it is first proven reached.
  if (!probeReaches(shaders, {stage, "", candidates.back().line}, request, x, y, validator, renderer)) return std::nullopt;
  std::set<std::pair<std::string, int>> conditional;
  for (const auto& [name, line] : facts.conditionalLocals) conditional.insert({name, prepared.map(line).line});
  Divergence out{x, y, {}};
  for (const auto& [line, type, name, code] : candidates) {
    if (conditional.count({name, line}) && !probeReaches(shaders, {stage, "", line}, request, x, y, validator, renderer)) continue;
    const auto drawn = drawProbed(shaders, {stage, name, line}, type, request, validator, renderer);
    if (!drawn) continue;
    ProbedVariable v{name, source.file, line, {}, {}, {}, {}, {}};
    const int n = std::max(1, componentsOf(type));  // the declaration's types: float, vec2, vec3, vec4
    for (int i = 0; i < n; ++i) v.value.push_back(drawn->at(x, y)[std::size_t(i)]);
    // A helper's line that never ran at this pixel (the helper not called there): no value to judge.
    if (std::any_of(v.value.begin(), v.value.end(), [](double c) { return c <= kProbeNotReached / 2; })) continue;
    double nearest = INFINITY;
    // A vec4 with w = 1 is the point its xyz names, with w = 0 the direction (the course keeps P as a vec4).
    const bool homogeneous = n == 4 && (std::abs(v.value[3] - 1.0) <= kProbeAgreement || std::abs(v.value[3]) <= kProbeAgreement);
    // A vec4 with another w is a colour whose fourth channel is set apart
    // (Angel's `Kd * diffuseProduct`, its alpha made 1 at the end): its rgb
    // is compared with the colours and terms, which have no space.
    const bool colourWithAlpha = n == 4 && !homogeneous;
    const std::vector<double> xyz = n == 4 ? std::vector<double>(v.value.begin(), v.value.begin() + 3) : v.value;
    const std::string w = colourWithAlpha                          ? fmt::format(", its w {:.4f} aside", v.value[3])
                          : !homogeneous                           ? ""
                          : std::abs(v.value[3]) <= kProbeAgreement ? " with w = 0"
                                                                    : " with w = 1";
    std::vector<double> negated = xyz;
    for (double& c : negated) c = -c;
    // A point (w = 1) is named as P first where other quantities hold the
    // same numbers (on the unit sphere at the origin P is N).
    const bool point = homogeneous && std::abs(v.value[3]) > kProbeAgreement;
    std::vector<const reference::NamedValue*> order;
    for (const auto& q : ref.values) order.push_back(&q);
    if (point) std::stable_partition(order.begin(), order.end(), [](const reference::NamedValue* q) { return q->name == "P"; });
    const bool one = isOne(v.value);
    bool oneUnchecked = false;
    bool readsEarlier = false;  // a loop, not a lambda: clang 14 does not capture a structured binding
    for (const auto& earlier : out.variables) readsEarlier = readsEarlier || names(code, {earlier.name});
    // Not in a branch: a branch not taken at some of the pixel's vertices leaves its probe 0 there.
    const bool madeColourZero = n == 3 && readsEarlier && isZero(xyz) && !conditional.count({name, line});
    std::vector<std::string> alsoEquals;  // every quantity it equals, in order
    std::string mistakenAs;
    for (const auto& q : ref.wrongForms)
      if (mistakenAs.empty() && q.value.size() == xyz.size() && !(colourWithAlpha && !q.space.empty()) && !isZero(q.value) &&
          largestComponentDifference(xyz, q.value) <= kProbeAgreement)
        mistakenAs = label(q) + ", " + q.mistake;
    for (const auto* quantity : order) {
      const auto& q = *quantity;
      if (q.value.size() != xyz.size() || (colourWithAlpha && !q.space.empty())) continue;
      if (madeColourZero && sceneInput(q.name)) continue;
      const double d = largestComponentDifference(xyz, q.value);
      if (one && d <= kProbeAgreement) {
        const auto match = sameOne(q, std::size_t(quantity - ref.values.data()), nearby, *drawn, scene.anyLightAttenuates());
        if (match == OneMatch::Unchecked) oneUnchecked = true;
        if (match != OneMatch::Yes) continue;  // not this one, nor the nearest
      }
      // A zero equals every quantity that is zero at this pixel (diffuse and
      // specular in shadow alike): it is said as 0, naming none of them.
      if (d <= kProbeAgreement && v.equals.empty()) v.equals = isZero(xyz) && isZero(q.value) ? "0" + w : label(q) + w;
      if (d <= kProbeAgreement) alsoEquals.push_back(label(q) + w);
      // A vector equal to −Q is Q under the other sign convention (L from the light): consistent, not wrong.
      // Only L and V have such a convention; a negated R is reflect(L, N), a mistake.
      if ((q.name == "L" || q.name == "V") && !isZero(q.value) && v.equals.empty() && agrees(negated, q.value))
        v.equals = "−" + label(q) + w + std::string(kOppositeSign);
      // A zero quantity is never the nearest: a wrong unit vector lies within 1 of it in every component.
      if (d < nearest && !isZero(q.value)) nearest = d, v.closest = label(q), v.closestValue = q.value;
    }
    if (one && oneUnchecked && v.equals.empty()) v.equals = "1";
    // The quantity nearest a zero is only the smallest one there: no lead.
    if (!v.equals.empty() || madeColourZero) v.closest.clear(), v.closestValue.clear();
    else v.mistakenAs = mistakenAs;
    // Two variables holding one quantity is a mix-up (eyeDirection = L), unless
    // the earlier one was only a step towards it (a copy renormalised later).
    // Zeros and colours prove nothing: two accumulators still at 0, or a sum
    // that is only its ambient part on the dark side, are no mix-up. Only
    // geometric vectors (N, L, V, R, H, P: they have a space) make the claim.
    // Where the scene makes two quantities one (a headlight's L is V), the
    // value is the one no earlier variable holds yet.
    const auto heldEarlier = [&](const std::string& label) {
      return std::any_of(out.variables.begin(), out.variables.end(), [&](const ProbedVariable& e) { return e.equals == label; });
    };
    if (!v.equals.empty() && heldEarlier(v.equals))
      for (const auto& other : alsoEquals)
        if (other.find(" (") != std::string::npos && !heldEarlier(other)) {
          v.equals = other;
          break;
        }
    for (const auto& earlier : out.variables)
      if (!v.equals.empty() && !isZero(v.value) && v.equals.find(" (") != std::string::npos && earlier.equals == v.equals &&
          agrees(earlier.value, v.value))
        v.sameAs = earlier.name;
    for (const auto& earlier : out.variables)
      if (names(code, {earlier.name})) {
        v.reads.push_back(earlier.name);
        if (readsOnlyAsLength(code, earlier.name)) v.measures.push_back(earlier.name);
      }
    out.variables.push_back(std::move(v));
    if (out.firstDiverging()) break;  // the first that diverges: the ones after it inherit its error
  }
  if (out.variables.empty()) return std::nullopt;
  ProbedVariable* first = out.firstDiverging() ? &out.variables.back() : nullptr;
  const auto diverging = !first ? candidates.end() : std::find_if(candidates.begin(), candidates.end(), [&](const Candidate& c) {
    return c.line == first->line && c.name == first->name;
  });
  if (diverging == candidates.end()) return out;
  // A diverging line that calls a helper with one return: the value is made
  // there, from what the line hands it (the walk probes declarations, and a
  // helper that only returns an expression has none).
  for (const auto& helper : helpers) {
    if (!calls(diverging->code, helper.name)) continue;
    std::vector<int> returns;
    for (const auto& [line, code] : helper.lines)
      if (names(code, {"return"})) returns.push_back(line);
    if (returns.size() == 1 && returns.front() > 0) first->helperCalled = helper.name, first->helperReturnLine = returns.front();
    break;
  }
  if (!perVertex && first->sameAs.empty())
    suspectVaryings(*first, diverging->code, spec, scene, step, shaders, validated, mesh, request, x, y, validator, renderer);
  return out;
}

}  // namespace phongcheck
