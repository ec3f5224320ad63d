#include "harness/bind/binding_plan.h"

#include "harness/bind/conventions.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <set>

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

// A light's colour declared float: the intensity of a white or grey light.
bool greyLight(QuantityKind kind, GlslType type) {
  const bool lightColour = kind == QuantityKind::LightAmbient || kind == QuantityKind::LightDiffuse || kind == QuantityKind::LightSpecular ||
                           kind == QuantityKind::LightColor || kind == QuantityKind::AmbientGlobal;
  return lightColour && type == GlslType::Float;
}

// An input nothing places, kept until all are known: elements of one array
// share a warning.
struct Unbound {
  ActiveVariable variable;
  bool attribute = false;
};

// "u_LampSet[8].pos" → {"u_LampSet", 8, ".pos"}; no index: nullopt.
struct Element {
  std::string array;
  int index = 0;
  std::string member;
};
std::optional<Element> elementOf(const std::string& name) {
  const auto open = name.find('['), close = name.find(']');
  if (open == std::string::npos || close == std::string::npos || close < open + 2 || close - open > 6) return std::nullopt;
  int index = 0;
  for (std::size_t i = open + 1; i < close; ++i) {
    if (!std::isdigit(static_cast<unsigned char>(name[i]))) return std::nullopt;
    index = index * 10 + (name[i] - '0');
  }
  return Element{name.substr(0, open), index, name.substr(close + 1)};
}

std::string indexRanges(const std::set<int>& indices) {
  std::string out;
  for (auto it = indices.begin(); it != indices.end();) {
    const int first = *it;
    int last = first;
    while (++it != indices.end() && *it == last + 1) last = *it;
    out += (out.empty() ? "" : ",") + std::to_string(first) + (last > first ? ".." + std::to_string(last) : "");
  }
  return out;
}

// One warning per unbound input, except that the elements of an array
// share one ("u_LampSet[8..15].pos/ambi/diff/spec"): 60 lines for the
// unused slots of a 16-light array said nothing one line does not.
std::vector<std::string> unboundWarnings(const std::vector<Unbound>& unbound, const std::vector<InputBinding>& inputs,
                                         const BindingRequest& request) {
  std::vector<std::string> warnings;
  std::map<std::string, std::pair<std::set<int>, std::vector<std::string>>> arrays;  // array → indices, members in order
  std::vector<std::string> arrayOrder;
  for (const auto& u : unbound) {
    const auto element = u.attribute ? std::nullopt : elementOf(u.variable.name);
    if (!element) {
      const std::string said = std::string(u.attribute ? "attribute " : "uniform ") + u.variable.name + " (" +
                               std::string(glslTypeName(u.variable.type)) + ") is not bound to anything and stays 0";
      // A sampler or texture coordinates: no quantity has that type, so binding advice would send the user nowhere.
      if (quantityNamesFor(u.variable.type, u.attribute).empty()) {
        warnings.push_back(said + "; no quantity phongcheck delivers has its type (the scenes use no texture)");
        continue;
      }
      const auto guesses = closestNames(u.variable.name, placeableNames());
      warnings.push_back(said + (guesses.empty() ? "" : "; closest known names: " + joined(guesses)) + "; " +
                         bindAdvice(request, u.variable.name, "QUANTITY"));
      continue;
    }
    auto [it, added] = arrays.try_emplace(element->array);
    if (added) arrayOrder.push_back(element->array);
    it->second.first.insert(element->index);
    auto& members = it->second.second;
    if (std::find(members.begin(), members.end(), element->member) == members.end()) members.push_back(element->member);
  }
  for (const auto& array : arrayOrder) {
    const auto& [indices, members] = arrays[array];
    std::string memberText;
    for (const auto& m : members) memberText += (memberText.empty() ? "" : "/") + (m.empty() ? std::string() : m.substr(m.front() == '.' ? 1 : 0));
    const std::string name = array + "[" + indexRanges(indices) + "]" + (members.size() == 1 && members.front().empty() ? "" : "." + memberText);
    const std::size_t count = indices.size() * members.size();
    // Slots past every element the conventions bound are past the lights any
    // scene has; an unbound slot among bound ones (an unknown field) is not.
    int lastBound = -1;
    for (const auto& b : inputs)
      if (const auto e = elementOf(b.variable); b.quantity && e && e->array == array) lastBound = std::max(lastBound, e->index);
    const bool slotsPastTheScenes = lastBound >= 0 && *indices.begin() > lastBound;
    warnings.push_back("uniform " + name + (count > 1 ? " are" : " is") + " not bound to anything and stay" + (count > 1 ? "" : "s") +
                       " 0" + (slotsPastTheScenes ? " (the array holds more lights than any scene has)" : "; " +
                       bindAdvice(request, array + "[" + std::to_string(*indices.begin()) + "]" + members.front(), "QUANTITY")));
  }
  return warnings;
}

