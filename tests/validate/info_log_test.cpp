#include "harness/validate/info_log.h"

#include <gtest/gtest.h>

namespace {

using phongcheck::prepareForCompile;

TEST(SourcePreparation, InsertsVersionAndMapsLinesBack) {
  // No #version: one line is inserted, so compiler line N is user line N-1.
  const auto prepared = prepareForCompile({"a.frag", "precision mediump float;\nvoid main() {}\n"});
  EXPECT_TRUE(prepared.versionInserted);
  EXPECT_EQ(prepared.text.rfind("#version 100\n", 0), 0u);
  EXPECT_EQ(prepared.map(3).line, 2);
  EXPECT_EQ(prepared.map(1).line, 1);  // the inserted line belongs to line 1
  EXPECT_EQ(prepared.map(3).file, "a.frag");
}

TEST(SourcePreparation, KeepsAVersionLineAfterComments) {
  const auto prepared = prepareForCompile({"a.frag", "/* x */ // y\n#version 300 es\nvoid main() {}\n"});
  EXPECT_FALSE(prepared.versionInserted);
  EXPECT_EQ(prepared.esVersion, 300);
  EXPECT_EQ(prepared.map(3).line, 3);
}

TEST(SourcePreparation, DefinesGoAfterTheVersionLineAndMoveNoOtherLine) {
  const phongcheck::ShaderSource plain{"d.frag", "#version 100\nprecision mediump float;\nfloat a[N];\n"};
  const auto defined = phongcheck::withDefines(plain, {{"N", "2"}, {"M", "1.5"}});
  EXPECT_EQ(defined.text, "#version 100\n#define N 2\n#define M 1.5\nprecision mediump float;\nfloat a[N];\n");
  const auto prepared = prepareForCompile(defined);
  EXPECT_FALSE(prepared.versionInserted);
  EXPECT_EQ(prepared.map(2).line, 1);  // an inserted line belongs to the #version line
  EXPECT_EQ(prepared.map(5).line, 3);  // the user's line 3 is still line 3 in messages
  // No #version: the defines come first, and #version 100 goes before them.
  const auto bare = prepareForCompile(phongcheck::withDefines({"e.frag", "float a[N];"}, {{"N", "2"}}));
  EXPECT_EQ(bare.text, "#version 100\n#define N 2\nfloat a[N];");
  EXPECT_EQ(bare.map(3).line, 1);
  // A #version line that ends the text gets its line break.
  EXPECT_EQ(phongcheck::withDefines({"f.frag", "#version 100"}, {{"N", "2"}}).text, "#version 100\n#define N 2\n");
}

TEST(MesaLog, ErrorsMapToTheUsersLineWithMesasColumn) {
  const auto prepared = prepareForCompile({"b.vert", "void main() {\n  x = 1;\n}\n"});
  // Mesa counts the inserted #version line: its line 3 is the user's line 2.
  const auto d = phongcheck::parseMesaLog("0:3(3): error: `x' undeclared\n0:3(3): warning: something\n", prepared);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(phongcheck::formatDiagnostic(d[0]), "b.vert:2:3: error: `x' undeclared [mesa]");
  EXPECT_EQ(d[1].severity, phongcheck::Severity::Warning);
}

TEST(GlslangLog, ColumnIsTheQuotedTokenAsAWholeWord) {
  const auto prepared = prepareForCompile({"c.frag", "float u_kd2 = u_kd;\n"});
  const auto d = phongcheck::parseGlslangLog("ERROR: shader:2: 'u_kd' : undeclared identifier\n", prepared);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].line, 1);
  EXPECT_EQ(d[0].column, 15);  // not the "u_kd" inside "u_kd2"
}

}  // namespace
