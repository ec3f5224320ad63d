// What glslang is given of a WebGL shader keeps every line of it, so every
// message glslang writes points at the student's line.
#include "harness/source/shader_source.h"
#include "harness/validate/glsl_text.h"
#include "harness/validate/webgl_text.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace phongcheck {
namespace {

long linesIn(const std::string& text) { return std::count(text.begin(), text.end(), '\n'); }

// Found by fuzz_glsl_text after 899,141 executions: a loop step `++` with a
// newline before its name was rewritten to `name++` padded with spaces, and
// every message after it pointed a line too high. Then (the fuzzer again,
// in CI's 20 s): the fix kept the count of lines but moved the newline after
// the name, so the name itself went a line up; now the white space leads.
TEST(GlslangText, ALoopStepRewrittenAcrossANewlineKeepsTheLine) {
  EXPECT_EQ(glsl_text::withPostfixLoopSteps("for (int i = 0; i < 3; ++ i) {}"), "for (int i = 0; i < 3;  i++) {}");
  EXPECT_EQ(glsl_text::withPostfixLoopSteps("for (int i = 0; i < 3; ++\n i) {}"), "for (int i = 0; i < 3; \n i++) {}");

  ShaderSource source;
  source.file = "f.frag";
  source.text = "# H built#version 300 colo\xff\xff from the unnormalised l L =igh\x82t \xe2\x88\x92 P.\n"
                "g\"%l\"]\xff" "e's = ve);\n"
                "  for (i   nt i = 0; i . 1; ++\n"
                "gl_FragData); }\n";
  const auto prepared = prepareForCompile(source);
  EXPECT_EQ(linesIn(glsl_text::withPostfixLoopSteps(prepared.text)), linesIn(prepared.text));
  EXPECT_EQ(linesIn(webglTextForGlslang(prepared, {}).text), linesIn(prepared.text));
}

}  // namespace
}  // namespace phongcheck
