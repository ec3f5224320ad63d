#include "harness/submission/discover.h"

#include "harness/bind/conventions.h"
#include "harness/bind/quantity.h"
#include "harness/source/read_source.h"
#include "harness/source/script_extract.h"
#include "harness/validate/validator.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace phongcheck {
namespace {

namespace fs = std::filesystem;

bool isVertex(const std::string& text) { return text.find("gl_Position") != std::string::npos; }

std::string extensionOf(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

// "VBObox1.VERT_SRC" and "VBObox1.FRAG_SRC" pair by owner; "VSHADER_SOURCE"
// and "FSHADER_SOURCE" by the name with its stage letters taken out.
std::string pairingKey(const std::string& file, const std::string& selector) {
  std::string key = selector;
  if (const auto dot = key.find('.'); dot != std::string::npos) return file + "|" + key.substr(0, dot);
  for (const char* stage : {"VERT", "FRAG", "VSHADER", "FSHADER", "vertex", "fragment", "Vertex", "Fragment", "VS", "FS", "vs", "fs"}) {
    if (const auto at = key.find(stage); at != std::string::npos) key.erase(at, std::string(stage).size());
  }
  return file + "|" + key;
}

bool has(const std::string& text, const char* pattern) { return std::regex_search(text, std::regex(pattern)); }

// What the program computes, in the lecture's terms, and the steps that ask for it.
void classify(FoundProgram& p) {
  const std::string& vs = p.vertex.source.text;
  const std::string& fs = p.fragment.source.text;
  const bool perPixel = has(fs, R"(dot\s*\()");
  const std::string& lit = perPixel ? fs : vs;
  const std::string all = vs + fs;
  const bool lighting = has(lit, R"(dot\s*\()");
  const bool specular = has(lit, R"(pow\s*\()");
  const bool blinn = has(lit, R"(normalize\s*\(\s*\w+\s*\+\s*\w+\s*\))") || has(lit, R"([Hh]alf)");
  const bool phong = has(lit, R"(reflect\s*\()") || has(lit, R"(2\.0\s*\*\s*dot)");
  const bool ambient = has(all, R"((amb|Ka\b|u_Ia\b|AmbientLight|ambientProduct))");
  const bool emissive = has(all, R"((emit|Ke\b|emissive))");
  const bool attenuated = has(lit, R"(\b(att|Att|attenuation)\w*)");
  // A second light in use (index 1 read), or an array of lights declared with two or more.
  const bool twoLights = has(all, R"((\w+\s*\[\s*1\s*\]\s*\.|u_Lamp1\w|uniform\s+\w+\s+\w*[Ll](amp|ight)\w*\s*\[\s*[2-8]\s*\]))");
  std::smatch modeSwitch;
  const bool switched = std::regex_search(all, modeSwitch, std::regex(R"(uniform\s+(?:int|bool|float)\s+(\w*(?:[Bb]linn|[Mm]ode)\w*))"));
  const std::string switchName = switched ? modeSwitch[1].str() : "";
  p.modeSwitch = switchName;
  if (!lighting) {
    p.looksLike = "surface normals as colours";
    p.steps = {{"1-normals", ""}};
    return;
  }
  if (!perPixel) {
    p.looksLike = std::string("Gouraud (per-vertex) lighting: ") + (specular ? "diffuse, ambient and Phong specular" : ambient ? "diffuse and ambient" : "diffuse");
    // A later shader of the family passes the earlier steps (neutral values).
    if (specular) p.steps.push_back({"3-specular", ""});
    if (specular || ambient) p.steps.push_back({"3-ambient", ""});
    p.steps.push_back({"3-diffuse", ""});
    return;
  }
  p.looksLike = "Phong (per-pixel) shading";
  if (twoLights) p.steps.push_back({"5-two-lights", ""});
  if (attenuated) p.steps.push_back({"5-att-opengl", ""});
  if (emissive) p.steps.push_back({"5-emissive", switched && blinn && phong ? "{ " + switchName + " = 0 }" : ""});
  if (specular && blinn && phong && switched) {
    p.looksLike += " with a Phong / Blinn-Phong switch (" + switchName + ")";
    p.steps.push_back({"4-phong-specular", "{ " + switchName + " = 0 }"});
    p.steps.push_back({"4-blinn-phong", "{ " + switchName + " = 1 }"});
  } else if (specular && blinn) {
    p.looksLike += " with Blinn-Phong specular";
    p.steps.push_back({"4-blinn-phong", ""});
  } else if (specular) {
    p.looksLike += " with Phong specular";
    p.steps.push_back({"4-phong-specular", ""});
  }
  p.steps.push_back({"4-phong-diffuse", switched ? "{ " + switchName + " = 0 }" : ""});
}

void addStage(std::vector<std::pair<std::string, FoundStage>>& stages, const std::string& key, FoundStage stage) {
  stages.emplace_back(key, std::move(stage));
}

}  // namespace

Discovery discoverPrograms(const fs::path& target, const fs::path& folder) {
  Discovery out;
  std::vector<fs::path> files;
  std::error_code ec;
  if (fs::is_directory(target, ec)) {
    // Errors (a loop of links, a folder it may not read) end the walk with a note, never a throw.
    auto it = fs::recursive_directory_iterator(target, fs::directory_options::skip_permission_denied, ec);
    for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      const std::string name = it->path().filename().string();
      std::error_code kind;
      if (it->is_directory(kind) && (name == "node_modules" || name[0] == '.' || it.depth() >= 3)) it.disable_recursion_pending();
      else if (it->is_regular_file(kind)) files.push_back(it->path());
    }
    if (ec) out.skipped.push_back(target.string() + ": the folder walk stopped: " + ec.message());
  } else {
    files.push_back(target);
  }
  std::sort(files.begin(), files.end());
  std::vector<std::pair<std::string, FoundStage>> stages;  // pairing key → stage
  for (const auto& path : files) {
    const std::string ext = extensionOf(path);
    const std::string rel = fs::relative(path, folder).generic_string();
    const bool script = ext == ".js" || ext == ".mjs", html = ext == ".html" || ext == ".htm";
    const bool shader = ext == ".vert" || ext == ".frag" || ext == ".glsl" || ext == ".vs" || ext == ".fs";
    if (!script && !html && !shader) continue;
    auto read = readShaderFile(path);
    if (!read.error.empty()) {
      out.skipped.push_back(rel + ": not read: " + (read.errorFile.empty() ? read.error.substr(read.error.find(": ") + 2) : read.error));
      continue;
    }
    if (shader) {
      read.source.file = rel;
      addStage(stages, (path.parent_path() / path.stem()).string(), {rel, 1, read.source});
      continue;
    }
    const auto found = script ? findShadersInJavaScript(rel, read.source.text) : findShadersInHtml(rel, read.source.text);
    for (const auto& f : found) {
      const std::string ref = rel + (script ? ":" : "#") + f.selector;
      addStage(stages, script ? pairingKey(rel, f.selector) : rel, {ref, f.line, f.source});
    }
  }
  std::vector<bool> used(stages.size(), false);
  for (std::size_t i = 0; i < stages.size(); ++i) {
    if (used[i] || !isVertex(stages[i].second.source.text)) continue;
    for (std::size_t j = 0; j < stages.size(); ++j) {
      if (used[j] || j == i || stages[j].first != stages[i].first || isVertex(stages[j].second.source.text)) continue;
      FoundProgram p{stages[i].second, stages[j].second, {}, {}};
      classify(p);
      out.programs.push_back(std::move(p));
      used[i] = used[j] = true;
      break;
    }
  }
  for (std::size_t i = 0; i < stages.size(); ++i)
    if (!used[i]) out.unpaired.push_back(stages[i].second.ref);
  return out;
}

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

}  // namespace

