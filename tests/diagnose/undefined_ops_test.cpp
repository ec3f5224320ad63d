// The watched program: every undefined-prone operation routed through a
// wrapper, still valid GLSL ES with the same lines, and flags that come
// back out of alpha exactly.
#include "harness/diagnose/undefined_ops.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace {

using namespace phongcheck;

const char* kVertex =
    "attribute vec4 a_Position;\nattribute vec3 a_Normal;\nuniform mat4 u_Mvp;\nuniform vec3 u_Light;\nvarying vec3 v_Colour;\n"
    "void main() {\n"
    "  vec3 n = normalize(a_Normal);\n"
    "  v_Colour = vec3(max(pow(dot(n, u_Light), 8.0), 0.0));\n"
    "  gl_Position = u_Mvp * a_Position;\n"
    "}\n";

const char* kFragment =
    "precision mediump float;\nvarying vec3 v_Colour;\nuniform float u_D;\n"
    "vec3 shade(vec3 c) { return c / u_D; }\n"
    "void main() {\n"
    "  if (u_D < 0.0) { gl_FragColor = vec4(1.0); return; }\n"
    "  float s = sqrt(u_D); s /= u_D - 1.0;\n"
    "  gl_FragColor = vec4(shade(v_Colour) * inversesqrt(s), 1.0);\n"
    "}\n";

int lines(const std::string& s) { return int(std::count(s.begin(), s.end(), '\n')); }

ValidationResult validate(Validator& v, const std::string& vertex, const std::string& fragment, int webgl = 1) {
  ShaderPair pair{{"a.vert", vertex}, {"a.frag", fragment}};
  pair.target.webgl = webgl;
  return v.validate(pair);
}

TEST(UndefinedOps, TheWatchedProgramIsValidGlslWithTheSameLines) {
  auto validator = makeGlslangValidator();
  const auto validated = validate(*validator, kVertex, kFragment);
  ASSERT_TRUE(validated.ok());
  const auto watched = watchUndefinedOperations(validated);
  ASSERT_TRUE(watched);
  std::vector<std::string> seen;
  for (const auto& op : watched->operations)
    seen.push_back(std::string(stageName(op.stage)) + ":" + std::to_string(op.where.line) + " " + op.text + (op.hiddenBy.empty() ? "" : " [" + op.hiddenBy + "]"));
  EXPECT_EQ(seen, (std::vector<std::string>{
                      "vertex:7 normalize(a_Normal)",
                      "vertex:8 pow(dot(n, u_Light), 8.0) [max]",
                      "fragment:4 … / u_D",
                      "fragment:7 sqrt(u_D)",
                      "fragment:7 … / u_D - 1.0",
                      "fragment:8 inversesqrt(s)",
                  }));
  EXPECT_EQ(lines(watched->vertexText), lines(validated.vertex.text));
  EXPECT_EQ(lines(watched->fragmentText), lines(validated.fragment.text));
  // The compilers' judgement of the rewritten program: glslang, both stages and the link.
  const auto again = validator->validate({{"w.vert", watched->vertexText}, {"w.frag", watched->fragmentText}});
  for (const auto& d : again.diagnostics) ADD_FAILURE() << d.message;
  EXPECT_TRUE(again.ok());
  // The early return runs the emit first.
  EXPECT_NE(watched->fragmentText.find("{ pc_ubemit(); return; }"), std::string::npos);
}

// Seen in an outside course project: H = normalize(normalize(E - P) + L).
// Both calls took the inner one's name, so the rewrite replaced it twice
// and did not validate ('pc_ubw4_CameraPos'): nothing was watched.
TEST(UndefinedOps, ANormalizeInsideANormalizeIsTwoOperations) {
  auto validator = makeGlslangValidator();
  const std::string vertex =
      "attribute vec4 a_Position;\nuniform vec3 u_CameraPos;\nuniform vec3 u_L;\nvarying vec3 v_H;\n"
      "void main() {\n"
      "  v_H = normalize(normalize(u_CameraPos - a_Position.xyz) + u_L);\n"
      "  gl_Position = a_Position;\n"
      "}\n";
  const std::string fragment = "precision mediump float;\nvarying vec3 v_H;\nvoid main() { gl_FragColor = vec4(v_H, 1.0); }\n";
  const auto validated = validate(*validator, vertex, fragment);
  ASSERT_TRUE(validated.ok());
  const auto watched = watchUndefinedOperations(validated);
  ASSERT_TRUE(watched);
  std::vector<std::string> seen;
  for (const auto& op : watched->operations) seen.push_back(op.text);
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(seen, (std::vector<std::string>{"normalize(normalize(u_CameraPos - a_Position.xyz) + u_L)", "normalize(u_CameraPos - a_Position.xyz)"}));
  const auto again = validator->validate({{"w.vert", watched->vertexText}, {"w.frag", watched->fragmentText}});
  for (const auto& d : again.diagnostics) ADD_FAILURE() << d.message;
  EXPECT_TRUE(again.ok());
}

