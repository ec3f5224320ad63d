// Which semantic quantity (or constant) each active input of a program gets.
// Made once per step from the program's interface, explicit bindings, the
// conventions table and constant `set` values; checked against the declared
// types and the step's required inputs.
#pragma once

#include "harness/bind/conventions.h"
#include "harness/bind/quantity.h"
#include "harness/core/diagnostic.h"
#include "harness/validate/validator.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace phongcheck {

struct BindingRequest {
  std::map<std::string, std::string> explicitBindings;  // variable name → quantity name (already parsed-valid)
  std::map<std::string, std::vector<double>> constants;  // variable name → values (`set`)
  std::vector<Quantity> required;                        // the step's required inputs
  std::string fileForMessages;                           // where unplaceable-input messages point
  // Shared tables ([bind] of a manifest, the ladder's own names), consulted
  // after explicitBindings; they hold names other steps use, so a name no
  // shader here has is not worth a warning (an explicit --bind's is).
  std::map<std::string, std::string> sharedBindings;
  // The manifest whose [bind] the user edits ("phongcheck.toml"); empty:
  // names are bound on the command line (--bind). Advice names the one in use.
  std::string manifestName;
};

struct InputBinding {
  std::string variable;
  GlslType type = GlslType::Other;
  bool attribute = false;
  std::optional<Quantity> quantity;   // empty for constants and unbound inputs
  std::vector<double> constant;       // for `set`
  // A float holding a light colour (white or grey lights, as one course
  // writes them): it receives the grey of a grey light, and a scene with a
  // coloured one cannot be expressed (delivery.h: undeliverable).
  bool grey = false;
  // Bound by the conventions table from its name alone, not by the user's
  // words (--bind, [bind]) nor the ladder's own names: a guess, and a name
  // says nothing of its space.
  bool byName = false;
};

struct BindingPlan {
  std::vector<InputBinding> inputs;
  std::vector<Diagnostic> diagnostics;  // errors make the step invalid
  std::vector<std::string> warnings;    // unplaced inputs, bindings to nothing
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
  [[nodiscard]] const InputBinding* boundTo(QuantityKind kind) const;
};

[[nodiscard]] BindingPlan planBindings(const ProgramInterface& interface, const BindingRequest& request);
// How the user binds `name` to `quantity` where they give bindings: "bind
// it with --bind …", or under [bind] in the request's manifest.
[[nodiscard]] std::string bindAdvice(const BindingRequest& request, const std::string& name, const std::string& quantity);
// The naming conventions over all of a program's active inputs at once.
[[nodiscard]] ProgramConventions conventionsOf(const ProgramInterface& interface);

}  // namespace phongcheck
