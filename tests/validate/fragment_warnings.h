// The validator's diagnostics of a fragment shader (beside a vertex shader
// that only places the vertex) whose message says `phrase`: for the tests
// of one warning each.
#pragma once

#include "harness/validate/validator.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace phongcheck::test {

inline std::vector<Diagnostic> fragmentWarningsSaying(const std::string& fragment, const std::string& phrase) {
  static const std::string vertex = "attribute vec4 a_Position;\nvoid main() { gl_Position = a_Position; }\n";
  auto validator = makeGlslangValidator();
  const auto result = validator->validate(ShaderPair{{"a.vert", vertex}, {"a.frag", fragment}});
  EXPECT_TRUE(result.ok()) << (result.diagnostics.empty() ? "" : result.diagnostics.front().message);
  std::vector<Diagnostic> out;
  for (const auto& d : result.diagnostics)
    if (d.message.find(phrase) != std::string::npos) out.push_back(d);
  return out;
}

}  // namespace phongcheck::test
