// The diagnosis measured on cases written in the style of real course code
// (tests/diagnose/cases/*/case.toml): correct variants, which must pass with
// no finding, and mistakes, each with the cause a right diagnosis names.
// Diagnosed right: the first finding (the best, diagnose/finding.h) is of
// the cause's kind and says each of its words. A false claim: any finding
// that is neither the cause nor listed as also true, and any verdict
// against a correct case, and any finding that says a case's `never_says`
// (a hint known to be untrue of that code, inside an otherwise true
// finding). Prints
//   diagnosed right: D of K; false claims: F in N cases
// and fails when D < 0.9·K or F > 0. `--verbose` lists every finding.
#include "harness/pipeline/check_step.h"
#include "harness/render/renderer.h"
#include "harness/source/read_source.h"
#include "harness/suite/suite.h"
#include "harness/validate/validator.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace phongcheck;

namespace {

struct Pattern {
  std::vector<std::string> kinds;
  std::vector<std::string> says;  // lower case
};

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::vector<std::string> strings(const toml::node* node) {
  std::vector<std::string> out;
  if (const auto* a = node ? node->as_array() : nullptr)
    for (const auto& v : *a)
      if (auto s = v.value<std::string>()) out.push_back(*s);
  return out;
}

Pattern patternFrom(const toml::table& t) {
  Pattern p{strings(t.get("kind")), {}};
  if (auto k = t["kind"].value<std::string>()) p.kinds = {*k};
  for (auto& s : strings(t.get("says"))) p.says.push_back(lower(s));
  return p;
}

bool matches(const Finding& f, const Pattern& p) {
  if (std::find(p.kinds.begin(), p.kinds.end(), f.kind) == p.kinds.end()) return false;
  const std::string claim = lower(f.claim);
  return std::all_of(p.says.begin(), p.says.end(), [&](const std::string& s) { return claim.find(s) != std::string::npos; });
}

ShaderSource sourceFor(const fs::path& folder, const std::string& name) {
  const fs::path path = name.rfind("@shaders/", 0) == 0 ? fs::path(PHONGCHECK_SHADERS_DIR) / name.substr(9) : folder / name;
  auto read = readShaderFile(path.string());
  if (!read.error.empty()) {
    std::cerr << path << ": " << read.error << "\n";
    std::exit(2);
  }
  return read.source;
}

}  // namespace

int main(int argc, char** argv) {
  const bool verbose = argc > 1 && std::string(argv[1]) == "--verbose";
  const auto loaded = loadSuite(PHONGCHECK_SHADERS_DIR "/ladder.toml");
  auto validator = makeGlslangValidator();
  auto made = makeRenderer({});
  if (!made.renderer) {
    std::cerr << "no renderer: " << made.error << "\n";
    return 3;
  }
  std::vector<fs::path> folders;
  for (const auto& e : fs::directory_iterator(PHONGCHECK_TESTS_DIR "/diagnose/cases"))
    if (e.is_directory()) folders.push_back(e.path());
  std::sort(folders.begin(), folders.end());

  int right = 0, mistakes = 0, falseClaims = 0, cases = 0;
  for (const auto& folder : folders) {
    const toml::table spec = toml::parse_file((folder / "case.toml").string());
    const std::string name = folder.filename().string();
    const StepSpec* step = loaded.suite.find(spec["step"].value_or(std::string()));
    if (!step) {
      std::cerr << name << ": no such step\n";
      return 2;
    }
    CheckOptions options;
    options.sharedBindings = step->bundledBindings;
    if (const auto* bind = spec["bind"].as_table())
      for (const auto& [k, v] : *bind) options.bindings[std::string(k.str())] = v.value_or(std::string());
    const ShaderPair pair{sourceFor(folder, spec["vertex"].value_or(std::string())), sourceFor(folder, spec["fragment"].value_or(std::string()))};
    const StepResult result = checkStep(*step, pair, options, *validator, *made.renderer);
    ++cases;

    const bool correct = spec["correct"].value_or(false);
    int falseHere = 0;
    std::string verdict;
    if (correct) {
      if (result.status != Status::Pass) {
        ++falseHere;
        verdict = " [verdict " + std::string(statusName(result.status)) + " on a correct shader]";
      }
      falseHere += int(result.findings.size());
    } else {
      ++mistakes;
      // One cause, or several diagnoses any of which names it.
      std::vector<Pattern> causes;
      if (const auto* one = spec["cause"].as_table()) causes.push_back(patternFrom(*one));
      if (const auto* many = spec["cause"].as_array())
        for (const auto& t : *many) causes.push_back(patternFrom(*t.as_table()));
      const auto isCause = [&](const Finding& f) { return std::any_of(causes.begin(), causes.end(), [&](const Pattern& p) { return matches(f, p); }); };
      std::vector<Pattern> alsoTrue;
      if (const auto* a = spec["also_true"].as_array())
        for (const auto& t : *a) alsoTrue.push_back(patternFrom(*t.as_table()));
      if (result.status != Status::Pass && !result.findings.empty() && isCause(result.findings.front())) ++right;
      else verdict = result.status == Status::Pass ? " [passes: not detected]" : " [not named first]";
      const auto neverSays = strings(spec.get("never_says"));
      for (const auto& f : result.findings) {
        const bool untrueHint = std::any_of(neverSays.begin(), neverSays.end(), [&](const std::string& s) { return lower(f.claim).find(lower(s)) != std::string::npos; });
        const bool truthful = isCause(f) || std::any_of(alsoTrue.begin(), alsoTrue.end(), [&](const Pattern& p) { return matches(f, p); });
        falseHere += !truthful || untrueHint;
      }
    }
    falseClaims += falseHere;
    std::cout << (verdict.empty() && falseHere == 0 ? "ok   " : "MISS ") << name << verdict
              << (falseHere ? " [" + std::to_string(falseHere) + " false]" : "") << "\n";
    if (verbose || !verdict.empty() || falseHere)
      for (const auto& f : result.findings) std::cout << "       " << f.kind << ": " << f.claim << "\n";
  }
  std::cout << "diagnosed right: " << right << " of " << mistakes << "; false claims: " << falseClaims << " in " << cases << " cases\n";
  return (right * 10 >= mistakes * 9 && falseClaims == 0) ? 0 : 1;
}
