// Names real course code gives its inputs, mapped to semantic quantities.
// Used when a shader's variable has no explicit binding. An exact name
// first; then the name in lower case and without a per-program digit
// suffix, the course's struct field sets and the common eye and light
// names. Never a guess from a name's likeness: each is a listed name.
#pragma once

#include "harness/bind/quantity.h"

#include <optional>
#include <string>
#include <vector>

namespace phongcheck {

[[nodiscard]] std::optional<Quantity> conventionalQuantity(const std::string& variableName);
[[nodiscard]] std::vector<std::string> conventionalNames();

}  // namespace phongcheck
