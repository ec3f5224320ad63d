// The largest shader of each shape that Chromium's WebGL 1 (ANGLE) still
// compiles, measured by bisection in the browser (Chromium 156, December
// 2026): phongcheck's depth and call-stack limits must put the line in the
// same place, one more being refused.
#include "harness/validate/validator.h"

#include <gtest/gtest.h>

#include <functional>

namespace {

using namespace phongcheck;

std::string times(const std::string& s, int n, const std::string& between = "") {
  std::string out;
  for (int i = 0; i < n; ++i) out += (i ? between : "") + s;
  return out;
}

const std::string kVertex = "attribute vec4 a_Position;\nvarying vec3 v_Normal;\nvoid main() { v_Normal = a_Position.xyz; gl_Position = a_Position; }\n";
const std::string kHead = "precision mediump float;\nvarying vec3 v_Normal;\n";

struct Shape {
  const char* name;
  int browserLargest;
  std::function<std::string(int)> fragment;
};

const Shape kShapes[] = {
    {"nested ifs", 126, [](int n) { return kHead + "void main() {\n vec3 c = v_Normal;\n" + times("if (c.x > 0.1) {\n", n) + "c *= 0.5;\n" + times("}\n", n) + " gl_FragColor = vec4(c, 1.0);\n}\n"; }},
    {"ifs without braces", 126, [](int n) { return kHead + "void main() {\n vec3 c = v_Normal;\n" + times("if (c.x > 0.1)\n", n) + "c *= 0.5;\n gl_FragColor = vec4(c, 1.0);\n}\n"; }},
    {"sum declared", 252, [](int n) { return kHead + "void main() {\n float a = v_Normal.x;\n float s = " + times("a", n, " + ") + ";\n gl_FragColor = vec4(vec3(s), 1.0);\n}\n"; }},
    {"sum assigned", 253, [](int n) { return kHead + "void main() {\n float a = v_Normal.x; float s;\n s = " + times("a", n, " + ") + ";\n gl_FragColor = vec4(vec3(s), 1.0);\n}\n"; }},
    {"sum of swizzles", 251, [](int n) { return kHead + "void main() {\n vec3 c = v_Normal;\n float s = " + times("c.x", n, " + ") + ";\n gl_FragColor = vec4(c * s, 1.0);\n}\n"; }},
    {"nested calls", 251, [](int n) { return kHead + "void main() {\n float a = v_Normal.x;\n float s = " + times("abs(", n) + "a" + times(")", n) + ";\n gl_FragColor = vec4(vec3(s), 1.0);\n}\n"; }},
    {"nested ternaries", 250, [](int n) { return kHead + "void main() {\n float a = v_Normal.x;\n float s = " + times("a > 0.5 ? a : (", n) + "a" + times(")", n) + ";\n gl_FragColor = vec4(vec3(s), 1.0);\n}\n"; }},
    {"nested for loops", 126, [](int n) {
       std::string open;
       for (int i = 0; i < n; ++i) open += "for (int i" + std::to_string(i) + " = 0; i" + std::to_string(i) + " < 1; i" + std::to_string(i) + "++) {\n";
       return kHead + "void main() {\n float s = 0.0;\n" + open + "s += 0.1;\n" + times("}\n", n) + " gl_FragColor = vec4(vec3(s), 1.0);\n}\n"; }},
    {"nested blocks", 252, [](int n) { return kHead + "void main() {\n float s = 0.0;\n" + times("{\n", n) + "s += 0.1;\n" + times("}\n", n) + " gl_FragColor = vec4(vec3(s), 1.0);\n}\n"; }},
    {"a chain of calls", 255, [](int n) {  // f0 … f(n-1) called from main: n + 1 functions on the stack
       std::string chain = "float f0(float x) { return x; }\n";
       for (int i = 1; i < n; ++i) chain += "float f" + std::to_string(i) + "(float x) { return f" + std::to_string(i - 1) + "(x); }\n";
       return kHead + chain + "void main() { gl_FragColor = vec4(vec3(f" + std::to_string(n - 1) + "(v_Normal.x)), 1.0); }\n"; }},
};

TEST(Complexity, TheBrowsersLineIsOurs) {
  auto validator = makeGlslangValidator();
  for (const Shape& shape : kShapes) {
    const auto accepts = [&](int n) {
      ShaderPair pair{{"a.vert", kVertex}, {"a.frag", shape.fragment(n)}};
      return validator->validate(pair).ok();
    };
    EXPECT_TRUE(accepts(shape.browserLargest)) << shape.name << " at " << shape.browserLargest;
    EXPECT_FALSE(accepts(shape.browserLargest + 1)) << shape.name << " at " << shape.browserLargest + 1;
    if (!accepts(shape.browserLargest) || accepts(shape.browserLargest + 1)) {
      int lo = 1, hi = 700;
      while (hi - lo > 1) (accepts((lo + hi) / 2) ? lo : hi) = (lo + hi) / 2;
      ADD_FAILURE() << shape.name << ": phongcheck's largest is " << lo << ", the browser's " << shape.browserLargest;
    }
  }
}

TEST(Complexity, SaysWhereAndWhy) {
  auto validator = makeGlslangValidator();
  ShaderPair pair{{"a.vert", kVertex}, {"deep.frag", kShapes[0].fragment(127)}};
  const auto result = validator->validate(pair);
  ASSERT_FALSE(result.ok());
  const auto& d = result.diagnostics.front();
  EXPECT_EQ(d.file, "deep.frag");
  EXPECT_GT(d.line, 100);  // at the innermost if, not line 1
  EXPECT_NE(d.message.find("Expression too complex"), std::string::npos) << d.message;
}

}  // namespace
