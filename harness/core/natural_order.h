// Names in the order a person numbers them: ver9 before ver10 before
// ver027 (digit runs compare as numbers). Versions and class folders.
#pragma once

#include <string>

namespace phongcheck {

[[nodiscard]] bool naturalLess(const std::string& a, const std::string& b);

}  // namespace phongcheck
