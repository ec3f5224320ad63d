// The one way a JSON document leaves the process: every string in it, keys
// too, cleaned (harness/core/clean_text.h), then dumped.
#pragma once

#include "harness/core/clean_text.h"

#include <nlohmann/json.hpp>

#include <string>

namespace phongcheck {

template <typename Json>
void cleanStrings(Json& j) {
  if (j.is_string()) {
    j = cleanText(j.template get_ref<const std::string&>());
  } else if (j.is_array()) {
    for (auto& v : j) cleanStrings(v);
  } else if (j.is_object()) {
    Json cleaned = Json::object();
    for (auto it = j.begin(); it != j.end(); ++it) {
      cleanStrings(it.value());
      cleaned[cleanText(it.key())] = std::move(it.value());
    }
    j = std::move(cleaned);
  }
}

// The document's text, with a final newline; `indent` as nlohmann's dump.
template <typename Json>
[[nodiscard]] std::string jsonText(Json j, int indent) {
  cleanStrings(j);
  return j.dump(indent) + "\n";
}

}  // namespace phongcheck
