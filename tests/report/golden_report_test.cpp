// Golden reports: one run made by hand (a pass, a pixel failure with its
// worst pixel and NaN, an invalid step with diagnostics, a timeout, and a
// step whose strings hold an escape sequence and a byte that is not UTF-8)
// written as the terminal, the JSON and the JUnit report, each compared with
// golden/run.{txt,json,xml}. A format change is a reviewed diff: run with
// PHONGCHECK_UPDATE_GOLDEN=1 to rewrite the files.
#include "harness/core/clean_text.h"
#include "harness/report/json_report.h"
#include "harness/report/json_text.h"
#include "harness/report/junit_report.h"
#include "harness/report/terminal_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using namespace phongcheck;

const fs::path kGolden = PHONGCHECK_TESTS_DIR "/report/golden";

SceneResult scene(const std::string& name, Status status) {
  SceneResult s;
  s.name = name;
  s.status = status;
  s.tolerance = 1.0 / 255.0;
  s.drawMs = 2.5, s.referenceMs = 3.25, s.compareMs = 0.5;
  return s;
}

RunResult handMadeRun() {
  RunResult run;
  run.renderer = "llvmpipe (test)";

  StepResult pass;
  pass.id = "1-normals";
  pass.status = Status::Pass;
  pass.timings = {0.5, 2.0, 30.0};
  SceneResult front = scene("front", Status::Pass);
  front.comparison = Comparison{};
  front.comparison->comparedPixels = 9000;
  front.comparison->maxError = 1e-5;
  pass.scenes.push_back(front);
  run.steps.push_back(pass);

  StepResult fail;
  fail.id = "3-specular";
  fail.status = Status::Fail;
  fail.timings = {0.75, 2.5, 28.0};
  SceneResult offaxis = scene("offaxis", Status::Fail);
  Comparison c;
  c.comparedPixels = 9000, c.edgePixels = 120, c.failingPixels = 412, c.nanPixels = 3;
  c.maxError = 0.31, c.rmse = 0.02;
  c.worst = PixelDifference{140, 97, {0.9, 0.8, 0.3}, {0.6, 0.5, 0.1}, 0.3, 1.0 / 255.0, 0.3 - 1.0 / 255.0};
  c.firstNan = PixelDifference{12, 40, {0.1, 0.2, 0.3}, {NAN, NAN, NAN}, NAN, 0.0};
  offaxis.comparison = c;
  offaxis.reason = "412 of 9120 pixels wrong: 409 off by more than 0.00392157; worst at (140, 97)";
  offaxis.diagnosis = "looks like the specular term without max(0, R·V)";
  fail.scenes.push_back(offaxis);
  fail.diagnosis = "scene offaxis: looks like the specular term without max(0, R·V)";
  fail.findings.push_back({"term-fit", "the specular term is 2× the lecture's: explains 405 of the 412 failing pixels", "specular[0]",
                           phongcheck::Certainty::Likely, "offaxis", "", 0, 405, 412, {{"scale", {2.0}}}});
  fail.findings.push_back({"undefined-operation", "pow(rDotV, u_Kshiny) at f.frag:25: its base is negative", "pow(rDotV, u_Kshiny)",
                           phongcheck::Certainty::Proven, "offaxis", "f.frag", 25, 37, 37, {}});
  fail.warnings.push_back("u_Lamp1Pos: bound, but the scene has one light");
  run.steps.push_back(fail);

  StepResult invalid;
  invalid.id = "4-phong-diffuse";
  invalid.status = Status::Invalid;
  invalid.reason = "the shaders do not compile or link (glslang)";
  invalid.diagnostics.push_back({"ProjC.js", 112, 5, Severity::Error, "'dif' : no such field in structure 'u_MatlSet'", "glslang"});
  invalid.diagnostics.push_back({"ProjC.js", 118, 0, Severity::Warning, "a warning without a column", "phongcheck"});
  run.steps.push_back(invalid);

  StepResult timeout;
  timeout.id = "5-emissive";
  timeout.status = Status::Timeout;
  timeout.reason = "did not finish within 5 s (an endless or very long loop in a shader?); its worker was stopped";
  run.steps.push_back(timeout);

  StepResult hostile;
  hostile.id = "5-two-lights";
  hostile.status = Status::Invalid;
  hostile.reason = "this step's shader sources cannot be used";
  hostile.diagnostics.push_back({"bad\x1b[31m\xff" "dir/n.frag", 3, 30, Severity::Error, "'\x01' : unexpected token", "glslang"});
  run.steps.push_back(hostile);

  run.status = Status::Timeout;
  return run;
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void expectGolden(const std::string& name, const std::string& actual) {
  const fs::path golden = kGolden / name;
  if (const char* update = std::getenv("PHONGCHECK_UPDATE_GOLDEN"); update && std::string(update) == "1") {
    std::ofstream(golden, std::ios::binary) << actual;
    GTEST_SKIP() << "rewrote " << golden;
  }
  ASSERT_TRUE(fs::exists(golden)) << "no golden file; run with PHONGCHECK_UPDATE_GOLDEN=1 and review it";
  EXPECT_EQ(actual, readFile(golden)) << name;
}

TEST(GoldenReport, Terminal) {
  std::ostringstream out;
  printTerminalReport(out, handMadeRun());
  expectGolden("run.txt", cleanText(out.str()));  // main() cleans the terminal in the same way
}

TEST(GoldenReport, Json) { expectGolden("run.json", jsonText(toJson(handMadeRun()), 2)); }

TEST(GoldenReport, Junit) { expectGolden("run.xml", toJunitXml(handMadeRun(), "phongcheck")); }

}  // namespace
