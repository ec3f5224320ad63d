// A local declared again inside a block, written there and never read: the
// outer variable of the same name, read after the block, never gets that
// value (REAL-CODE.md: "shadowed locals that disable a term"). A warning at
// the inner declaration; silent wherever the inner variable is read.
#include "tests/validate/fragment_warnings.h"

#include <gtest/gtest.h>

namespace {

using namespace phongcheck;

std::vector<Diagnostic> hidingWarnings(const std::string& fragment) { return test::fragmentWarningsSaying(fragment, "hides the"); }

TEST(HiddenLocals, ALocalDeclaredAgainAndNeverReadIsAWarning) {
  const auto warned = hidingWarnings(
      "precision mediump float;\nuniform vec3 u_Ks;\nuniform float u_gain;\n"
      "void main() {\n"
      "  vec3 specular = vec3(0.0);\n"                               // 5
      "  if (u_gain > 0.0) {\n"
      "    vec3 specular = u_Ks * u_gain;\n"                         // 7: the outer one stays 0
      "  }\n"
      "  gl_FragColor = vec4(specular, 1.0);\n"
      "}\n");
  ASSERT_EQ(warned.size(), 1u);
  EXPECT_EQ(warned[0].line, 7);
  EXPECT_EQ(warned[0].severity, Severity::Warning);
  EXPECT_NE(warned[0].message.find("`specular` declared here hides the `specular` of line 5"), std::string::npos) << warned[0].message;
  EXPECT_NE(warned[0].message.find("line 9 reads"), std::string::npos) << warned[0].message;

  // In a helper, hiding a parameter.
  const auto inHelper = hidingWarnings(
      "precision mediump float;\nuniform vec3 u_Kd;\n"
      "vec3 lamp(vec3 colour, float nDotL) {\n"
      "  if (nDotL > 0.0) { vec3 colour = colour + u_Kd * nDotL; }\n"  // 4
      "  return colour;\n"
      "}\n"
      "void main() { gl_FragColor = vec4(lamp(vec3(0.1), 0.5), 1.0); }\n");
  ASSERT_EQ(inHelper.size(), 1u);
  EXPECT_EQ(inHelper[0].line, 4);
}

TEST(HiddenLocals, SilentWhereTheInnerOneIsReadOrNothingIsHidden) {
  const auto none = hidingWarnings(
      "precision mediump float;\nuniform vec3 u_K[2];\nuniform vec3 u_Kd;\n"
      "void main() {\n"
      "  vec3 c = vec3(0.0);\n"
      "  for (int i = 0; i < 2; i++) c += u_K[i];\n"
      "  for (int i = 0; i < 2; i++) c -= 0.5 * u_K[i];\n"         // a second i: siblings, nothing hidden
      "  vec3 total = c;\n"
      "  { vec3 c = u_Kd * 2.0; total += c; }\n"                   // hides c, but is read: on purpose
      "  { vec3 u_Kd = vec3(1.0); total *= u_Kd; }\n"              // hides a uniform, read
      "  { vec3 u_Kd = vec3(0.5); }\n"                            // hides a uniform, never read: a global is not said
      "  vec3 unused = u_Kd;\n"                                    // written, never read, hides nothing
      "  gl_FragColor = vec4(total + c, 1.0);\n"
      "}\n");
  for (const auto& d : none) ADD_FAILURE() << d.line << ": " << d.message;
}

}  // namespace
