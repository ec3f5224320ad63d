// Names real course code gives its inputs, mapped to semantic quantities.
// Used when a shader's variable has no explicit binding. (The submissions
// issue grows this table; the rule stays: an exact name, never a guess.)
#pragma once

#include "harness/bind/quantity.h"

#include <optional>
#include <string>
#include <vector>

namespace phongcheck {

[[nodiscard]] std::optional<Quantity> conventionalQuantity(const std::string& variableName);
[[nodiscard]] std::vector<std::string> conventionalNames();

}  // namespace phongcheck