void bindOne(const ActiveVariable& variable, bool attribute, const BindingRequest& request, const ProgramConventions& conventions,
             BindingPlan& plan, std::vector<Unbound>& unbound) {
  InputBinding binding{variable.name, variable.type, attribute, std::nullopt, {}};
  // The user's own words first (--bind, then --set/[set]), then shared tables, then conventions.
  if (auto it = request.explicitBindings.find(variable.name); it != request.explicitBindings.end()) {
    binding.quantity = parseQuantity(it->second);
  } else if (auto c = request.constants.find(variable.name); c != request.constants.end()) {
    // A value of the wrong size would be uploaded as something else (a mat4
    // from one number): said, never drawn.
    const std::string where = request.manifestName.empty() ? request.fileForMessages : request.manifestName;
    const std::string said = request.manifestName.empty() ? "--set " + variable.name : "set " + variable.name;
    // An attribute set to a constant gets that value at every vertex (a
    // tint the page fills with white); a matrix attribute spans several slots and is not given one.
    const int n = componentCount(variable.type);
    const int wanted = attribute && (!isFloatBased(variable.type) || n > 4) ? 0 : n;
    if (wanted == 0 || int(c->second.size()) != wanted) {
      plan.diagnostics.push_back({where, 0, 0, Severity::Error,
                                  said + " gives " + std::to_string(c->second.size()) + (c->second.size() == 1 ? " value" : " values") +
                                      ", but " + variable.name + " is declared " + std::string(glslTypeName(variable.type)) +
                                      (wanted == 0 ? ", which set cannot give" : ", which takes " + std::to_string(wanted) + " values"),
                                  "phongcheck"});
    }
    binding.constant = c->second;
  } else if (auto shared = request.sharedBindings.find(variable.name); shared != request.sharedBindings.end()) {
    binding.quantity = parseQuantity(shared->second);
  } else {
    binding.quantity = conventions.quantity(variable.name);
    binding.byName = binding.quantity.has_value();
  }
  if (binding.quantity) {
    const QuantityInfo& info = infoOf(binding.quantity->kind);
    const std::string what = quantityName(*binding.quantity);
    if (info.attribute != attribute) {
      plan.diagnostics.push_back({request.fileForMessages, 0, 0, Severity::Error,
                                  variable.name + " is " + (attribute ? "an attribute" : "a uniform") + " but " + what +
                                      " is " + (info.attribute ? "a per-vertex attribute" : "a uniform") + " quantity",
                                  "phongcheck"});
    } else if (greyLight(binding.quantity->kind, variable.type)) {
      binding.grey = true;
    } else if (!accepts(info.shape, variable.type)) {
      plan.diagnostics.push_back({request.fileForMessages, 0, 0, Severity::Error,
                                  variable.name + " is declared " + std::string(glslTypeName(variable.type)) + ", but " +
                                      what + " (" + std::string(info.meaning) + ") needs " + acceptedTypesText(info.shape),
                                  "phongcheck"});
    }
  } else if (binding.constant.empty()) {
    unbound.push_back({variable, attribute});
  }
  plan.inputs.push_back(std::move(binding));
}

}  // namespace

std::string bindAdvice(const BindingRequest& request, const std::string& name, const std::string& quantity) {
  if (request.manifestName.empty()) return "bind it with --bind " + name + "=" + quantity;
  return "bind it under [bind] in " + request.manifestName + ": \"" + name + "\" = \"" + quantity + "\"";
}

const InputBinding* BindingPlan::boundTo(QuantityKind kind) const {
  auto it = std::find_if(inputs.begin(), inputs.end(), [&](const InputBinding& b) { return b.quantity && b.quantity->kind == kind; });
  return it == inputs.end() ? nullptr : &*it;
}

ProgramConventions conventionsOf(const ProgramInterface& interface) {
  std::vector<std::string> names;
  for (const auto* list : {&interface.attributes, &interface.uniforms})
    for (const auto& v : *list) names.push_back(v.name);
  return ProgramConventions(names);
}

BindingPlan planBindings(const ProgramInterface& interface, const BindingRequest& request) {
  BindingPlan plan;
  std::vector<Unbound> unbound;
  const ProgramConventions conventions = conventionsOf(interface);
  for (const auto& a : interface.attributes) bindOne(a, true, request, conventions, plan, unbound);
  for (const auto& u : interface.uniforms) bindOne(u, false, request, conventions, plan, unbound);
  plan.warnings = unboundWarnings(unbound, plan.inputs, request);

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
             " of the shaders is bound to it; declare and use one, or " + bindAdvice(request, "NAME", quantityName(q)),
         "phongcheck"});
  }
  return plan;
}

}  // namespace phongcheck
