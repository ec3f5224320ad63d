#include "harness/init/discover.h"

#include "harness/core/ascii.h"
#include "harness/source/js_lexer.h"
#include "harness/source/read_source.h"
#include "harness/source/script_extract.h"
#include "harness/validate/validator.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

namespace phongcheck {
namespace {

namespace fs = std::filesystem;

bool isVertex(const std::string& text) { return text.find("gl_Position") != std::string::npos; }

bool isShaderFile(const std::string& ext) {
  static const std::set<std::string> kinds{".vert", ".frag", ".glsl", ".vs", ".fs", ".vsh", ".fsh"};
  return kinds.count(ext) > 0;
}

// Folders that hold someone else's code or build output.
bool skippedFolder(const std::string& name) {
  static const std::set<std::string> names{"node_modules", "bower_components", "build", "dist"};
  return name.empty() || name[0] == '.' || names.count(asciiLower(name)) > 0;
}

// A bundle a tool wrote: one long line, or lines of thousands of characters.
bool minified(const std::string& text) {
  if (text.size() < 4096) return false;
  const auto lines = std::count(text.begin(), text.end(), '\n') + 1;
  return text.size() / std::size_t(lines) > 500;
}

// The name with its stage marks taken out: "LambertVS" and "LambertFS" → "lambert",
// "VERT_SRC" and "FRAG_SRC" → "_src", "vert" and "frag" → "".
std::string stem(std::string name) {
  name = asciiLower(std::move(name));
  for (const char* mark : {"vertex", "fragment", "vshader", "fshader", "vert", "frag", "vsh", "fsh", "vs", "fs"}) {
    if (const auto at = name.find(mark); at != std::string::npos) {
      name.erase(at, std::string(mark).size());
      break;
    }
  }
  return name;
}

// How often `word` occurs in `text` as a whole identifier.
std::size_t wordCount(std::string_view text, std::string_view word) {
  std::size_t n = 0;
  const auto identifierChar = isJsIdentifierChar;  // the names are looked for in scripts
  for (std::size_t at = text.find(word); at != std::string_view::npos; at = text.find(word, at + 1)) {
    const bool startsWord = at == 0 || !identifierChar(text[at - 1]);
    const bool endsWord = at + word.size() == text.size() || !identifierChar(text[at + word.size()]);
    n += startsWord && endsWord;
  }
  return n;
}

// A name written the way macros are: upper case, digits and _, at least one
// letter, and none of the compiler's own (GL_…, __…).
bool macroStyle(const std::string& name) {
  if (name.size() < 2 || name.starts_with("GL_") || name.starts_with("__")) return false;
  return std::all_of(name.begin(), name.end(), [](char c) { return std::isupper(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_'; }) &&
         std::any_of(name.begin(), name.end(), [](char c) { return std::isupper(static_cast<unsigned char>(c)); });
}

// The identifiers the compiler calls undeclared: "'NUM_POINT_LIGHTS' : undeclared identifier".
std::set<std::string> undeclared(const std::vector<Diagnostic>& diagnostics) {
  std::set<std::string> names;
  for (const auto& d : diagnostics) {
    if (d.severity != Severity::Error || d.message.find("undeclared identifier") == std::string::npos) continue;
    const auto open = d.message.find('\''), close = d.message.find('\'', open + 1);
    if (open != std::string::npos && close != std::string::npos) names.insert(d.message.substr(open + 1, close - open - 1));
  }
  return names;
}

// The scripts of the project, and how often each name occurs in them
// outside the shader texts taken out of them: the page's own code.
struct Pages {
  struct Script {
    std::string file, text, shaderTexts;
  };
  std::vector<Script> scripts;
  [[nodiscard]] std::string mentioning(const std::string& name) const {
    for (const auto& s : scripts)
      if (wordCount(s.text, name) > wordCount(s.shaderTexts, name)) return s.file;
    return {};
  }
};

struct StageAt {
  std::string group;  // which stages may pair: a folder, an owner, a file
  std::string stem;
  FoundStage found;
};

}  // namespace

Discovery discoverPrograms(const fs::path& target, const fs::path& folder, Validator& validator, const MacroChoice& macroValue) {
  Discovery out;
  Pages pages;
  std::vector<fs::path> files;
  std::error_code ec;
  if (fs::is_directory(target, ec)) {
    // Errors (a loop of links, a folder it may not read) end the walk with a note, never a throw.
    auto it = fs::recursive_directory_iterator(target, fs::directory_options::skip_permission_denied, ec);
    for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      const std::string name = it->path().filename().string();
      std::error_code kind;
      if (it->is_directory(kind)) {
        if (skippedFolder(name)) {
          it.disable_recursion_pending();
          if (name[0] != '.')
            out.skipped.push_back(fs::relative(it->path(), folder).generic_string() + "/: not read (by its name, a library or build output folder)");
        }
      } else if (it->is_regular_file(kind)) {
        files.push_back(it->path());
      }
    }
    if (ec) out.skipped.push_back(target.string() + ": the folder walk stopped: " + ec.message());
  } else {
    files.push_back(target);
  }
  std::sort(files.begin(), files.end());
  std::vector<StageAt> stages;
  for (const auto& path : files) {
    const std::string ext = asciiLower(path.extension().string());
    const std::string rel = fs::relative(path, folder).generic_string();
    const bool script = ext == ".js" || ext == ".mjs", html = ext == ".html" || ext == ".htm";
    const bool shader = isShaderFile(ext);
    if (!script && !html && !shader) continue;
    auto read = readShaderFile(path);
    if (!read.error.empty()) {
      out.skipped.push_back(rel + ": not read: " + (read.errorFile.empty() ? read.error.substr(read.error.find(": ") + 2) : read.error));
      continue;
    }
    if (shader) {
      read.source.file = rel;
      const bool vertex = isVertex(read.source.text);
      stages.push_back({fs::path(rel).parent_path().generic_string(), stem(path.stem().string()), {rel, 1, read.source, vertex}});
      continue;
    }
    if (script && minified(read.source.text)) {
      out.skipped.push_back(rel + ": not read: its lines average over 500 characters, as a minified bundle's do (point init at the sources it was built from)");
      continue;
    }
    const auto found = script ? findShadersInJavaScript(rel, read.source.text) : findShadersInHtml(rel, read.source.text);
    Pages::Script page{rel, read.source.text, {}};
    for (const auto& f : found) page.shaderTexts += f.source.text + "\n";
    pages.scripts.push_back(std::move(page));
    for (const auto& f : found) {
      const std::string ref = rel + (script ? ":" : "#") + f.selector;
      // The name that says the stage: the variable, or the function that returns it.
      std::string name = f.selector.substr(0, f.selector.find('#'));
      if (name.ends_with(".return")) name.resize(name.size() - 7);
      else if (const auto dot = name.find('.'); dot != std::string::npos) name = name.substr(dot + 1);
      stages.push_back({rel + "|" + f.owner, stem(name), {ref, f.line, f.source, isVertex(f.source.text)}});
    }
  }
  out.stages = int(stages.size());

  std::vector<bool> used(stages.size(), false);
  std::map<std::pair<std::string, std::string>, std::size_t> byTexts;  // (vertex, fragment) text → program
  struct Linking {
    bool links = false;
    std::set<std::string> undeclared;
  };
  std::map<std::pair<std::string, std::string>, Linking> linksByText;
  std::size_t validations = 0;
  bool pairingCut = false;
  for (std::size_t v = 0; v < stages.size() && !pairingCut; ++v) {
    if (!stages[v].found.vertex) continue;
    // Each fragment stage that links with this one: as written, or with the page's macros defined in both.
    struct Partner {
      std::size_t f;
      std::vector<PageMacro> macros;
      ShaderPair linked;
    };
    std::vector<Partner> partners;
    for (std::size_t f = 0; f < stages.size(); ++f) {
      if (stages[f].found.vertex || stages[f].group != stages[v].group) continue;
      ShaderPair pair{stages[v].found.source, stages[f].found.source};
      // The same two texts link or not wherever they sit: validated once (a page of
      // a thousand copies of one program costs one validation, not a million).
      const auto textKey = std::pair{pair.vertex.text, pair.fragment.text};
      auto known = linksByText.find(textKey);
      if (known == linksByText.end()) {
        if (validations == kMostPairValidations) {
          pairingCut = true;
          break;
        }
        ++validations;
        const auto linked = validator.validate(pair);
        known = linksByText.emplace(textKey, Linking{linked.ok(), undeclared(linked.diagnostics)}).first;
      }
      if (known->second.links) {
        partners.push_back({f, {}, std::move(pair)});
        continue;
      }
      // Undeclared names the page's JavaScript mentions: defined, the pair may link.
      std::vector<PageMacro> macros;
      std::vector<Define> defines;
      for (const auto& name : known->second.undeclared) {
        if (const std::string page = macroStyle(name) ? pages.mentioning(name) : ""; !page.empty()) {
          macros.push_back({{name, macroValue.value}, page, macroValue.why});
          defines.push_back(macros.back().define);
        }
      }
      if (macros.empty()) continue;
      ShaderPair defined{withDefines(pair.vertex, defines), withDefines(pair.fragment, defines)};
      if (validator.validate(defined).ok()) partners.push_back({f, std::move(macros), std::move(defined)});
    }
    const bool sameStem = std::any_of(partners.begin(), partners.end(), [&](const Partner& p) { return stages[p.f].stem == stages[v].stem; });
    for (auto& [f, macros, linked] : partners) {
      if (sameStem && stages[f].stem != stages[v].stem) continue;
      used[v] = used[f] = true;
      const auto key = std::pair{stages[v].found.source.text, stages[f].found.source.text};
      if (const auto copy = byTexts.find(key); copy != byTexts.end()) {
        out.programs[copy->second].copies.push_back({stages[v].found.ref, stages[f].found.ref});
        continue;
      }
      byTexts[key] = out.programs.size();
      FoundProgram program{stages[v].found, stages[f].found, std::move(macros), {}};
      program.vertex.source = std::move(linked.vertex);  // what linked, the page's macros in it
      program.fragment.source = std::move(linked.fragment);
      out.programs.push_back(std::move(program));
    }
  }
  if (pairingCut)
    out.skipped.push_back("pairing stopped after " + std::to_string(kMostPairValidations) + " different vertex + fragment pairs were tried (" +
                          std::to_string(out.stages) + " stages): point init at the files of one project");
  for (std::size_t i = 0; i < stages.size(); ++i) {
    if (used[i]) continue;
    out.unpaired.push_back(stages[i].found.ref + (stages[i].found.vertex ? " (vertex): no fragment shader beside it links with it"
                                                                         : " (fragment): no vertex shader beside it links with it"));
  }
  return out;
}

}  // namespace phongcheck
