// The browser-agreement test (CTest `browser-agreement`): every shader pair
// of cases/*.pairs validated by phongcheck, compared with what Chromium's
// WebGL said of it (chromium_answers.json, written by record.mjs), each
// case checked at the recording browser's own limits. Prints
//   agree: A/N; phongcheck accepts what the browser rejects: X; rejects what it accepts: Y
// and the warnings the browser gave that phongcheck gives too. Fails unless
// A = N, save the cases known_differences.toml lists with their reason, or
// when the browser warns of a pair phongcheck accepts without a word.
//   agreement_test CASES_DIR ANSWERS.json KNOWN_DIFFERENCES.toml
#include "harness/validate/validator.h"

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;
using namespace phongcheck;

namespace {

struct Case {
  std::string name, file, rule;
  int webgl = 1;
  std::vector<std::string> extensions;
  std::optional<std::string> vertex, fragment;
};

// The format of cases/README.md; corpus.mjs reads it for the browser.
std::vector<Case> readCorpus(const fs::path& folder) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().extension() == ".pairs") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::vector<Case> cases;
  for (const auto& file : files) {
    std::ifstream in(file, std::ios::binary);
    std::map<std::string, std::string> defaults;
    std::string line, *into = nullptr;
    const std::size_t first = cases.size();
    while (std::getline(in, line)) {
      if (!line.starts_with("@@ ")) {
        if (into) *into += line + "\n";
        continue;
      }
      into = nullptr;
      const std::string directive = line.substr(3);
      const std::string word = directive.substr(0, directive.find(' '));
      const std::string value = directive.size() > word.size() ? directive.substr(word.size() + 1) : "";
      if (word == "case") {
        cases.push_back({value, file.filename().string()});
      } else if (word == "default") {
        into = &(defaults[value] = "");
      } else if (word == "vertex") {
        into = &cases.back().vertex.emplace();
      } else if (word == "fragment") {
        into = &cases.back().fragment.emplace();
      } else if (word == "rule") {
        cases.back().rule = value;
      } else if (word == "webgl") {
        cases.back().webgl = std::stoi(value);
      } else if (directive.starts_with("page enables ")) {
        cases.back().extensions.push_back(directive.substr(13));
      } else {
        throw std::runtime_error(file.string() + ": unknown directive " + line);
      }
    }
    for (std::size_t i = first; i < cases.size(); ++i) {
      if (!cases[i].vertex) cases[i].vertex = defaults["vertex"];
      if (!cases[i].fragment) cases[i].fragment = defaults["fragment"];
    }
  }
  return cases;
}

WebglLimits limitsOf(const nlohmann::json& recorded) {
  WebglLimits limits;
  limits.maxVaryingVectors = recorded.at("MAX_VARYING_VECTORS").get<int>();
  limits.maxVertexUniformVectors = recorded.at("MAX_VERTEX_UNIFORM_VECTORS").get<int>();
  limits.maxFragmentUniformVectors = recorded.at("MAX_FRAGMENT_UNIFORM_VECTORS").get<int>();
  limits.maxVertexAttribs = recorded.at("MAX_VERTEX_ATTRIBS").get<int>();
  return limits;
}

std::string firstLine(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  std::string out = text.substr(0, text.find('\n'));
  return out.size() > 160 ? out.substr(0, 160) + "…" : out;
}

std::string browserSays(const nlohmann::json& answer) {
  return firstLine(answer.at("vertex").at("log").get<std::string>() + answer.at("fragment").at("log").get<std::string>() +
                   answer.at("linkLog").get<std::string>());
}

bool browserWarned(const nlohmann::json& answer) {
  for (const char* stage : {"vertex", "fragment"})
    if (answer.at(stage).at("log").get<std::string>().find("WARNING") != std::string::npos) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: agreement_test CASES_DIR ANSWERS.json KNOWN_DIFFERENCES.toml\n";
    return 2;
  }
  const auto cases = readCorpus(argv[1]);
  std::ifstream answersFile(argv[2]);
  const auto recording = nlohmann::json::parse(answersFile);
  std::map<std::string, nlohmann::json> answers;
  for (const auto& r : recording.at("results")) answers[r.at("name").get<std::string>()] = r;
  std::map<std::string, std::string> known;
  for (const auto& [name, reason] : toml::parse_file(argv[3])) known[std::string(name.str())] = reason.value_or(std::string());

  auto validator = makeGlslangValidator();
  int agree = 0, falseAccepts = 0, falseRejects = 0, unrecorded = 0, knownSeen = 0, warned = 0, warnedToo = 0, warnedAlone = 0;
  for (const auto& c : cases) {
    const auto answer = answers.find(c.name);
    if (answer == answers.end()) {
      std::cout << "  not recorded: " << c.name << " (run record.mjs)\n";
      ++unrecorded;
      continue;
    }
    ShaderPair pair{{c.name + ".vert", *c.vertex}, {c.name + ".frag", *c.fragment}};
    pair.target.webgl = c.webgl;
    pair.target.extensions = c.extensions;
    pair.target.limits = limitsOf(recording.at("limits").at("webgl" + std::to_string(c.webgl)));
    const ValidationResult validated = validator->validate(pair);
    const bool browserAccepts = answer->second.at("accepted").get<bool>();
    const bool warns = std::any_of(validated.diagnostics.begin(), validated.diagnostics.end(),
                                   [](const Diagnostic& d) { return d.severity == Severity::Warning; });
    if (browserAccepts && !browserWarned(answer->second) && warns) ++warnedAlone;
    if (browserAccepts && browserWarned(answer->second)) {
      ++warned;
      if (warns) ++warnedToo;
      else std::cout << "  the browser warns, phongcheck does not: " << c.name << " (" << c.rule << "): " << browserSays(answer->second) << "\n";
    }
    if (validated.ok() == browserAccepts) {
      ++agree;
      if (known.count(c.name)) std::cout << "  known difference that no longer differs: " << c.name << " (remove it from the list)\n";
      continue;
    }
    (validated.ok() ? falseAccepts : falseRejects)++;
    std::string ours = "accepts";
    for (const auto& d : validated.diagnostics)
      if (d.severity == Severity::Error) {
        ours = formatDiagnostic(d);
        break;
      }
    const bool isKnown = known.count(c.name) > 0;
    if (isKnown) ++knownSeen;
    std::cout << (isKnown ? "  known: " : "  DIFFERS: ") << c.name << " [" << c.file << "] (" << c.rule << ")\n"
              << "      browser " << (browserAccepts ? "accepts" : "rejects: " + browserSays(answer->second)) << "\n"
              << "      phongcheck " << (validated.ok() ? "accepts" : "rejects: " + firstLine(ours)) << "\n"
              << (isKnown ? "      listed because: " + known[c.name] + "\n" : "");
  }
  const int n = int(cases.size());
  std::cout << "agree: " << agree << "/" << n << "; phongcheck accepts what the browser rejects: " << falseAccepts
            << "; rejects what it accepts: " << falseRejects << "\n"
            << "browser warnings phongcheck gives too: " << warnedToo << "/" << warned
            << "; accepted cases where only phongcheck warns: " << warnedAlone << "\n"
            << "recorded with Chromium " << recording.value("chromium", std::string("?")) << ", "
            << recording.at("limits").value("renderer", std::string("?")) << "\n";
  if (knownSeen > 0) std::cout << "(" << knownSeen << " of the differences are listed in known_differences.toml)\n";
  const bool ok = unrecorded == 0 && falseAccepts + falseRejects == knownSeen && warnedToo == warned;
  return ok ? 0 : 1;
}
