#include "harness/init/step_mapping.h"

#include "harness/bind/binding_plan.h"
#include "harness/pipeline/check_step.h"
#include "harness/pipeline/reference_cache.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <set>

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

// Each flag the conventions bind to light[i].enabled, tried at 0 on the
// render that passed with `options` (the light on): a failing image is the
// evidence that it switches the light, a passing one that it does not.
std::vector<FlagCheck> checkFlags(const StepSpec& step, const ShaderPair& pair, const ValidationResult& validated, const CheckOptions& options,
                                  Validator& validator, Renderer& renderer, const std::string& scene) {
  std::vector<FlagCheck> out;
  const BindingPlan plan = planBindings(validated.interface, bindingRequestFor(step, pair, options));
  for (const auto& b : plan.inputs) {
    if (!b.quantity || b.quantity->kind != QuantityKind::LightEnabled || options.constants.count(b.variable)) continue;
    CheckOptions off = options;
    off.constants[b.variable] = {0.0};
    const StepResult r = checkStep(step, pair, off, validator, renderer);
    // A render that could not be judged (a timeout, Mesa refusing) says nothing either way.
    if (r.status == Status::Pass || r.status == Status::Fail)
      out.push_back({b.variable, quantityName(*b.quantity), step.id, scene, r.status == Status::Fail});
  }
  return out;
}

// The input a search looks for a value of. A vertex colour its name makes
// Kd, in a program whose uniforms hold Kd too, is a tint on the lit colour
// (the page fills it with white): bound as Kd, the surface is Kd² and no
// step passes, so white is tried.
struct SearchedInput {
  ActiveVariable variable;
  bool attribute = false;
  bool tint = false;
};

// The one input of the program no name places (not a switch); else the
// tint; else none (several unplaced inputs: their combinations are not searched).
std::optional<SearchedInput> inputToSearch(const ValidationResult& validated, const StepSpec& step, const ShaderPair& pair,
                                           const CheckOptions& options, const ProgramReading& reading) {
  const BindingPlan plan = planBindings(validated.interface, bindingRequestFor(step, pair, options));
  std::optional<SearchedInput> lone, tint;
  int unplaced = 0;
  const bool uniformKd = std::any_of(plan.inputs.begin(), plan.inputs.end(), [](const InputBinding& b) {
    return !b.attribute && b.quantity && b.quantity->kind == QuantityKind::MaterialDiffuse;
  });
  for (const auto& b : plan.inputs) {
    if (b.attribute && uniformKd && b.quantity && b.quantity->kind == QuantityKind::Color && !options.constants.count(b.variable))
      tint = SearchedInput{{b.variable, b.type}, true, true};
    const bool isSwitch = std::any_of(reading.switches.begin(), reading.switches.end(), [&](const auto& s) { return s.name == b.variable; });
    // A sampler, or texture coordinates: no quantity fits, so no search can find a value.
    if (b.quantity || !b.constant.empty() || isSwitch || quantityNamesFor(b.type, b.attribute).empty()) continue;
    ++unplaced;
    lone = SearchedInput{{b.variable, b.type}, b.attribute, false};
  }
  if (unplaced == 1) return lone;
  return unplaced == 0 ? tint : std::nullopt;
}

// The values a search tries: each quantity the input's type can hold (and
// 1 for a float input: a gain the page leaves at one); white for a tint.
std::vector<FoundBinding> valuesToTry(const SearchedInput& input) {
  std::vector<FoundBinding> out;
  const int n = componentCount(input.variable.type);
  if (input.tint) return {{input.variable.name, "", std::vector<double>(std::size_t(n), 1.0), ""}};
  for (const auto& quantity : quantityNamesFor(input.variable.type, input.attribute)) out.push_back({input.variable.name, quantity, {}, ""});
  if (!input.attribute && n >= 1 && n <= 4 && isFloatBased(input.variable.type))
    out.push_back({input.variable.name, "", std::vector<double>(std::size_t(n), 1.0), ""});
  return out;
}