std::string manifestFor(const Discovery& found, const Suite& suite, Validator& validator) {
  std::ostringstream out;
  out << "# Written by `phongcheck init`: every step below is a guess from what the\n"
         "# code computes. Check each one, delete what does not apply, then run\n"
         "# `phongcheck run` on this folder. `phongcheck steps` lists the ladder.\n";
  std::set<std::string> mapped;
  std::map<std::string, std::string> unplaced;    // variable → comment
  std::map<std::string, std::string> recognised;  // variable → quantity
  for (const auto& p : found.programs) {
    out << "\n# " << p.vertex.ref << " + " << p.fragment.ref << ": looks like " << p.looksLike << "\n";
    for (const auto& guess : p.steps) {
      if (!suite.find(guess.step)) continue;
      const bool taken = !mapped.insert(guess.step).second;
      const std::string c = taken ? "# " : "";
      if (taken) out << "# (" << guess.step << " is mapped above already)\n";
      out << "\n" << c << "[step." << tomlString(guess.step) << "]\n" << c << "vertex = " << tomlString(p.vertex.ref) << "\n" << c
          << "fragment = " << tomlString(p.fragment.ref) << "\n";
      if (!guess.set.empty()) out << c << "set = " << guess.set << "\n";
    }
    const auto validated = validator.validate({p.vertex.source, p.fragment.source});
    for (const auto* list : {&validated.interface.attributes, &validated.interface.uniforms}) {
      for (const auto& v : *list) {
        if (const auto q = conventionalQuantity(v.name)) {
          recognised[v.name] = quantityName(*q);
          continue;
        }
        if (unplaced.count(v.name) || v.name == p.modeSwitch) continue;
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
  for (const auto& [name, comment] : unplaced) out << "# " << tomlString(name) << " = \"\"   # " << comment << " (a mode switch? set it per step instead)\n";
  for (const auto& u : found.unpaired) out << "\n# found without a partner stage: " << u << "\n";
  return out.str();
}

}  // namespace phongcheck
