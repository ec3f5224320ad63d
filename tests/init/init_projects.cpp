// init measured on the projects of tests/init/projects/, written in the
// styles of real course code (../shared/REAL-CODE.md) with the map a right
// init gives in each project's expected.toml. For each project: discovery,
// the mapping by rendering and the manifest, as `phongcheck init` makes
// them; then every step the manifest maps right is checked whole, as
// `phongcheck run` would check it. Prints
//   programs found: X/Y; steps mapped right: A/B; steps offered: C/D; manifest lines to edit: E
// X/Y: the lighting programs found; A/B: of the steps mapped, those mapped
// to the expected program and setting; C/D: of the steps the project
// serves, those mapped at all; E: one line for each step mapped wrong, each
// step not offered, and each step mapped right that does not pass whole
// (a binding or setting to write). It fails below 100 % on any of them.
// `--verbose` says what went wrong where.
#include "harness/init/init_project.h"
#include "harness/pipeline/check_step.h"
#include "harness/render/renderer.h"
#include "harness/source/read_source.h"
#include "harness/submission/manifest.h"
#include "harness/suite/suite.h"
#include "harness/validate/validator.h"

#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace phongcheck;

namespace {

std::vector<std::string> strings(const toml::node* node) {
  std::vector<std::string> out;
  if (!node) return out;
  if (auto s = node->value<std::string>()) return {*s};
  if (const auto* a = node->as_array())
    for (const auto& v : *a)
      if (auto s = v.value<std::string>()) out.push_back(*s);
  return out;
}

std::vector<double> numbers(const toml::node* node) {
  std::vector<double> out;
  if (!node) return out;
  if (auto d = node->value<double>()) return {*d};
  if (const auto* a = node->as_array())
    for (const auto& v : *a)
      if (auto d = v.value<double>()) out.push_back(*d);
  return out;
}

struct ExpectedProgram {
  std::vector<std::string> vertex, fragment;
  bool lighting = true;
  bool is(const std::string& v, const std::string& f) const {
    return std::find(vertex.begin(), vertex.end(), v) != vertex.end() && std::find(fragment.begin(), fragment.end(), f) != fragment.end();
  }
};

struct ExpectedStep {
  std::vector<std::string> programs;
  std::map<std::string, std::vector<double>> set;  // each switch: the values that are right
};

bool programIs(const ExpectedProgram& e, const FoundProgram& p) {
  if (e.is(p.vertex.ref, p.fragment.ref)) return true;
  return std::any_of(p.copies.begin(), p.copies.end(), [&](const FoundProgram::Copy& c) { return e.is(c.vertex, c.fragment); });
}

void copyTree(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
}

}  // namespace

