#include "harness/bind/binding_plan.h"

#include "harness/bind/conventions.h"

#include <algorithm>

namespace phongcheck {
namespace {

std::vector<std::string> placeableNames() {
  std::vector<std::string> names = conventionalNames();
  for (auto& q : allQuantityNames()) names.push_back(std::move(q));
  return names;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

void bindOne(const ActiveVariable& variable, bool attribute, const BindingRequest& request, BindingPlan& plan) {
  InputBinding binding{variable.name, variable.type, attribute, std::nullopt, {}};
  // The user's own words first (--bind, then --set/[set]), then shared tables, then conventions.
  if (auto it = request.explicitBindings.find(variable.name); it != request.explicitBindings.end()) {
    binding.quantity = parseQuantity(it->second);
  } else if (auto c = request.constants.find(variable.name); c != request.constants.end() && !attribute) {
    binding.constant = c->second;
  } else if (auto shared = request.sharedBindings.find(variable.name); shared != request.sharedBindings.end()) {
    binding.quantity = parseQuantity(shared->second);
  } else {
    binding.quantity = conventionalQuantity(variable.name);
  }
  if (binding.quantity) {
    const QuantityInfo& info = infoOf(binding.quantity->kind);
    const std::string what = quantityName(*binding.quantity);
    if (info.attribute != attribute) {
      plan.diagnostics.push_back({request.fileForMessages, 0, 0, Severity::Error,
                                  variable.name + " is " + (attribute ? "an attribute" : "a uniform") + " but " + what +
                                      " is " + (info.attribute ? "a per-vertex attribute" : "a uniform") + " quantity",
                                  "phongcheck"});
    } else if (!accepts(info.shape, variable.type)) {
      plan.diagnostics.push_back({request.fileForMessages, 0, 0, Severity::Error,
                                  variable.name + " is declared " + std::string(glslTypeName(variable.type)) + ", but " +
                                      what + " (" + std::string(info.meaning) + ") needs " + acceptedTypesText(info.shape),
                                  "phongcheck"});
    }
  } else if (binding.constant.empty()) {
    const auto guesses = closestNames(variable.name, placeableNames());
    plan.warnings.push_back(std::string(attribute ? "attribute " : "uniform ") + variable.name + " (" +
                            std::string(glslTypeName(variable.type)) + ") is not bound to anything and stays 0" +
                            (guesses.empty() ? "" : "; closest known names: " + joined(guesses)) +
                            "; bind it with --bind " + variable.name + "=QUANTITY");
  }
  plan.inputs.push_back(std::move(binding));
}

}  // namespace

const InputBinding* BindingPlan::boundTo(QuantityKind kind) const {
  auto it = std::find_if(inputs.begin(), inputs.end(), [&](const InputBinding& b) { return b.quantity && b.quantity->kind == kind; });
  return it == inputs.end() ? nullptr : &*it;
}

BindingPlan planBindings(const ProgramInterface& interface, const BindingRequest& request) {
  BindingPlan plan;
  for (const auto& a : interface.attributes) bindOne(a, true, request, plan);
  for (const auto& u : interface.uniforms) bindOne(u, false, request, plan);

  for (const auto& [variable, quantity] : request.explicitBindings) {
    if (!interface.findAttribute(variable) && !interface.findUniform(variable)) {
      plan.warnings.push_back("binding " + variable + "=" + quantity +
                              ": the shaders have no active input of that name (declared but unused, or misspelt?)");
    }
  }
  for (const auto& q : request.required) {
    const bool present = std::any_of(plan.inputs.begin(), plan.inputs.end(), [&](const InputBinding& b) {
      return b.quantity && *b.quantity == q;
    });
    if (present) continue;
    const QuantityInfo& info = infoOf(q.kind);
    plan.diagnostics.push_back(
        {request.fileForMessages, 0, 0, Severity::Error,
         "this step needs " + quantityName(q) + " (" + std::string(info.meaning) + "), but no active " +
             (info.attribute ? "attribute" : "uniform") +
             " of the shaders is bound to it; declare and use one, or bind yours with --bind NAME=" + quantityName(q),
         "phongcheck"});
  }
  return plan;
}

}  // namespace phongcheck