// A value nothing reads changes no pixel, undefined or not: its operations
// are not watched (an outside project's unused `att0`, made from pow of a
// lamp's coordinates, failed a correct step). What feeds an output, a
// varying, a condition or a call of the program's own is watched.
TEST(UndefinedOps, AnOperationWhoseValueNothingReadsIsNotWatched) {
  auto validator = makeGlslangValidator();
  const auto validated = validate(*validator,
      "attribute vec4 a_Position;\nuniform vec3 u_Lamp;\nuniform float u_k;\nvarying float v_a;\n"
      "float halved(float x) { return x / u_k; }\n"
      "void main() {\n"
      "  float r = sqrt(pow(u_Lamp.x, 2.0) + pow(u_Lamp.y, 2.0));\n"   // 7: read only by att
      "  float att = 1.0 / (1.0 + 0.0 * r);\n"                          // 8: read by nothing
      "  float used = pow(u_k, 3.0);\n"                                  // 9: reaches v_a
      "  float sum = 0.0; sum += log(u_k); sum += 1.0;\n"               // 10: read only by itself
      "  if (sqrt(u_k) > 1.0) used += 1.0;\n"                           // 11: a condition
      "  float viaCall = halved(normalize(u_Lamp).x);\n"                  // 12: an argument of the program's own function
      "  v_a = used;\n"
      "  gl_Position = a_Position;\n"
      "}\n",
      "precision mediump float;\nvarying float v_a;\nvoid main() { gl_FragColor = vec4(v_a); }\n");
  ASSERT_TRUE(validated.ok());
  std::vector<std::pair<int, bool>> seen;  // line, dead
  for (const auto& op : validated.vertexFacts.operations) seen.push_back({validated.vertex.map(op.line).line, op.dead});
  const std::vector<std::pair<int, bool>> expected{{5, false}, {7, true}, {7, true}, {7, true}, {8, true},
                                                   {9, false}, {10, true}, {11, false}, {12, false}};
  EXPECT_EQ(seen, expected);
  const auto watched = watchUndefinedOperations(validated);
  ASSERT_TRUE(watched);
  for (const auto& op : watched->operations) EXPECT_NE(op.where.line, 7) << "a dead operation is watched";
}

TEST(UndefinedOps, NothingToWatchLeavesTheProgramAlone) {
  auto validator = makeGlslangValidator();
  const auto validated = validate(*validator, "attribute vec4 p;\nvoid main() { gl_Position = p; }\n",
                                  "precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0 / 2.0); }\n");
  ASSERT_TRUE(validated.ok());
  EXPECT_FALSE(watchUndefinedOperations(validated));
}

TEST(UndefinedOps, AMacroMadeOperationMeansNoWatchRatherThanHalfAWatch) {
  auto validator = makeGlslangValidator();
  const auto validated = validate(*validator, "attribute vec4 p;\nvoid main() { gl_Position = p; }\n",
                                  "precision mediump float;\nuniform float u;\n#define P(x) pow(x, 2.0)\n"
                                  "void main() { gl_FragColor = vec4(P(u), sqrt(u), 0.0, 1.0); }\n");
  ASSERT_TRUE(validated.ok());
  EXPECT_FALSE(watchUndefinedOperations(validated));
}

TEST(UndefinedOps, EsThreeHundredWritesItsOwnOutput) {
  auto validator = makeGlslangValidator();
  const auto validated = validate(*validator, "#version 300 es\nin vec4 p;\nout float v;\nvoid main() { v = sqrt(p.x); gl_Position = p; }\n",
                                  "#version 300 es\nprecision mediump float;\nin float v;\nout vec4 colour;\n"
                                  "void main() { colour = vec4(log(v)); }\n", 2);
  ASSERT_TRUE(validated.ok());
  const auto watched = watchUndefinedOperations(validated);
  ASSERT_TRUE(watched);
  EXPECT_NE(watched->fragmentText.find("colour.a = 4.0 * pc_ubbits"), std::string::npos);
  const auto again = validate(*validator, watched->vertexText, watched->fragmentText, 2);
  for (const auto& d : again.diagnostics) ADD_FAILURE() << d.message;
}

TEST(UndefinedOps, FlagsComeOutOfAlphaAndAlphaGoesBack) {
  FloatImage image{4, 1, {0.5f, 0.5f, 0.5f, 1.0f,                 // background or unflagged, alpha 1
                          0.5f, 0.5f, 0.5f, 4.0f * 5.0f + 1.0f,  // bits 0 and 2, alpha was 1
                          0.5f, 0.5f, 0.5f, 4.0f * 1048575.0f + 2.0f,  // all twenty bits, alpha was not 1
                          0.5f, 0.5f, 0.5f, 0.25f}};             // not the emit's: left alone
  const auto flags = takeUndefinedFlags(image);
  EXPECT_EQ(flags, (std::vector<std::uint32_t>{0u, 5u, 1048575u, 0u}));
  EXPECT_EQ(image.rgba[7], 1.0f);
  EXPECT_EQ(image.rgba[11], 0.0f);
  EXPECT_EQ(image.rgba[15], 0.25f);
}

}  // namespace
