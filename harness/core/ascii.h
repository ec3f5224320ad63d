// ASCII case folding for names (GLSL identifiers, file extensions): the
// one place it is written, so every comparison "in any case" folds alike.
#pragma once

#include <cctype>
#include <string>

namespace phongcheck {

[[nodiscard]] inline std::string asciiLower(std::string text) {
  for (char& c : text) c = char(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace phongcheck
