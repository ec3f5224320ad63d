#include "harness/submission/manifest.h"

#include "harness/bind/quantity.h"
#include "harness/source/read_source.h"
#include "harness/source/script_extract.h"
#include "harness/suite/toml_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <optional>

namespace phongcheck {
namespace {

namespace fs = std::filesystem;
using toml_reader::Reader;

// Whether `child` lies inside `folder` once links are followed; a path that
// cannot be resolved (a loop of links, a name too long) says why in `why`.
bool inside(const fs::path& child, const fs::path& folder, std::string& why) {
  std::error_code ec;
  const auto c = fs::weakly_canonical(child, ec);
  if (ec) {
    why = ec.message();
    return false;
  }
  const auto f = fs::weakly_canonical(folder, ec);
  if (ec) {
    why = ec.message();
    return false;
  }
  auto [fi, ci] = std::mismatch(f.begin(), f.end(), c.begin(), c.end());
  return fi == f.end();
}

// "gouraud.vert", or "ProjC.js:VSHADER_SOURCE" (a variable in a script).
SourceRef readSourceRef(Reader& r, const toml::node* node, const char* key, const fs::path& directory) {
  SourceRef ref;
  if (!node) return ref;
  ref.shown = r.string(node, "");
  if (ref.shown.empty()) {
    r.error(node, std::string(key) + " must name a shader file");
    return ref;
  }
  const auto split = splitSourceRef(ref.shown);
  const std::string path = split.path;
  ref.selector = split.selector;
  ref.shownFile = split.path;
  if (fs::path(path).is_absolute()) {
    r.error(node, std::string(key) + " '" + ref.shown + "': use a path relative to the manifest's folder");
    return ref;
  }
  ref.file = fs::absolute(directory / path).lexically_normal();
  std::string why;
  std::error_code ec;
  const bool within = inside(ref.file, directory, why);
  if (!why.empty()) {
    r.error(node, std::string(key) + " '" + ref.shown + "': " + why);
  } else if (!within) {
    r.error(node, std::string(key) + " '" + ref.shown + "' is outside the manifest's folder; keep the submission's files inside it");
  } else if (const auto st = fs::status(ref.file, ec); ec && ec != std::errc::no_such_file_or_directory) {
    r.error(node, std::string(key) + " '" + ref.shown + "': " + ec.message());
  } else if (st.type() == fs::file_type::directory) {
    r.error(node, std::string(key) + " '" + ref.shown + "' is a folder; name a shader file");
  } else if (st.type() != fs::file_type::regular && st.type() != fs::file_type::not_found) {
    r.error(node, std::string(key) + " '" + ref.shown + "' is not a regular file (a pipe or a device?)");
  } else if (st.type() == fs::file_type::not_found) {
    r.error(node, std::string(key) + " '" + ref.shown + "': no such file in " + directory.string());
  } else if (!ref.selector.empty()) {
    if (auto problem = selectorProblem(path, ref.selector); !problem.empty()) r.error(node, std::string(key) + ": " + problem);
  }
  return ref;
}

std::map<std::string, std::vector<double>> readConstants(Reader& r, const toml::table& table) {
  std::map<std::string, std::vector<double>> out;
  for (const auto& [key, node] : table) {
    std::vector<double> values;
    if (const auto* b = node.as_boolean()) values.push_back(b->get() ? 1.0 : 0.0);
    else if (node.is_number()) values.push_back(r.number(&node, 0.0));
    else if (const auto* a = node.as_array(); a && !a->empty() && a->size() <= 16) {
      for (const auto& item : *a) values.push_back(r.number(&item, 0.0));
    } else {
      r.error(&node, "set " + std::string(key.str()) + ": a number, true/false, or a list of up to 16 numbers");
      continue;
    }
    out[std::string(key.str())] = values;
  }
  return out;
}

bool macroName(std::string_view name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
  return std::all_of(name.begin(), name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

// A value as GLSL reads it: 2, 2.0 (a TOML float keeps its point), true, or a string's text.
std::optional<std::string> macroValue(const toml::node& node) {
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* f = node.as_floating_point()) {
    std::string text = fmt::format("{}", f->get());
    if (text.find_first_of(".e") == std::string::npos) text += ".0";
    if (text.find_first_of("ni") != std::string::npos) return std::nullopt;  // nan, inf: no GLSL literal
    return text;
  }
  if (const auto* b = node.as_boolean()) return std::string(b->get() ? "true" : "false");
  if (const auto* t = node.as_string()) {
    const std::string& text = t->get();
    if (text.empty() || text.size() > 200 || text.find_first_of("\r\n\\") != std::string::npos) return std::nullopt;
    return text;
  }
  return std::nullopt;
}

// `defines` over `base`: a name given again takes the new value.
std::vector<Define> readDefines(Reader& r, const toml::node* node, std::vector<Define> base) {
  const auto* table = node ? node->as_table() : nullptr;
  if (node && !table) r.error(node, "defines is a table of NAME = value (a number, true/false, or a string of one line)");
  static const toml::table kNone;  // iterated in place: a copy would lose the source lines (see the steps below)
  for (const auto& [key, value] : table ? *table : kNone) {
    const std::string name(key.str());
    const auto text = macroValue(value);
    if (!macroName(name)) {
      r.error(&value, "defines: '" + name + "' is not a macro name (letters, digits and _)");
    } else if (!text) {
      r.error(&value, "defines " + name + ": a number, true/false, or a string of one line");
    } else {
      std::erase_if(base, [&](const Define& d) { return d.name == name; });
      base.push_back({name, *text});
    }
  }
  return base;
}

// [webgl]: the page's context version, the extensions it enables, and the
// device limits a course targets instead of WebGL's guaranteed minimums.
WebglTarget readWebgl(Reader& r, const toml::node* node) {
  WebglTarget target;
  if (!node) return target;
  const auto* table = node->as_table();
  if (!table) {
    r.error(node, "[webgl] is a table: version = 1 or 2, extensions = [\"OES_standard_derivatives\"], max_varying_vectors = 8, …");
    return target;
  }
  r.allowOnly(*table, {"version", "extensions", "max_varying_vectors", "max_vertex_uniform_vectors", "max_fragment_uniform_vectors",
                       "max_vertex_attribs"});
  if (const auto* version = table->get("version")) {
    const auto* v = version->as_integer();
    if (!v || (v->get() != 1 && v->get() != 2)) r.error(version, "[webgl] version is 1 (GLSL ES 1.00 only) or 2 (a WebGL 2 context: GLSL ES 3.00 too)");
    else target.webgl = int(v->get());
  }
  const std::vector<std::string> known = shaderExtensionNames();
  if (const auto* extensions = table->get("extensions")) {
    for (const auto& name : r.strings(extensions)) {
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        const auto guesses = closestNames(name, known, 1);
        std::string all;
        for (const auto& k : known) all += (all.empty() ? "" : ", ") + k;
        r.error(extensions, "[webgl] extensions: '" + name + "' is no WebGL 1 extension a shader uses" +
                                (guesses.empty() ? "" : " (did you mean '" + guesses.front() + "'?)") + "; those are " + all);
      } else {
        target.extensions.push_back(name);
      }
    }
  }
  for (const auto& limitKey : kWebglLimitKeys) {
    const auto* limit = table->get(limitKey.key);
    if (!limit) continue;
    const auto* n = limit->as_integer();
    const std::string problem = setWebglLimit(target.limits, limitKey.key, n ? n->get() : -1);  // -1: not a whole number
    if (!problem.empty()) r.error(limit, "[webgl] " + problem);
  }
  return target;
}

}  // namespace

const ManifestStep* Manifest::find(const std::string& id) const {
  auto it = std::find_if(steps.begin(), steps.end(), [&](const ManifestStep& s) { return s.id == id; });
  return it == steps.end() ? nullptr : &*it;
}

ManifestOrError loadManifest(const fs::path& path, const Suite& suite, const fs::path& sourcesIn) {
  ManifestOrError out;
  Manifest& m = out.manifest;
  m.file = fs::is_directory(path) ? path / kManifestName : path;
  m.file = fs::absolute(m.file).lexically_normal();
  m.directory = sourcesIn.empty() ? m.file.parent_path() : fs::absolute(sourcesIn).lexically_normal();
  Reader r(m.file.string());
  if (!fs::is_regular_file(m.file)) {
    out.errors.push_back({m.file.string(), 0, 0, Severity::Error,
                          fs::is_directory(path) ? "no phongcheck.toml in this folder; `phongcheck init FOLDER` writes a starting one (the README shows the format)"
                                                 : "no such manifest file",
                          "phongcheck"});
    return out;
  }
  const auto root = r.parseFile(m.file);
  if (!root) {
    out.errors = r.errors();
    return out;
  }
  r.allowOnly(*root, {"step", "bind", "set", "defines", "webgl"});
  m.webgl = readWebgl(r, root->get("webgl"));
  if (const auto* bind = root->get("bind")) {
    if (const auto* t = bind->as_table()) {
      for (const auto& [name, node] : *t) {
        const std::string quantity = r.string(&node, "");
        if (!parseQuantity(quantity)) {
          const auto guesses = closestNames(quantity, allQuantityNames(), 1);
          r.error(&node, "[bind] " + std::string(name.str()) + ": unknown quantity '" + quantity + "'" +
                             (guesses.empty() ? "" : " (did you mean '" + guesses.front() + "'?)"));
        }
        m.bindings[std::string(name.str())] = quantity;
        m.inputNameLines.try_emplace(std::string(name.str()), int(node.source().begin.line));
      }
    } else {
      r.error(bind, "[bind] is a table of NAME = \"quantity\"");
    }
  }
  const auto noteLines = [&m](const toml::table& set) {
    for (const auto& [name, node] : set) m.inputNameLines.try_emplace(std::string(name.str()), int(node.source().begin.line));
  };
  if (const auto* set = root->get_as<toml::table>("set")) {
    m.constants = readConstants(r, *set);
    noteLines(*set);
  }
  m.defines = readDefines(r, root->get("defines"), {});
  if (const auto* steps = root->get("step")) {
    const auto* t = steps->as_table();
    if (!t) r.error(steps, "write each step as [step.\"ID\"]");
    static const toml::table kNone;
    // Iterated in place: `t ? *t : toml::table{}` copied the table, and
    // toml++ drops source regions on copy, so errors inside a step lost their line.
    for (const auto& [id, node] : t ? *t : kNone) {
      const auto* st = node.as_table();
      if (!st) {
        r.error(&node, "[step.\"" + std::string(id.str()) + "\"] must be a table with vertex and fragment");
        continue;
      }
      if (!suite.find(std::string(id.str()))) {
        const auto guesses = closestNames(id.str(), suite.ids(), 1);
        r.error(&node, "unknown step '" + std::string(id.str()) + "'" +
                           (guesses.empty() ? "" : " (did you mean '" + guesses.front() + "'?)") + "; `phongcheck steps` lists them");
        continue;
      }
      r.allowOnly(*st, {"vertex", "fragment", "set", "defines"});
      ManifestStep step;
      step.id = std::string(id.str());
      if (!st->get("vertex") || !st->get("fragment")) r.error(&node, "step '" + step.id + "' needs both vertex and fragment");
      step.vertex = readSourceRef(r, st->get("vertex"), "vertex", m.directory);
      step.fragment = readSourceRef(r, st->get("fragment"), "fragment", m.directory);
      step.constants = m.constants;
      if (const auto* set = st->get_as<toml::table>("set")) {
        for (auto& [name, values] : readConstants(r, *set)) step.constants[name] = values;
        noteLines(*set);
      }
      step.defines = readDefines(r, st->get("defines"), m.defines);
      m.steps.push_back(std::move(step));
    }
  }
  if (m.steps.empty() && r.errors().empty()) r.error(root.get(), "the manifest maps no step; add [step.\"1-normals\"] with vertex and fragment");
  out.errors = r.errors();
  return out;
}

}  // namespace phongcheck
