#include "harness/init/step_mapping.h"

#include "harness/pipeline/check_step.h"

#include <fmt/format.h>

#include <algorithm>

namespace phongcheck {

std::string settingText(const SwitchSetting& setting) {
  std::string out;
  for (const auto& [name, value] : setting) out += (out.empty() ? "" : ", ") + fmt::format("{} = {:g}", name, value);
  return out;
}

namespace {

struct Trial {
  ProgramServes serves;
  std::string scene;
};

}  // namespace

StepMapping mapSteps(const Discovery& found, const Suite& suite, Validator& validator, Renderer* renderer) {
  StepMapping out;
  const auto& programs = found.programs;
  std::map<std::string, std::vector<Trial>> passing;  // step → what passes it
  std::map<std::size_t, int> stepsPassed;             // program → steps it passes
  for (std::size_t i = 0; i < programs.size(); ++i) {
    const ShaderPair pair{programs[i].vertex.source, programs[i].fragment.source};
    const ValidationResult validated = validator.validate(pair);
    ProgramVerdicts verdicts;
    verdicts.reading = readProgram(validated);
    if (!validated.ok()) verdicts.whyNot = "glslang does not accept it";
    else if (!renderer) verdicts.whyNot = "no renderer to draw with";
    for (const auto& setting : switchSettings(verdicts.reading, kSettingsPerProgram)) {
      if (!validated.ok() || !renderer) break;
      for (const auto& step : suite.steps) {
        if (!mayServe(verdicts.reading, step)) continue;
        // The options `run` will use: the manifest init writes binds nothing by hand.
        CheckOptions options = checkOptionsFor(step, {}, {}, {});
        for (const auto& [name, value] : setting) options.constants[name] = {value};
        options.sceneLimit = 1;
        options.diagnose = false;
        const StepResult r = checkStep(step, pair, options, validator, *renderer);
        if (r.status == Status::Pass || r.status == Status::Fail) verdicts.judged = true;
        else if (verdicts.whyNot.empty()) verdicts.whyNot = r.reason;
        if (r.status != Status::Pass) continue;
        auto& trials = passing[step.id];
        const bool seen = std::any_of(trials.begin(), trials.end(), [&](const Trial& t) { return t.serves.program == i; });
        if (!seen) ++stepsPassed[i];
        trials.push_back({{i, setting}, r.scenes.empty() ? "" : r.scenes.front().name});
      }
    }
    out.programs.push_back(std::move(verdicts));
  }
  for (const auto& step : suite.steps) {
    auto found = passing.find(step.id);
    if (found != passing.end()) {
      auto trials = found->second;
      // The program that serves the fewest steps is the one written for this
      // step (a later program of the family passes earlier steps too); then
      // the order found, then the setting tried first.
      std::stable_sort(trials.begin(), trials.end(), [&](const Trial& a, const Trial& b) {
        return stepsPassed[a.serves.program] < stepsPassed[b.serves.program];
      });
      MappedStep m{step.id, trials.front().serves, true, trials.front().scene, {}};
      for (std::size_t k = 1; k < trials.size(); ++k) {
        const std::size_t p = trials[k].serves.program;
        const bool listed = p == m.chosen.program || std::any_of(m.alsoPassing.begin(), m.alsoPassing.end(),
                                                                  [&](const ProgramServes& s) { return s.program == p; });
        if (!listed) m.alsoPassing.push_back(trials[k].serves);
      }
      out.steps.push_back(std::move(m));
      continue;
    }
    // No render passed: a guess, only from a program no render could judge.
    for (std::size_t i = 0; i < programs.size(); ++i) {
      if (out.programs[i].judged || !mayServe(out.programs[i].reading, step)) continue;
      out.steps.push_back({step.id, {i, {}}, false, "", {}});
      break;
    }
  }
  return out;
}

}  // namespace phongcheck
