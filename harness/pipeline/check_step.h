// Checks one step of the ladder against one shader pair: validate (glslang),
// bind, compile (Mesa), then for every scene render, compute the reference,
// and compare. Never throws for a shader's fault: every outcome is a status.
#pragma once

#include "harness/bind/binding_plan.h"
#include "harness/pipeline/reference_cache.h"
#include "harness/pipeline/step_result.h"
#include "harness/render/renderer.h"
#include "harness/source/shader_source.h"
#include "harness/suite/suite.h"
#include "harness/validate/validator.h"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace phongcheck {

struct CheckOptions {
  std::map<std::string, std::string> bindings;          // --bind NAME=QUANTITY
  std::map<std::string, std::vector<double>> constants;  // --set NAME=VALUE
  bool strict = false;                                   // float precision, not canvas precision
  std::string artifactsDirectory;                        // failing scenes' images go here; empty: none
  std::map<std::string, std::string> sharedBindings;     // a manifest's [bind], the ladder's names
  std::string manifestName;                              // where the user binds names ("phongcheck.toml"); empty: --bind
  // Search every scene for NaN the output hides (llvmpipe: max(NaN, 0) = 0),
  // not only failing scenes that show one. Costs a program per candidate
  // operation per scene: `stress` asks for it, `run` does not.
  bool explainHiddenNan = false;
  // Draw the program with its undefined-prone operations watched
  // (diagnose/undefined_ops.h): free, one draw; off only to measure it.
  bool watchUndefined = true;
  // Only the step's first `sceneLimit` scenes (0: all of them); init's
  // verification draws one.
  std::size_t sceneLimit = 0;
  // False: a failing scene gets its verdict and nothing more (no probes,
  // no term fit): init asks only whether a program passes.
  bool diagnose = true;
  // Only pass or fail is read (init's draws): a failing scene's comparison
  // stops at its first pixel past the allowance, so its counts and worst
  // pixel are partial. A passing scene's are whole.
  bool verdictOnly = false;
  // The worker's reference images, kept from step to step (not owned);
  // null: each is computed afresh.
  ReferenceCache* references = nullptr;
  // The references computed on a second thread while the renderer compiles
  // and draws: for a process that has a core to itself (one worker on a
  // machine of several); with a worker per core it only slows the others.
  bool referencesAhead = false;
  // The harness's upload corrupted (--fault-inject upload:STEP): proves that
  // a value sent but not received is the harness's `error`, not the student's.
  bool corruptUploads = false;
  // Called once the step's verdict is known, before its diagnosis starts; not
  // called when nothing will be diagnosed. A worker sends it to the parent,
  // so a diagnosis past its own time limit is cut short and the verdict kept.
  std::function<void(const StepResult&)> onVerdict;
};

// A step's options from a submission: its explicit bindings, the shared
// names (a manifest's [bind]) with the ladder's own names under them, and
// constants. The one place `run` and `init` build them.
[[nodiscard]] CheckOptions checkOptionsFor(const StepSpec& step, std::map<std::string, std::string> explicitBindings,
                                           std::map<std::string, std::string> shared,
                                           std::map<std::string, std::vector<double>> constants);

// What the binder needs for this step's pair: the options' names and
// constants, the step's required inputs, where messages point.
[[nodiscard]] BindingRequest bindingRequestFor(const StepSpec& step, const ShaderPair& shaders, const CheckOptions& options);

// Compiles what the validator accepted in the renderer; Mesa's own
// diagnostics land in result (at the user's lines). False if it refused.
// `activeAttributes`, when given, receives what Mesa's link kept.
[[nodiscard]] bool compileInRenderer(const ValidationResult& validated, Renderer& renderer, StepResult& result,
                                     std::vector<std::string>* activeAttributes = nullptr);

[[nodiscard]] StepResult checkStep(const StepSpec& step, const ShaderPair& shaders, const CheckOptions& options,
                                   Validator& validator, Renderer& renderer);

}  // namespace phongcheck
