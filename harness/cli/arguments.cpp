#include "harness/cli/arguments.h"

#include "harness/bind/quantity.h"

#include <charconv>
#include <sstream>

namespace phongcheck {
namespace {

bool splitAssignment(const std::string& text, std::string& name, std::string& value) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) return false;
  name = text.substr(0, eq);
  value = text.substr(eq + 1);
  return true;
}

}  // namespace

ParsedAssignments parseAssignments(const std::vector<std::string>& binds, const std::vector<std::string>& sets) {
  ParsedAssignments out;
  for (const auto& text : binds) {
    std::string name, quantity;
    if (!splitAssignment(text, name, quantity)) {
      out.errors.push_back("--bind " + text + ": expected NAME=QUANTITY, like --bind u_Mvp=clip_from_model");
      continue;
    }
    if (!parseQuantity(quantity)) {
      const auto guesses = closestNames(quantity, allQuantityNames(), 3);
      std::string hint;
      for (const auto& g : guesses) hint += (hint.empty() ? "" : ", ") + g;
      out.errors.push_back("--bind " + text + ": unknown quantity '" + quantity + "'" +
                           (hint.empty() ? "" : " (closest: " + hint + ")") + "; `phongcheck steps --quantities` lists them");
      continue;
    }
    out.bindings[name] = quantity;
  }
  for (const auto& text : sets) {
    std::string name, value;
    if (!splitAssignment(text, name, value)) {
      out.errors.push_back("--set " + text + ": expected NAME=VALUE, like --set u_isBlinn=1 or --set u_c=1,0,0");
      continue;
    }
    std::vector<double> numbers;
    std::stringstream in(value);
    std::string part;
    bool ok = true;
    while (std::getline(in, part, ',')) {
      double v = 0.0;
      const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
      if (ec != std::errc() || end != part.data() + part.size()) ok = false;
      numbers.push_back(v);
    }
    if (!ok || numbers.empty() || numbers.size() > 16) {
      out.errors.push_back("--set " + text + ": VALUE must be 1 to 16 numbers separated by commas");
      continue;
    }
    out.constants[name] = numbers;
  }
  return out;
}

}  // namespace phongcheck
