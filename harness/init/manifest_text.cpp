#include "harness/init/manifest_text.h"

#include "harness/init/webgl_version.h"

#include "harness/bind/binding_plan.h"
#include "harness/bind/quantity.h"
#include "harness/validate/validator.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

namespace phongcheck {
namespace {

// A TOML basic string: quotes, backslashes and control characters escaped
// (a file name may hold any of them).
std::string tomlString(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\', out += c;
    else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) out += fmt::format("\\u{:04X}", static_cast<unsigned char>(c));
    else out += c;
  }
  return out + "\"";
}

std::string tomlKey(const std::string& name) {
  for (const char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') return tomlString(name);
  return name;
}

std::string tomlSetting(const SwitchSetting& setting) {
  std::string out;
  for (const auto& [name, value] : setting) out += (out.empty() ? "" : ", ") + tomlKey(name) + fmt::format(" = {:g}", value);
  return "{ " + out + " }";
}

std::string tomlDefines(const std::vector<PageMacro>& macros) {
  std::string out;
  for (const auto& m : macros) out += (out.empty() ? "" : ", ") + tomlKey(m.define.name) + " = " + m.define.value;
  return "{ " + out + " }";
}

// Where each macro's evidence is, and that the value is init's choice.
std::string macrosNote(const std::vector<PageMacro>& macros) {
  std::string names;
  for (const auto& m : macros) names += (names.empty() ? "" : ", ") + m.define.name + " (named in " + m.mentionedIn + ")";
  return "put in by the page's JavaScript: " + names + "; the value is init's choice, " + macros.front().valueWhy;
}

std::string flagNote(const FlagCheck& f) {
  if (f.switchesOff) return "verified: at 0 the render of " + f.step + " (" + f.scene + ") changes, so it switches that light";
  return "bound by its name only: at 0 the render of " + f.step + " (" + f.scene + ") does not change; check what it switches";
}

// 1, 1, 1 — a [set] constant's values as written in the listing and the manifest.
std::string valuesText(const std::vector<double>& values) {
  std::string out;
  for (const double v : values) out += (out.empty() ? "" : ", ") + fmt::format("{:g}", v);
  return out;
}

std::string renderingEvidence(const FoundBinding& b) {
  return b.step + " passes in every scene with it, and no other value of its type passes as many steps";
}

std::string pairName(const FoundProgram& p) { return p.vertex.ref + " + " + p.fragment.ref; }

std::string servesText(const Discovery& found, const ProgramServes& s) {
  const std::string setting = settingText(s.setting);
  return pairName(found.programs[s.program]) + (setting.empty() ? "" : " with " + setting);
}

// The [webgl] table, where the mapped programs need one: a WebGL 2 context
// for GLSL ES 3.00, and limits past WebGL's guaranteed minimums, raised to
// what the shaders use (init pairs and draws them at the device's limits,
// as the student's browser does; which device a course targets is a guess).
std::string webglTable(const Discovery& found, const StepMapping& mapping, Validator& validator) {
  bool webgl2 = false;
  WebglLimits needed;  // the guaranteed minimums, raised to what a mapped program uses
  std::set<std::size_t> programs;
  for (const auto& m : mapping.steps) programs.insert(m.chosen.program);
  for (const std::size_t i : programs) {
    const auto& p = found.programs[i];
    webgl2 = webgl2 || isGlslEs300(p.vertex.source) || isGlslEs300(p.fragment.source);
    const WebglLimits uses = validator.validate({p.vertex.source, p.fragment.source}).uses;
    for (const auto& [key, field] : kWebglLimitKeys) needed.*field = std::max(needed.*field, uses.*field);
  }
  std::string table;
  if (webgl2) table += "# read from the shaders: they are GLSL ES 3.00 (#version 300 es), which only a WebGL 2 context compiles\nversion = 2\n";
  const WebglLimits guaranteed;
  for (const auto& [key, field] : kWebglLimitKeys) {
    if (needed.*field <= guaranteed.*field) continue;
    table += fmt::format("{} = {}   # guessed: what the shaders use; WebGL guarantees {}, desktop browsers give more, a device with only {} "
                         "would not link them (delete the line to hold the project to that)\n",
                         key, needed.*field, guaranteed.*field, guaranteed.*field);
  }
  return table.empty() ? "" : "\n[webgl]\n" + table;
}

}  // namespace

std::string initListing(const Discovery& found, const StepMapping& mapping) {
  std::ostringstream out;
  for (std::size_t i = 0; i < found.programs.size(); ++i) {
    const auto& p = found.programs[i];
    out << p.vertex.ref << " (line " << p.vertex.line << ") + " << p.fragment.ref << " (line " << p.fragment.line << ")\n";
    out << "    read from its code: " << mapping.programs[i].reading.describe() << "\n";
    if (!p.macros.empty()) out << "    defines " << tomlDefines(p.macros) << ": " << macrosNote(p.macros) << "\n";
    std::string steps;
    for (const auto& m : mapping.steps) {
      if (m.chosen.program != i) continue;
      const std::string setting = settingText(m.chosen.setting);
      steps += " " + m.step + (setting.empty() ? "" : " (" + setting + ")") + (m.verified ? "" : " (guessed)");
    }
    out << "    serves:" << (steps.empty() ? " no step" : steps) << "\n";
    for (const auto& f : mapping.programs[i].flags) out << "    " << f.variable << " = " << f.quantity << ": " << flagNote(f) << "\n";
    if (!mapping.programs[i].judged && !mapping.programs[i].whyNot.empty())
      out << "    not drawn: " << mapping.programs[i].whyNot << "\n";
    for (const auto& c : p.copies) out << "    the same texts: " << c.vertex << " + " << c.fragment << "\n";
  }
  for (const auto& b : mapping.bindings)
    out << (b.quantity.empty() ? "set by rendering: " + b.variable + " = " + valuesText(b.constant) : "bound by rendering: " + b.variable + " = " + b.quantity)
        << " (" << renderingEvidence(b) << ")\n";
  for (const auto& u : found.unpaired) out << u << "\n";
  for (const auto& s : found.skipped) out << s << "\n";
  return out.str();
}

