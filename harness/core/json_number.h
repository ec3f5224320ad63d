// Numbers that may not be finite, in JSON. JSON has no NaN or Inf: the
// reports write null for them (nlohmann's dump does), which loses Inf. What
// goes between processes, or into a cache read back later, writes them as
// "nan", "inf" and "-inf" instead: the one lossless encoding. Readers take
// either.
#pragma once

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <string>

namespace phongcheck {

// Every non-finite number in `j` written as its string, in place.
template <typename Json>
void nonFiniteAsStrings(Json& j) {
  if (j.is_number_float()) {
    const double v = j.template get<double>();
    if (std::isnan(v)) j = "nan";
    else if (std::isinf(v)) j = v > 0 ? "inf" : "-inf";
  } else if (j.is_structured()) {
    for (auto& v : j) nonFiniteAsStrings(v);
  }
}

// A number as either encoding writes it: a number, null (NaN), or one of
// the three strings. Throws nlohmann::json::exception on anything else.
template <typename Json>
[[nodiscard]] double numberFrom(const Json& j) {
  if (j.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!j.is_string()) return j.template get<double>();
  const auto& s = j.template get_ref<const std::string&>();
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  throw nlohmann::json::type_error::create(302, "a number, null, \"nan\", \"inf\" or \"-inf\" was expected, not \"" + s + "\"", nullptr);
}

}  // namespace phongcheck
