// The GLSL query read from glslang's AST: helpers, multi-declarations and
// code on main's own line are seen (the regular expressions missed them),
// and each operation GLSL ES leaves undefined for some operands comes with
// the text of its operands.
#include "harness/validate/glsl_text.h"
#include "harness/validate/validator.h"

#include <gtest/gtest.h>

namespace {

using namespace phongcheck;

const char* kVertex =
    "attribute vec4 a_Position;\n"
    "attribute vec3 a_Normal;\n"
    "uniform mat4 u_MvpMatrix, u_ModelMatrix;\n"
    "varying vec3 v_Normal;\n"
    "void main() { gl_Position = u_MvpMatrix * a_Position; v_Normal = normalize(a_Normal); }\n";

const char* kFragment =
    "precision mediump float;\n"
    "uniform vec3 u_Ks, u_LightPos;\n"
    "uniform float u_Shiny;\n"
    "varying vec3 v_Normal;\n"
    "float specular(vec3 r, vec3 v) {\n"
    "  return max(pow(dot(r, v), u_Shiny), 0.0);  // the base can be negative\n"
    "}\n"
    "void main() {\n"
    "  vec3 n = normalize( (v_Normal) );\n"
    "  float d = length(u_LightPos);\n"
    "  float att = 1.0 / (1.0 + d*d) / d;\n"
    "  att /= d + 0.5;\n"
    "  if (att > 1.0) return;\n"
    "  gl_FragColor = vec4(u_Ks * specular(n, n) * att / 2.0, 1.0);\n"
    "}\n";

struct Validated {
  ValidationResult result;
  explicit Validated(const char* vertex, const char* fragment) {
    auto validator = makeGlslangValidator();
    result = validator->validate({{"a.vert", vertex}, {"a.frag", fragment}});
  }
  [[nodiscard]] std::string text(const TextSpan& span, const std::string& source) const {
    return span.found() ? source.substr(span.begin, span.end - span.begin) : "(not found)";
  }
};

TEST(GlslFacts, FunctionsIncludeHelpersWithTheirBodies) {
  const Validated v(kVertex, kFragment);
  ASSERT_TRUE(v.result.ok());
  const auto& f = v.result.fragmentFacts;
  ASSERT_EQ(f.functions.size(), 2u);
  EXPECT_EQ(f.functions[0].name, "specular");
  EXPECT_EQ(f.functions[0].returnType, "float");
  EXPECT_EQ(v.text(f.functions[0].definition, v.result.fragment.text).rfind("float specular(", 0), 0u);
  EXPECT_EQ(f.functions[1].name, "main");
  const std::string body = v.text(f.functions[1].body, v.result.fragment.text);
  EXPECT_EQ(body.front(), '{');
  EXPECT_EQ(body.back(), '}');
  // Code on main's own line is inside main's body.
  const auto& vf = v.result.vertexFacts;
  ASSERT_NE(vf.function("main"), nullptr);
  EXPECT_NE(v.text(vf.function("main")->body, v.result.vertex.text).find("gl_Position"), std::string::npos);
}

TEST(GlslFacts, EveryUniformOfAMultiDeclarationWithItsLine) {
  const Validated v(kVertex, kFragment);
  std::vector<std::string> names;
  for (const auto* u : v.result.fragmentFacts.uniforms()) names.push_back(u->name + ":" + u->type + "@" + std::to_string(v.result.fragment.map(u->line).line));
  EXPECT_EQ(names, (std::vector<std::string>{"u_Ks:vec3@2", "u_LightPos:vec3@2", "u_Shiny:float@3"}));
  std::vector<std::string> vertexUniforms;
  for (const auto* u : v.result.vertexFacts.uniforms()) vertexUniforms.push_back(u->name);
  // Declared but never used is still declared.
  EXPECT_EQ(vertexUniforms, (std::vector<std::string>{"u_MvpMatrix", "u_ModelMatrix"}));
}

TEST(GlslFacts, VariablesKnowTheirStorageAndFunction) {
  const Validated v(kVertex, kFragment);
  const auto find = [&](const std::string& name) -> const GlslVariable* {
    for (const auto& x : v.result.fragmentFacts.variables)
      if (x.name == name) return &x;
    return nullptr;
  };
  ASSERT_NE(find("r"), nullptr);
  EXPECT_EQ(find("r")->storage, VariableStorage::Parameter);
  EXPECT_EQ(find("r")->function, "specular");
  ASSERT_NE(find("att"), nullptr);
  EXPECT_EQ(find("att")->storage, VariableStorage::Local);
  EXPECT_EQ(find("att")->function, "main");
  EXPECT_EQ(v.result.fragment.map(find("att")->line).line, 11);
  EXPECT_EQ(find("v_Normal")->storage, VariableStorage::Varying);
  EXPECT_EQ(find("u_Shiny")->precision, "mediump");
}

TEST(GlslFacts, AssignmentsAndTheColourOutput) {
  const Validated v(kVertex, kFragment);
  std::vector<std::string> seen;
  for (const auto& a : v.result.fragmentFacts.assignments) seen.push_back(a.target + a.op + std::to_string(v.result.fragment.map(a.line).line));
  EXPECT_EQ(seen, (std::vector<std::string>{"n=9", "d=10", "att=11", "att/=12", "gl_FragColor=14"}));
  EXPECT_EQ(v.result.fragmentFacts.colourOutput, "gl_FragColor");
  EXPECT_EQ(v.result.vertexFacts.colourOutput, "");
  ASSERT_EQ(v.result.fragmentFacts.mainReturns.size(), 1u);
  EXPECT_EQ(v.result.fragment.text.compare(v.result.fragmentFacts.mainReturns[0], 7, "return;"), 0);
}

TEST(GlslFacts, UndefinedOperationsWithTheirOperandsText) {
  const Validated v(kVertex, kFragment);
  const auto& ops = v.result.fragmentFacts.operations;
  std::vector<std::string> seen;
  for (const auto& op : ops)
    seen.push_back(std::string(undefinedOpName(op.kind)) + "[" + v.text(op.operands, v.result.fragment.text) + "]" +
                   (op.hiddenBy.empty() ? "" : " hidden by " + op.hiddenBy) + " @" + std::to_string(v.result.fragment.map(op.line).line));
  // A division by a non-zero constant cannot be undefined and is left out.
  EXPECT_EQ(seen, (std::vector<std::string>{
                      "pow[dot(r, v), u_Shiny] hidden by max @6",
                      "normalize[ (v_Normal) ] @9",
                      "/[d] @11",
                      "/[(1.0 + d*d)] @11",
                      "/[d + 0.5] @12",
                  }));
  EXPECT_EQ(ops[0].function, "specular");
  EXPECT_EQ(ops[0].operandTypes, (std::vector<std::string>{"float", "float"}));
  EXPECT_EQ(v.text(ops[0].name, v.result.fragment.text), "pow");
  EXPECT_TRUE(ops[4].compoundAssignment);
  ASSERT_EQ(v.result.vertexFacts.operations.size(), 1u);
  EXPECT_EQ(v.text(v.result.vertexFacts.operations[0].operands, v.result.vertex.text), "a_Normal");
  EXPECT_EQ(v.result.vertexFacts.operations[0].operandTypes, (std::vector<std::string>{"vec3"}));
}

TEST(GlslFacts, MatrixTimesAttribute) {
  const Validated v(kVertex, kFragment);
  ASSERT_EQ(v.result.vertexFacts.matrixProducts.size(), 1u);
  const auto& p = v.result.vertexFacts.matrixProducts[0];
  EXPECT_EQ(p.matrix, "u_MvpMatrix");
  EXPECT_EQ(p.vector, "a_Position");
  EXPECT_EQ(p.vectorStorage, VariableStorage::Attribute);
  EXPECT_EQ(p.function, "main");
}

TEST(GlslFacts, AMacroMadeOperationIsListedWithoutText) {
  const Validated v("attribute vec4 p;\nvoid main() { gl_Position = p; }\n",
                    "precision mediump float;\nuniform float u;\n#define SPEC(x) pow(x, 2.0)\n"
                    "void main() { gl_FragColor = vec4(SPEC(u)); }\n");
  ASSERT_TRUE(v.result.ok());
  ASSERT_EQ(v.result.fragmentFacts.operations.size(), 1u);
  // Never a guess: the text at glslang's position is not a pow call, so no span.
  EXPECT_FALSE(v.result.fragmentFacts.operations[0].name.found());
}

}  // namespace

namespace {

// Students write `++i`; WebGL browsers accept it and glslang's ES 1.00
// check did not (the step was `invalid`). The rewrite glslang sees keeps
// every line and the length, and touches nothing but a lone prefix step.
TEST(GlslText, PrefixLoopStepsBecomePostfixInPlace) {
  using phongcheck::glsl_text::withPostfixLoopSteps;
  const std::string text =
      "for (int i = 0; i < 4; ++i) { x += f(++j); }\n"
      "for(int k=3;k>0;--k){}\n"
      "// for (int c = 0; c < 2; ++c) in a comment\n"
      "for (int n = 0; n < 2; ++ n) {}\n"
      "for (int m = 0; m < 2; m++) {}\n";
  const std::string out = withPostfixLoopSteps(text);
  EXPECT_EQ(out,
            "for (int i = 0; i < 4; i++) { x += f(++j); }\n"
            "for(int k=3;k>0;k--){}\n"
            "// for (int c = 0; c < 2; ++c) in a comment\n"
            "for (int n = 0; n < 2;  n++) {}\n"
            "for (int m = 0; m < 2; m++) {}\n");
  EXPECT_EQ(out.size(), text.size());
}

}  // namespace