int main(int argc, char** argv) {
  const bool verbose = argc > 1 && std::string(argv[1]) == "--verbose";
  const auto loaded = loadSuite(PHONGCHECK_SHADERS_DIR "/ladder.toml");
  const Suite& suite = loaded.suite;
  auto validator = makeGlslangValidator();
  auto made = makeRenderer({});
  if (!made.renderer) {
    std::cerr << "no renderer: " << made.error << "\n";
    return 3;
  }
  std::vector<fs::path> projects;
  for (const auto& e : fs::directory_iterator(PHONGCHECK_TESTS_DIR "/init/projects"))
    if (e.is_directory()) projects.push_back(e.path());
  std::sort(projects.begin(), projects.end());
  int found = 0, lightingPrograms = 0, mappedRight = 0, mapped = 0, offered = 0, served = 0, toEdit = 0;
  const fs::path scratch = fs::temp_directory_path() / ("phongcheck-init-projects-" + std::to_string(::getpid()));
  for (const auto& project : projects) {
    const std::string name = project.filename().string();
    const auto expected = toml::parse_file((project / "expected.toml").string());
    std::map<std::string, ExpectedProgram> programs;
    if (const auto* t = expected["programs"].as_table())
      for (const auto& [key, value] : *t) {
        const auto& p = *value.as_table();
        programs[std::string(key.str())] = {strings(p.get("vertex")), strings(p.get("fragment")), p["lighting"].value_or(true)};
      }
    std::map<std::string, ExpectedStep> steps;
    if (const auto* t = expected["steps"].as_table())
      for (const auto& [key, value] : *t) {
        const auto& s = *value.as_table();
        ExpectedStep e{strings(s.get("program")), {}};
        if (const auto* set = s["set"].as_table())
          for (const auto& [k, v] : *set) e.set[std::string(k.str())] = numbers(&v);
        steps[std::string(key.str())] = std::move(e);
      }

    // What init does, in process.
    fs::remove_all(scratch);
    copyTree(project, scratch);
    fs::remove(scratch / "expected.toml");
    const InitOutcome init = initProject(scratch, scratch, suite, *validator, [&] { return made.renderer.get(); });
    const Discovery& discovery = init.found;
    const StepMapping& mapping = init.mapping;
    std::ofstream(scratch / kManifestName) << init.manifest;
    if (verbose) std::cout << "== " << name << "\n" << init.listing;

    for (const auto& [key, e] : programs) {
      if (!e.lighting) continue;
      ++lightingPrograms;
      const bool hit = std::any_of(discovery.programs.begin(), discovery.programs.end(), [&](const FoundProgram& p) { return programIs(e, p); });
      found += hit;
      if (!hit && verbose) std::cout << "  NOT FOUND: program " << key << "\n";
    }
    const auto loadedManifest = loadManifest(scratch, suite);
    for (const auto& d : loadedManifest.errors) std::cout << "  " << name << ": the manifest init wrote cannot be used: " << d.message << "\n";
    served += int(steps.size());
    for (const auto& m : mapping.steps) {
      ++mapped;
      const auto& p = discovery.programs[m.chosen.program];
      const auto want = steps.find(m.step);
      if (want == steps.end()) {
        ++toEdit;
        if (verbose) std::cout << "  WRONG: " << m.step << " mapped to " << p.vertex.ref << " + " << p.fragment.ref << ", which does not serve it\n";
        continue;
      }
      ++offered;
      bool right = std::any_of(want->second.programs.begin(), want->second.programs.end(),
                               [&](const std::string& k) { return programs.count(k) && programIs(programs[k], p); });
      for (const auto& [sw, values] : want->second.set) {
        const auto given = m.chosen.setting.find(sw);
        const double value = given == m.chosen.setting.end() ? 0.0 : given->second;
        right = right && std::find(values.begin(), values.end(), value) != values.end();
      }
      if (!right) {
        ++toEdit;
        if (verbose) std::cout << "  WRONG: " << m.step << " mapped to " << p.vertex.ref << " + " << p.fragment.ref
                               << (m.chosen.setting.empty() ? "" : " with " + settingText(m.chosen.setting)) << "\n";
        continue;
      }
      ++mappedRight;
      // Mapped right: does the whole step pass with what the manifest says?
      const ManifestStep* ms = loadedManifest.errors.empty() ? loadedManifest.manifest.find(m.step) : nullptr;
      bool passes = false;
      if (ms) {
        ShaderPair pair;
        auto v = readShaderRef(ms->vertex.file, ms->vertex.selector, ms->vertex.shownFile);
        auto f = readShaderRef(ms->fragment.file, ms->fragment.selector, ms->fragment.shownFile);
        if (v.error.empty() && f.error.empty()) {
          pair = {withDefines(v.source, ms->defines), withDefines(f.source, ms->defines), loadedManifest.manifest.webgl};
          const auto* spec = suite.find(m.step);
          const auto r = checkStep(*spec, pair, checkOptionsFor(*spec, {}, loadedManifest.manifest.bindings, ms->constants), *validator,
                                   *made.renderer);
          passes = r.status == Status::Pass;
          if (!passes && verbose) std::cout << "  DOES NOT PASS WHOLE: " << m.step << ": " << statusName(r.status) << ": " << r.reason << "\n";
        }
      }
      if (!passes) ++toEdit;
    }
    for (const auto& [step, e] : steps) {
      const bool isMapped = std::any_of(mapping.steps.begin(), mapping.steps.end(), [&](const MappedStep& m) { return m.step == step; });
      if (isMapped) continue;
      ++toEdit;
      if (verbose) std::cout << "  NOT OFFERED: " << step << "\n";
    }
  }
  fs::remove_all(scratch);
  std::cout << "programs found: " << found << "/" << lightingPrograms << "; steps mapped right: " << mappedRight << "/" << mapped
            << "; steps offered: " << offered << "/" << served << "; manifest lines to edit: " << toEdit << " (" << projects.size()
            << " projects)\n";
  // Anything below all of them fails: a step mapped wrong, a program not
  // found, a step not offered, a line to write by hand.
  const bool ok = found == lightingPrograms && mappedRight == mapped && offered == served && toEdit == 0;
  return ok ? 0 : 1;
}
