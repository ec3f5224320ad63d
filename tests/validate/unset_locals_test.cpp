// A local read before anything is written to it: GLSL ES leaves its value
// undefined, and llvmpipe folded such a sum to a constant (no light reached
// the colour). A warning where the read surely runs first; silent wherever
// a write may come first, or the read may not run.
#include "tests/validate/fragment_warnings.h"

#include <gtest/gtest.h>

namespace {

using namespace phongcheck;

std::vector<Diagnostic> unsetWarnings(const std::string& fragment) { return test::fragmentWarningsSaying(fragment, "before anything is written to it"); }

TEST(UnsetLocals, ASumStartedWithNoValueIsAWarningAtItsFirstRead) {
  const auto warned = unsetWarnings(
      "precision mediump float;\nuniform vec3 u_Kd[2];\nuniform float u_gain;\n"
      "float scaled(float x) { float y; y = y * x; return y; }\n"   // 4: y read to compute what y is given
      "void main() {\n"
      "  vec3 diffuse;\n"
      "  for (int i = 0; i < 2; i++) {\n"
      "    diffuse += u_Kd[i];\n"                                   // 8
      "  }\n"
      "  float n;\n"
      "  n++;\n"                                                    // 11
      "  gl_FragColor = vec4(diffuse * scaled(u_gain) * n, 1.0);\n"
      "}\n");
  ASSERT_EQ(warned.size(), 3u);
  EXPECT_EQ(warned[0].line, 4);
  EXPECT_NE(warned[0].message.find("`y` is read here"), std::string::npos) << warned[0].message;
  EXPECT_NE(warned[0].message.find("(`float y = 0.0;`)"), std::string::npos) << warned[0].message;
  EXPECT_EQ(warned[1].line, 8);
  EXPECT_EQ(warned[1].severity, Severity::Warning);
  EXPECT_NE(warned[1].message.find("(`vec3 diffuse = vec3(0.0);`)"), std::string::npos) << warned[1].message;
  EXPECT_EQ(warned[2].line, 11);
}

TEST(UnsetLocals, SilentWhereAWriteMayComeFirstOrTheReadMayNotRun) {
  const auto none = unsetWarnings(
      "precision mediump float;\nuniform vec3 u_Kd[2];\nuniform int u_mode;\nuniform float u_gain;\n"
      "void fill(out vec3 v) { v = vec3(u_gain); }\n"
      "void main() {\n"
      "  vec3 a = vec3(0.0);\n"                                         // given a value where declared
      "  vec3 b; b = u_Kd[0];\n"                                        // written first
      "  vec3 c; if (u_mode == 1) c = u_Kd[0]; else c = u_Kd[1];\n"    // written first on each path
      "  vec3 d; fill(d);\n"                                            // an out parameter writes it
      "  vec3 e; if (u_mode == 2) e += u_Kd[0];\n"                     // the read may not run
      "  vec3 prev; vec3 f = vec3(0.0);\n"
      "  for (int i = 0; i < 2; i++) {\n"
      "    if (i > 0) f += prev;\n"                                     // a pass before wrote it
      "    prev = u_Kd[i];\n"
      "  }\n"
      "  vec3 g; for (int i = 0; i < 0; i++) g += u_Kd[i];\n"          // a loop that never runs
      "  vec3 h; for (int i = 0; i < 2; i++) { if (u_Kd[i].x > 0.5) continue; h += u_Kd[i]; }\n"  // after a continue
      "  vec3 k; bool on = u_gain > 0.0 && (k += u_Kd[0]).x > 0.0;\n"  // the right of && may not run
      "  gl_FragColor = vec4(a + b + c + d + e + f + g + h + k + vec3(on), 1.0);\n"
      "}\n");
  for (const auto& d : none) ADD_FAILURE() << d.line << ": " << d.message;
}

}  // namespace