std::string manifestText(const Discovery& found, const StepMapping& mapping, const Suite& suite, Validator& validator) {
  std::ostringstream out;
  out << "# Written by `phongcheck init`. A step marked \"verified\" passed its first\n"
         "# scene when init drew it; one marked \"guessed\" could not be drawn and\n"
         "# comes only from what was read from its code: check those. Then run\n"
         "# `phongcheck run` on this folder. `phongcheck steps` lists the ladder.\n";
  for (std::size_t i = 0; i < found.programs.size(); ++i)
    out << "#\n# " << pairName(found.programs[i]) << ":\n#   read from its code: " << mapping.programs[i].reading.describe() << "\n";
  out << webglTable(found, mapping, validator);
  for (const auto& m : mapping.steps) {
    if (!suite.find(m.step)) continue;
    const auto& p = found.programs[m.chosen.program];
    const std::string setting = settingText(m.chosen.setting);
    out << "\n";
    if (m.verified) out << "# verified: passes " << m.step << " (" << m.scene << ")" << (setting.empty() ? "" : " with " + setting) << "\n";
    else out << "# guessed: no render of this program could be judged (" << mapping.programs[m.chosen.program].whyNot
             << "); what was read from its code allows this step, nothing more\n";
    out << "[step." << tomlString(m.step) << "]\n"
        << "vertex = " << tomlString(p.vertex.ref) << "\n"
        << "fragment = " << tomlString(p.fragment.ref) << "\n";
    if (!m.chosen.setting.empty()) out << "set = " << tomlSetting(m.chosen.setting) << "\n";
    if (!p.macros.empty()) out << "defines = " << tomlDefines(p.macros) << "   # " << macrosNote(p.macros) << "\n";
    for (const auto& also : m.alsoPassing) out << "# also passes: " << servesText(found, also) << "\n";
  }
  std::set<std::string> switches;
  for (const auto& v : mapping.programs)
    for (const auto& s : v.reading.switches) switches.insert(s.name);
  std::map<std::string, std::string> unplaced;    // variable → comment
  std::map<std::string, std::string> recognised;  // variable → quantity
  std::map<std::string, FlagCheck> flags;         // variable → what 0 did
  std::map<std::string, const FoundBinding*> byRendering;
  for (const auto& b : mapping.bindings) byRendering[b.variable] = &b;
  for (const auto& v : mapping.programs)
    for (const auto& f : v.flags) flags.try_emplace(f.variable, f);
  for (const auto& p : found.programs) {
    const auto validated = validator.validate({p.vertex.source, p.fragment.source});
    const ProgramConventions conventions = conventionsOf(validated.interface);
    for (const auto* list : {&validated.interface.attributes, &validated.interface.uniforms}) {
      const bool attribute = list == &validated.interface.attributes;
      for (const auto& v : *list) {
        if (byRendering.count(v.name)) continue;  // its line is above, with the evidence
        if (const auto q = conventions.quantity(v.name)) {
          recognised[v.name] = quantityName(*q);
          continue;
        }
        if (unplaced.count(v.name) || switches.count(v.name)) continue;
        // Of the quantities its type can hold: the closest names, or all of them when few.
        const auto candidates = quantityNamesFor(v.type, attribute);
        const auto guesses = closestNames(v.name, candidates, 2);
        std::string hint;
        for (const auto& g : guesses.empty() && candidates.size() <= 10 ? candidates : guesses) hint += (hint.empty() ? "" : ", ") + g;
        unplaced[v.name] = std::string(glslTypeName(v.type)) + (hint.empty() ? "" : (guesses.empty() ? "; one of " : "; perhaps ") + hint);
      }
    }
  }
  const bool anyConstant = std::any_of(mapping.bindings.begin(), mapping.bindings.end(), [](const FoundBinding& b) { return b.quantity.empty(); });
  if (anyConstant) out << "\n[set]\n";
  for (const auto& [name, b] : byRendering) {
    if (!b->quantity.empty()) continue;
    const std::string values = valuesText(b->constant);
    out << tomlString(name) << " = " << (b->constant.size() == 1 ? values : "[" + values + "]")
        << "   # found by rendering, not by its name: " << renderingEvidence(*b) << "\n";
  }
  out << "\n[bind]\n";
  for (const auto& [name, b] : byRendering)
    if (!b->quantity.empty())
      out << tomlString(name) << " = " << tomlString(b->quantity) << "   # found by rendering, not by its name: " << renderingEvidence(*b) << "\n";
  out << "# Recognised by convention (uncomment a line to bind a name differently):\n";
  for (const auto& [name, quantity] : recognised) {
    out << "# " << tomlString(name) << " = " << tomlString(quantity);
    if (const auto f = flags.find(name); f != flags.end()) out << "   # " << flagNote(f->second);
    out << "\n";
  }
  if (unplaced.empty()) out << (byRendering.empty() ? "# every input is named by a convention phongcheck knows\n"
                                                    : "# every other input is named by a convention phongcheck knows\n");
  else out << "# Not recognised: give each the quantity it holds (`phongcheck steps --quantities`):\n";
  for (const auto& [name, comment] : unplaced) out << "# " << tomlString(name) << " = \"\"   # " << comment << "\n";
  for (const auto& u : found.unpaired) out << "\n# found without a partner stage: " << u << "\n";
  return out.str();
}

}  // namespace phongcheck
