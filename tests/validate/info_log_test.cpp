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
