// Names real course code gives its inputs, mapped to semantic quantities.
// Used when a shader's variable has no explicit binding. An exact name
// first; then the name in lower case and without a per-program digit
// suffix, the course's struct field sets and the common eye and light
// names. Never a guess from a name's likeness: each is a listed name.
#pragma once

#include "harness/bind/quantity.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace phongcheck {

[[nodiscard]] std::optional<Quantity> conventionalQuantity(const std::string& variableName);
[[nodiscard]] std::vector<std::string> conventionalNames();

// The conventions over one program's inputs together. Where two sets of
// light names (u_LampSet[0].pos and u_headLight[0].pos) would both be
// light 0, each set after the first takes the indices after those taken:
// two sets in one program are two lights, not one light declared twice.
// Sets whose indices do not meet keep them (u_Lamp0Pos, u_LampSet[1].pos).
class ProgramConventions {
 public:
  explicit ProgramConventions(const std::vector<std::string>& inputNames);
  [[nodiscard]] std::optional<Quantity> quantity(const std::string& variableName) const;

 private:
  std::map<std::string, int> offsets_;  // a light set's lower-case base → what its indices gain
};

}  // namespace phongcheck
