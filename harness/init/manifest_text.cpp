#include "harness/init/manifest_text.h"

#include "harness/bind/conventions.h"
#include "harness/bind/quantity.h"
#include "harness/validate/validator.h"

#include <fmt/format.h>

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
  return "put in by the page's JavaScript: " + names + "; the value is init's choice, the most lights a ladder scene has";
}

std::string pairName(const FoundProgram& p) { return p.vertex.ref + " + " + p.fragment.ref; }

std::string servesText(const Discovery& found, const ProgramServes& s) {
  const std::string setting = settingText(s.setting);
  return pairName(found.programs[s.program]) + (setting.empty() ? "" : " with " + setting);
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
    if (!mapping.programs[i].judged && !mapping.programs[i].whyNot.empty())
      out << "    not drawn: " << mapping.programs[i].whyNot << "\n";
    for (const auto& c : p.copies) out << "    the same texts: " << c.vertex << " + " << c.fragment << "\n";
  }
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
  for (const auto& p : found.programs) {
    const auto validated = validator.validate({p.vertex.source, p.fragment.source});
    for (const auto* list : {&validated.interface.attributes, &validated.interface.uniforms}) {
      for (const auto& v : *list) {
        if (const auto q = conventionalQuantity(v.name)) {
          recognised[v.name] = quantityName(*q);
          continue;
        }
        if (unplaced.count(v.name) || switches.count(v.name)) continue;
        const auto guesses = closestNames(v.name, allQuantityNames(), 2);
        std::string hint;
        for (const auto& g : guesses) hint += (hint.empty() ? "" : " or ") + g;
        unplaced[v.name] = std::string(glslTypeName(v.type)) + (hint.empty() ? "" : "; perhaps " + hint);
      }
    }
  }
  out << "\n[bind]\n";
  out << "# Recognised by convention (uncomment a line to bind a name differently):\n";
  for (const auto& [name, quantity] : recognised) out << "# " << tomlString(name) << " = " << tomlString(quantity) << "\n";
  if (unplaced.empty()) out << "# every input is named by a convention phongcheck knows\n";
  else out << "# Not recognised: give each the quantity it holds (`phongcheck steps --quantities`):\n";
  for (const auto& [name, comment] : unplaced) out << "# " << tomlString(name) << " = \"\"   # " << comment << "\n";
  for (const auto& u : found.unpaired) out << "\n# found without a partner stage: " << u << "\n";
  return out.str();
}

}  // namespace phongcheck
