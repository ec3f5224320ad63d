// WebGL's device limits at their defaults, the minimums every WebGL 1 device
// guarantees (the browser-agreement test checks them at Chromium's own,
// much larger limits), and the GLSL ES 1.00 §A.7 packing they rest on.
#include "harness/validate/glslang_resource_limits.h"
#include "harness/validate/validator.h"
#include "harness/validate/webgl_text.h"

#include <gtest/gtest.h>

namespace {

using namespace phongcheck;
using glslang_detail::firstUnpacked;

TEST(VaryingPacking, AppendixA7) {
  // Four vec4 rows, then a vec3 and a float share a row, vec2s pair up.
  EXPECT_EQ(firstUnpacked({{"a", 4, 1}, {"b", 3, 1}, {"c", 1, 1}, {"d", 2, 1}, {"e", 2, 1}}, 3), "");
  // 8 rows hold 8 vec3 and 8 floats beside them, not a ninth float.
  std::vector<glslang_detail::PackedVarying> vec3s;
  for (int i = 0; i < 8; ++i) vec3s.push_back({"v" + std::to_string(i), 3, 1});
  auto withFloats = vec3s;
  for (int i = 0; i < 8; ++i) withFloats.push_back({"f" + std::to_string(i), 1, 1});
  EXPECT_EQ(firstUnpacked(withFloats, 8), "");
  withFloats.push_back({"f8", 1, 1});
  EXPECT_EQ(firstUnpacked(withFloats, 8), "f8");
  // A mat4 takes four whole rows: two fit in 8, with nothing beside them.
  EXPECT_EQ(firstUnpacked({{"m", 4, 4}, {"n", 4, 4}, {"x", 1, 1}}, 8), "x");
  // A float[3] array needs three rows of one column.
  EXPECT_EQ(firstUnpacked({{"a", 4, 6}, {"w", 1, 3}}, 8), "w");
}

ValidationResult validate(const std::string& vertex, const std::string& fragment, WebglLimits limits = {}) {
  auto validator = makeGlslangValidator();
  ShaderPair pair{{"a.vert", vertex}, {"a.frag", fragment}};
  pair.target.limits = limits;
  return validator->validate(pair);
}

const std::string kVertex = "attribute vec4 a_Position;\nvoid main() { gl_Position = a_Position; }\n";

TEST(WebglLimits, SixteenFragmentUniformVectorsByDefault) {
  const auto fragment = [](int n) {
    return "precision mediump float;\nuniform vec4 u_Table[" + std::to_string(n) + "];\nvoid main() { gl_FragColor = u_Table[" +
           std::to_string(n - 1) + "]; }\n";
  };
  EXPECT_TRUE(validate(kVertex, fragment(16)).ok());
  const auto over = validate(kVertex, fragment(17));
  ASSERT_FALSE(over.ok());
  EXPECT_EQ(over.diagnostics.front().line, 2);
  EXPECT_NE(over.diagnostics.front().message.find("17 uniform vectors"), std::string::npos) << over.diagnostics.front().message;
  EXPECT_NE(over.diagnostics.front().message.find("MAX_FRAGMENT_UNIFORM_VECTORS = 16"), std::string::npos);
  WebglLimits course;
  course.maxFragmentUniformVectors = 64;
  EXPECT_TRUE(validate(kVertex, fragment(17), course).ok());
  // Declared and never used counts nowhere.
  EXPECT_TRUE(validate(kVertex, "precision mediump float;\nuniform vec4 u_Table[100];\nvoid main() { gl_FragColor = vec4(1.0); }\n").ok());
}

TEST(WebglLimits, EightAttributeSlotsByDefault) {
  const auto vertex = [](int mats) {
    std::string decl, sum = "vec4(0.0)";
    for (int i = 0; i < mats; ++i) decl += "attribute mat4 a_M" + std::to_string(i) + ";\n", sum += " + a_M" + std::to_string(i) + "[0]";
    return decl + "void main() { gl_Position = " + sum + "; }\n";
  };
  const std::string fragment = "precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n";
  EXPECT_TRUE(validate(vertex(2), fragment).ok());
  const auto over = validate(vertex(3), fragment);
  ASSERT_FALSE(over.ok());
  EXPECT_NE(over.diagnostics.front().message.find("12 attribute slots"), std::string::npos) << over.diagnostics.front().message;
}

// What a pair uses, as init writes it into a manifest's [webgl] table: the
// least limits at which it links, whether or not it links at these.
TEST(WebglLimits, APairSaysWhatItUses) {
  const std::string vertex =
      "attribute vec4 a_Position;\nattribute mat3 a_Frame;\nuniform mat4 u_Mvp;\nvarying vec3 v_a;\nvarying float v_b;\nvarying vec2 v_c;\n"
      "void main() { v_a = a_Frame[0]; v_b = 1.0; v_c = vec2(0.0); gl_Position = u_Mvp * a_Position; }\n";
  const std::string fragment =
      "precision mediump float;\nuniform vec3 u_Lamps[20];\nvarying vec3 v_a;\nvarying float v_b;\nvarying vec2 v_c;\n"
      "void main() { gl_FragColor = vec4(u_Lamps[19] + v_a * v_b + vec3(v_c, 0.0), 1.0); }\n";
  const auto result = validate(vertex, fragment);
  EXPECT_FALSE(result.ok());                               // 20 > 16 fragment uniform vectors
  EXPECT_EQ(result.uses.maxFragmentUniformVectors, 20);
  EXPECT_EQ(result.uses.maxVertexUniformVectors, 4);       // a mat4: four
  EXPECT_EQ(result.uses.maxVertexAttribs, 4);              // a vec4 and a mat3's three
  EXPECT_EQ(result.uses.maxVaryingVectors, 2);             // vec3 + float in a row, the vec2 in the next
}

// Seen in an outside course project: a lamp loop reads a material array of
// one at the loop's index, so i = 1 reads past its end, which GLSL ES
// leaves undefined (a browser may clamp the index, another read 0). The
// loop's bounds are constants (Appendix A), so the range is known: a
// warning at the index, naming the range and the array's size.
TEST(LoopIndex, AnArrayReadPastItsEndByALoopIndexIsAWarning) {
  const std::string fragment =
      "precision mediump float;\nuniform vec3 u_K[1];\nuniform vec3 u_L[2];\n"
      "void main() {\n"
      "  vec3 c = vec3(0.0);\n"
      "  for (int i = 0; i < 2; i++) {\n"
      "    c += u_L[i] * u_K[i];\n"
      "  }\n"
      "  for (int j = 2; j >= 0; j--) c += u_L[j];\n"
      "  gl_FragColor = vec4(c, 1.0);\n"
      "}\n";
  const auto result = validate(kVertex, fragment);
  EXPECT_TRUE(result.ok());  // a warning: WebGL links it, and what it reads is undefined
  std::vector<std::string> seen;
  for (const auto& d : result.diagnostics)
    if (d.message.find("past its last element") != std::string::npos) seen.push_back(std::to_string(d.line) + ": " + d.message);
  ASSERT_EQ(seen.size(), 2u) << (seen.empty() ? "" : seen.front());
  EXPECT_NE(seen[0].find("7: u_K[i]: i runs from 0 to 1 (the loop at line 6)"), std::string::npos) << seen[0];
  EXPECT_NE(seen[0].find("u_K has 1 element"), std::string::npos) << seen[0];
  EXPECT_NE(seen[1].find("9: u_L[j]: j runs from 2 to 0"), std::string::npos) << seen[1];
  // Under a mode switch's if, the index is still read past the end.
  const std::string switched =
      "precision mediump float;\nuniform vec3 u_K[1];\nuniform float u_Mode;\n"
      "void main() {\n"
      "  vec3 c = vec3(0.0);\n"
      "  for (int i = 0; i < 2; i++) { if (u_Mode == 1.0) { c += u_K[i]; } else { c -= u_K[i]; } }\n"
      "  gl_FragColor = vec4(c, 1.0);\n"
      "}\n";
  int warned = 0;
  for (const auto& d : validate(kVertex, switched).diagnostics) warned += d.message.find("past its last element") != std::string::npos;
  EXPECT_EQ(warned, 1);  // one line, said once
  // Where the loop may end early, or the index is guarded, its range proves nothing: silent.
  const std::string guarded =
      "precision mediump float;\nuniform vec3 u_K[1];\nuniform int u_n;\n"
      "void main() {\n"
      "  vec3 c = vec3(0.0);\n"
      "  for (int i = 0; i < 4; i++) { if (i >= u_n) break; c += u_K[i]; }\n"
      "  for (int i = 0; i < 4; i++) { if (i < 1) c += u_K[i]; }\n"
      "  for (int i = 0; i < 4; i++) c += i == 0 ? u_K[i] : vec3(0.0);\n"
      "  gl_FragColor = vec4(c, 1.0);\n"
      "}\n";
  for (const auto& d : validate(kVertex, guarded).diagnostics)
    EXPECT_EQ(d.message.find("past its last element"), std::string::npos) << d.line << ": " << d.message;
}

TEST(WebglText, EveryLineKeptAndTheBrowsersWarningsLocated) {
  const std::string fragment =
      "#extension GL_OES_standard_derivatives : enable\n"   // 1: not enabled by the page: a warning
      "precision mediump float;\n"
      "#define SHADE(c) \\\n"                               // 3: continued on 4
      "  ((c) * 0.5)\n"
      "#define LIGHT__GAIN 1.0\n"                          // 5: a warning
      "void main() {\n"
      "  float big = float(4294967296);\n"                 // 7: a warning
      "  gl_FragColor = vec4(SHADE(vec3(big)) * LIGHT__GAIN, undeclared);\n"  // 8: glslang's error, at its line
      "}\n";
  const auto result = validate(kVertex, fragment);
  std::vector<std::pair<int, Severity>> seen;
  for (const auto& d : result.diagnostics) seen.emplace_back(d.line, d.severity);
  const std::vector<std::pair<int, Severity>> expected{{1, Severity::Warning}, {5, Severity::Warning}, {7, Severity::Warning}, {8, Severity::Error}};
  EXPECT_EQ(seen, expected);
}

}  // namespace
