#include "harness/init/program_reading.h"

#include "harness/core/ascii.h"
#include "harness/bind/binding_plan.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fmt/format.h>
#include <set>

namespace phongcheck {
namespace {

bool calls(const GlslFacts& facts, const char* name) {
  return std::find(facts.builtInsCalled.begin(), facts.builtInsCalled.end(), name) != facts.builtInsCalled.end();
}

bool divides(const GlslFacts& facts) {
  return std::any_of(facts.operations.begin(), facts.operations.end(), [](const GlslOperation& o) { return o.kind == UndefinedOpKind::Division; });
}

bool holds(const GlslComparison& c, double v) {
  if (c.op == "==") return v == c.value;
  if (c.op == "!=") return v != c.value;
  if (c.op == "<") return v < c.value;
  if (c.op == ">") return v > c.value;
  if (c.op == "<=") return v <= c.value;
  return v >= c.value;
}

// Distinct lights the uniforms name: the indices of light-like arrays
// (u_LampSet[1].pos) and the digits of flat names (u_Lamp1Pos, u_light1).
int lightsNamed(const ProgramInterface& interface, const ProgramConventions& conventions) {
  std::set<int> lights;
  for (const auto& u : interface.uniforms) {
    if (const auto q = conventions.quantity(u.name); q && infoOf(q->kind).perLight) {
      lights.insert(q->light);
      continue;
    }
    const std::string name = asciiLower(u.name);
    const auto at = std::min(name.find("lamp"), name.find("light"));
    if (at == std::string::npos) continue;
    int index = 0;
    for (std::size_t i = at; i < name.size(); ++i)
      if (std::isdigit(static_cast<unsigned char>(name[i]))) {
        index = name[i] - '0';
        break;
      }
    lights.insert(index);
  }
  return int(lights.size());
}

ModeSwitch switchOf(const std::string& name, const std::vector<GlslComparison>& tests) {
  std::vector<double> candidates{0.0, 1.0};
  for (const auto& t : tests) {
    for (const double v : {t.value, t.value - 1.0, t.value + 1.0, std::floor(t.value), std::ceil(t.value)}) candidates.push_back(v);
  }
  ModeSwitch s{name, {}};
  std::set<std::vector<bool>> outcomes;
  for (const double v : candidates) {
    std::vector<bool> outcome;
    for (const auto& t : tests) outcome.push_back(holds(t, v));
    if (outcomes.insert(outcome).second) s.values.push_back(v);
  }
  return s;
}

}  // namespace

ProgramReading readProgram(const ValidationResult& validated) {
  ProgramReading r;
  const GlslFacts& vs = validated.vertexFacts;
  const GlslFacts& fs = validated.fragmentFacts;
  r.vertexLights = calls(vs, "dot");
  r.pixelLights = calls(fs, "dot");
  r.highlight = (r.vertexLights && calls(vs, "pow")) || (r.pixelLights && calls(fs, "pow"));
  for (const GlslFacts* f : {&vs, &fs})
    r.distance = r.distance || calls(*f, "length") || calls(*f, "distance") || divides(*f);
  const ProgramConventions conventions = conventionsOf(validated.interface);
  for (const auto& a : validated.interface.attributes) {
    const auto q = conventions.quantity(a.name);
    if ((q && quantityName(*q) == "normal") || asciiLower(a.name).find("norm") != std::string::npos) r.readsNormal = true;
  }
  r.lights = lightsNamed(validated.interface, conventions);
  // Switches: the uniforms the source compares with constants, and bools.
  std::map<std::string, std::vector<GlslComparison>> tests;
  std::vector<std::string> order;
  // A varying the vertex shader sets to a uniform, and nothing else: its
  // comparisons in the fragment shader are the uniform's.
  std::map<std::string, std::set<std::string>> copies;  // varying → what is assigned to it
  for (const auto& a : vs.assignments) copies[a.target].insert(a.copiedUniform);
  for (const GlslFacts* f : {&vs, &fs}) {
    for (auto c : f->comparisons) {
      if (c.ofVarying) {
        const auto copy = copies.find(c.uniform);
        if (copy == copies.end() || copy->second.size() != 1 || copy->second.begin()->empty()) continue;
        c.uniform = *copy->second.begin();
      }
      if (!tests.count(c.uniform)) order.push_back(c.uniform);
      tests[c.uniform].push_back(c);
    }
    for (const auto& v : f->variables) {
      if (v.storage != VariableStorage::Uniform || v.type != "bool" || tests.count(v.name)) continue;
      order.push_back(v.name);
      tests[v.name].push_back({v.name, "==", 1.0, v.function, v.line});
    }
  }
  // A uniform a convention binds (u_isLightOn → light[0].enabled) gets its value from the scene.
  for (const auto& name : order)
    if (!conventions.quantity(name)) r.switches.push_back(switchOf(name, tests[name]));
  return r;
}

// What was read, not what the program does: a render decides that.
std::string ProgramReading::describe() const {
  std::string d;
  if (!lit()) d = readsNormal ? "no dot(); reads a normal attribute" : "no dot() and no attribute named as a normal";
  else {
    d = vertexLights && pixelLights ? "dot() in both stages" : vertexLights ? "dot() in the vertex shader" : "dot() in the fragment shader";
    if (highlight) d += ", pow() where it lights";
    if (distance) d += ", length(), distance() or a division";
    if (lights > 1) d += fmt::format(", uniforms naming {} lights", lights);
  }
  for (const auto& s : switches) {
    std::string values;
    for (const double v : s.values) values += (values.empty() ? "" : ", ") + fmt::format("{:g}", v);
    d += "; switch " + s.name + " (" + values + ")";
  }
  return d;
}

bool mayServe(const ProgramReading& reading, const StepSpec& step) {
  using reference::ModelKind;
  const auto& m = step.model;
  if (m.kind == ModelKind::NormalsAsColour) return reading.readsNormal && !reading.lit();
  if (m.kind == ModelKind::NDotL) return reading.lit() && !reading.highlight;
  const bool perPixel = m.evaluation == reference::Evaluation::PerPixel;
  if (!(perPixel ? reading.pixelLights : reading.vertexLights)) return false;
  if (m.lighting.specular != reference::Specular::None && !reading.highlight) return false;
  if (step.scenes.empty()) return true;
  const auto& scene = step.scenes.front().scene;
  if (scene.lights.size() > 1 && reading.lights < int(scene.lights.size())) return false;
  return !scene.anyLightAttenuates() || reading.distance;
}

std::vector<std::map<std::string, double>> switchSettings(const ProgramReading& reading, std::size_t limit) {
  std::vector<std::map<std::string, double>> settings{{}};
  for (const auto& s : reading.switches) {
    std::vector<std::map<std::string, double>> next;
    for (const double v : s.values)
      for (auto setting : settings) {
        if (next.size() >= limit) break;
        setting[s.name] = v;
        next.push_back(std::move(setting));
      }
    settings = std::move(next);
  }
  return settings;
}

}  // namespace phongcheck