// For a program that passes nothing with the bindings its names give: the
// values of inputToSearch, on every scene of each step the reading allows.
// The value that passes the most steps binds it; a tie (the model matrix
// and the identity, a white light and 1) binds nothing.
std::optional<FoundBinding> searchBinding(const FoundProgram& program, const ValidationResult& validated, const ProgramReading& reading,
                                          const std::map<std::string, std::string>& found,
                                          const std::map<std::string, std::vector<double>>& foundConstants, const Suite& suite,
                                          Validator& validator, Renderer& renderer, ReferenceCache& references) {
  const ShaderPair pair{program.vertex.source, program.fragment.source};
  const auto settings = switchSettings(reading, 1);  // the first setting only
  std::vector<std::pair<FoundBinding, int>> tried;   // each value, and how many steps it passes
  std::size_t checks = 0;
  for (const auto& step : suite.steps) {
    if (!mayServe(reading, step)) continue;
    if (checks >= kBindingChecksPerProgram) break;  // init's time stays bounded (a step is all its scenes)
    CheckOptions options = checkOptionsFor(step, {}, found, foundConstants);
    options.diagnose = false;
    options.verdictOnly = true;
    options.references = &references;
    for (const auto& [name, value] : settings.front()) options.constants[name] = {value};
    const auto input = inputToSearch(validated, step, pair, options, reading);
    if (!input) return std::nullopt;
    if (tried.empty())
      for (auto& value : valuesToTry(*input)) tried.push_back({std::move(value), 0});
    for (auto& [value, steps] : tried) {
      ++checks;
      CheckOptions trial = options;
      if (value.quantity.empty()) trial.constants[value.variable] = value.constant;
      else trial.sharedBindings[value.variable] = value.quantity;
      if (checkStep(step, pair, trial, validator, renderer).status != Status::Pass) continue;
      if (++steps == 1) value.step = step.id;
    }
  }
  std::stable_sort(tried.begin(), tried.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  if (tried.empty() || tried.front().second == 0 || (tried.size() > 1 && tried[1].second == tried.front().second)) return std::nullopt;
  return tried.front().first;
}

}  // namespace

StepMapping mapSteps(const Discovery& found, const Suite& suite, Validator& validator, Renderer* renderer) {
  StepMapping out;
  const auto& programs = found.programs;
  std::map<std::string, std::vector<Trial>> passing;  // step → what passes it
  std::map<std::size_t, int> stepsPassed;             // program → steps it passes
  std::set<std::size_t> searched;                     // programs whose inputs were searched for a binding
  // Every setting of every program asks for the same scenes' images.
  ReferenceCache references;
  for (std::size_t i = 0; i < programs.size();) {
    const ShaderPair pair{programs[i].vertex.source, programs[i].fragment.source};
    const ValidationResult validated = validator.validate(pair);
    ProgramVerdicts verdicts;
    verdicts.reading = readProgram(validated);
    bool flagsChecked = false;
    if (!validated.ok()) verdicts.whyNot = "glslang does not accept it";
    else if (!renderer) verdicts.whyNot = "no renderer to draw with";
    // Bindings found by rendering hold for every program (the manifest has one [bind]).
    std::map<std::string, std::string> found;
    std::map<std::string, std::vector<double>> foundConstants;
    for (const auto& b : out.bindings) {
      if (b.quantity.empty()) foundConstants[b.variable] = b.constant;
      else found[b.variable] = b.quantity;
    }
    for (const auto& setting : switchSettings(verdicts.reading, kSettingsPerProgram)) {
      if (!validated.ok() || !renderer) break;
      for (const auto& step : suite.steps) {
        if (!mayServe(verdicts.reading, step)) continue;
        // The options `run` will use: the manifest init writes binds nothing by hand.
        CheckOptions options = checkOptionsFor(step, {}, found, foundConstants);
        for (const auto& [name, value] : setting) options.constants[name] = {value};
        options.sceneLimit = 1;
        options.diagnose = false;
        options.verdictOnly = true;
        options.references = &references;
        const StepResult r = checkStep(step, pair, options, validator, *renderer);
        if (r.status == Status::Pass || r.status == Status::Fail) verdicts.judged = true;
        else if (verdicts.whyNot.empty()) verdicts.whyNot = r.reason;
        if (r.status != Status::Pass) continue;
        auto& trials = passing[step.id];
        const bool seen = std::any_of(trials.begin(), trials.end(), [&](const Trial& t) { return t.serves.program == i; });
        if (!seen) ++stepsPassed[i];
        trials.push_back({{i, setting}, r.scenes.empty() ? "" : r.scenes.front().name});
        if (!flagsChecked) {  // once per program, on its first passing render
          verdicts.flags = checkFlags(step, pair, validated, options, validator, *renderer, trials.back().scene);
          flagsChecked = true;
        }
      }
    }
    // Nothing passed: perhaps one input no name places. A binding found goes
    // into the manifest's one [bind], so every program is drawn again with it
    // (one drawn before may declare the same name): the mapping starts over.
    if (validated.ok() && renderer && stepsPassed[i] == 0 && !searched.count(i)) {
      searched.insert(i);
      if (auto binding = searchBinding(programs[i], validated, verdicts.reading, found, foundConstants, suite, validator, *renderer, references)) {
        out.bindings.push_back(std::move(*binding));
        out.programs.clear();
        passing.clear();
        stepsPassed.clear();
        i = 0;
        continue;
      }
    }
    out.programs.push_back(std::move(verdicts));
    ++i;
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
