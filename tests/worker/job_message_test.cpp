// A worker's message loses nothing the parent reads: every field a step
// result carries to the reports comes back, non-finite numbers with their
// kind (NaN, +Inf, -Inf), and bytes that are not UTF-8 come back replaced
// rather than losing the message.
#include "harness/worker/job_message.h"

#include "harness/pipeline/step_result_json.h"
#include "harness/report/json_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace phongcheck {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// A step with every field the reports read set, and set apart from its default.
StepResult everyField() {
  StepResult step;
  step.id = "4-phong-specular";
  step.status = Status::Fail;
  step.reason = "why";
  step.diagnostics.push_back({"f.frag", 12, 7, Severity::Warning, "a message", "glslang"});
  step.warnings = {"one", "two"};
  step.timings = {1.5, 2.5, 3.5};
  step.diagnosis = "scene front: it";
  step.vertexSource = "a.js:VSHADER";
  step.fragmentSource = "a.js:FSHADER";
  step.checkedSources.push_back({"fragment", "a.js", 40, {"line one", "line two"}, true});
  Finding f{"nan-source", "a claim", "pow", Certainty::Proven, "front", "f.frag", 25, 100, 120, {}};
  f.values.push_back({"first_pixel", {kNan, kInf, -kInf, 0.25}});
  step.findings.push_back(f);

  SceneResult scene;
  scene.name = "front";
  scene.status = Status::Fail;
  scene.reason = "pixels wrong";
  scene.tolerance = 0.004;
  scene.drawMs = 1.25, scene.referenceMs = 2.25, scene.compareMs = 3.25, scene.readbackMs = 4.25;
  scene.artifacts = {"front-actual.png"};
  scene.variant = "blinn";
  scene.diagnosis = "it";
  scene.nanSource = "pow";
  scene.nanSourcePixels = 9;
  Comparison c;
  c.comparedPixels = 1000, c.failingPixels = 10, c.nanPixels = 3, c.infPixels = 2, c.outOfRangePixels = 4, c.edgePixels = 5;
  c.implausibleEdgePixels = 6, c.alphaNotOnePixels = 7, c.stiffPixels = 8;
  c.undefinedByCause[1] = 11;
  c.undefinedPixels = 11;
  c.maxError = kInf, c.rmse = kNan, c.minAllowed = 0.001, c.maxAllowed = 0.01, c.largestShareOfSpread = 0.5;
  c.worst = PixelDifference{3, 4, {0.1, 0.2, 0.3}, {kInf, -kInf, kNan}, kInf, 0.004, kInf};
  c.firstNan = PixelDifference{5, 6, {0.4, 0.5, 0.6}, {kNan, 0.0, 1.0}, kNan, 0.004, kNan};
  scene.comparison = c;
  Divergence d{7, 8, {}};
  d.variables.push_back({"rDotV", "f.frag", 22, {-kInf}, "", "", "R·V", {0.5}, 24});
  scene.probes = d;
  step.scenes.push_back(scene);
  return step;
}

void expectSameNumber(double sent, double got, const char* what) {
  if (std::isnan(sent)) {
    EXPECT_TRUE(std::isnan(got)) << what;
  } else {
    EXPECT_EQ(sent, got) << what;
  }
}

TEST(JobMessage, EveryFieldTheReportsReadComesBack) {
  const StepResult sent = everyField();
  const auto got = decodeJobMessage(encodeJobMessage({true, {sent, "llvmpipe", nlohmann::json{{"k", kInf}}}}));
  ASSERT_TRUE(got);
  EXPECT_TRUE(got->provisional);
  EXPECT_EQ(got->result.renderer, "llvmpipe");
  EXPECT_EQ(got->result.answer.at("k"), "inf");  // an answer's own from_json reads it with numberFrom
  const StepResult& s = got->result.step;
  EXPECT_EQ(s.id, sent.id);
  EXPECT_EQ(s.status, sent.status);
  EXPECT_EQ(s.reason, sent.reason);
  ASSERT_EQ(s.diagnostics.size(), 1u);
  EXPECT_EQ(s.diagnostics[0].file, "f.frag");
  EXPECT_EQ(s.diagnostics[0].line, 12);
  EXPECT_EQ(s.diagnostics[0].column, 7);
  EXPECT_EQ(s.diagnostics[0].severity, Severity::Warning);
  EXPECT_EQ(s.diagnostics[0].message, "a message");
  EXPECT_EQ(s.diagnostics[0].origin, "glslang");
  EXPECT_EQ(s.warnings, sent.warnings);
  EXPECT_EQ(s.timings.validateMs, 1.5);
  EXPECT_EQ(s.timings.compileMs, 2.5);
  EXPECT_EQ(s.timings.firstDrawMs, 3.5);
  EXPECT_EQ(s.diagnosis, sent.diagnosis);
  EXPECT_EQ(s.vertexSource, sent.vertexSource);
  EXPECT_EQ(s.fragmentSource, sent.fragmentSource);
  ASSERT_EQ(s.checkedSources.size(), 1u);
  EXPECT_EQ(s.checkedSources[0].stage, "fragment");
  EXPECT_EQ(s.checkedSources[0].firstLine, 40);
  EXPECT_EQ(s.checkedSources[0].lines, sent.checkedSources[0].lines);
  EXPECT_TRUE(s.checkedSources[0].cut);

  ASSERT_EQ(s.findings.size(), 1u);
  const Finding& f = s.findings[0];
  EXPECT_EQ(f.kind, "nan-source");
  EXPECT_EQ(f.claim, "a claim");
  EXPECT_EQ(f.subject, "pow");
  EXPECT_EQ(f.certainty, Certainty::Proven);
  EXPECT_EQ(f.scene, "front");
  EXPECT_EQ(f.file, "f.frag");
  EXPECT_EQ(f.line, 25);
  EXPECT_EQ(f.pixelsExplained, 100);
  EXPECT_EQ(f.pixelsFailing, 120);
  ASSERT_EQ(f.values.size(), 1u);
  EXPECT_EQ(f.values[0].first, "first_pixel");
  ASSERT_EQ(f.values[0].second.size(), 4u);
  EXPECT_TRUE(std::isnan(f.values[0].second[0]));
  EXPECT_EQ(f.values[0].second[1], kInf);
  EXPECT_EQ(f.values[0].second[2], -kInf);
  EXPECT_EQ(f.values[0].second[3], 0.25);

  ASSERT_EQ(s.scenes.size(), 1u);
  const SceneResult& scene = s.scenes[0];
  const SceneResult& want = sent.scenes[0];
  EXPECT_EQ(scene.name, want.name);
  EXPECT_EQ(scene.status, want.status);
  EXPECT_EQ(scene.reason, want.reason);
  EXPECT_EQ(scene.tolerance, want.tolerance);
  EXPECT_EQ(scene.drawMs, want.drawMs);
  EXPECT_EQ(scene.referenceMs, want.referenceMs);
  EXPECT_EQ(scene.compareMs, want.compareMs);
  EXPECT_EQ(scene.readbackMs, want.readbackMs);
  EXPECT_EQ(scene.artifacts, want.artifacts);
  EXPECT_EQ(scene.variant, want.variant);
  EXPECT_EQ(scene.diagnosis, want.diagnosis);
  EXPECT_EQ(scene.nanSource, want.nanSource);
  EXPECT_EQ(scene.nanSourcePixels, want.nanSourcePixels);
  ASSERT_TRUE(scene.comparison);
  const Comparison& c = *scene.comparison;
  const Comparison& wc = *want.comparison;
  EXPECT_EQ(c.comparedPixels, wc.comparedPixels);
  EXPECT_EQ(c.failingPixels, wc.failingPixels);
  EXPECT_EQ(c.nanPixels, wc.nanPixels);
  EXPECT_EQ(c.infPixels, wc.infPixels);
  EXPECT_EQ(c.outOfRangePixels, wc.outOfRangePixels);
  EXPECT_EQ(c.edgePixels, wc.edgePixels);
  EXPECT_EQ(c.implausibleEdgePixels, wc.implausibleEdgePixels);
  EXPECT_EQ(c.alphaNotOnePixels, wc.alphaNotOnePixels);
  EXPECT_EQ(c.stiffPixels, wc.stiffPixels);
  EXPECT_EQ(c.undefinedByCause, wc.undefinedByCause);
  EXPECT_EQ(c.undefinedPixels, wc.undefinedPixels);
  expectSameNumber(wc.maxError, c.maxError, "max error");
  expectSameNumber(wc.rmse, c.rmse, "rmse");
  EXPECT_EQ(c.minAllowed, wc.minAllowed);
  EXPECT_EQ(c.maxAllowed, wc.maxAllowed);
  EXPECT_EQ(c.largestShareOfSpread, wc.largestShareOfSpread);
  for (const auto& [got, sentPixel] : {std::pair{c.worst, wc.worst}, std::pair{c.firstNan, wc.firstNan}}) {
    ASSERT_TRUE(got);
    EXPECT_EQ(got->x, sentPixel->x);
    EXPECT_EQ(got->y, sentPixel->y);
    for (int k = 0; k < 3; ++k) {
      expectSameNumber(sentPixel->expected[std::size_t(k)], got->expected[std::size_t(k)], "expected");
      expectSameNumber(sentPixel->actual[std::size_t(k)], got->actual[std::size_t(k)], "actual");
    }
    expectSameNumber(sentPixel->error, got->error, "error");
    expectSameNumber(sentPixel->allowed, got->allowed, "allowed");
    expectSameNumber(sentPixel->excess, got->excess, "excess");
  }
  ASSERT_TRUE(scene.probes);
  EXPECT_EQ(scene.probes->x, 7);
  EXPECT_EQ(scene.probes->y, 8);
  ASSERT_EQ(scene.probes->variables.size(), 1u);
  const ProbedVariable& v = scene.probes->variables[0];
  EXPECT_EQ(v.name, "rDotV");
  EXPECT_EQ(v.file, "f.frag");
  EXPECT_EQ(v.line, 22);
  EXPECT_EQ(v.value, std::vector<double>{-kInf});
  EXPECT_EQ(v.closest, "R·V");
  EXPECT_EQ(v.closestValue, std::vector<double>{0.5});
  EXPECT_EQ(v.lostToLine, 24);
}

TEST(JobMessage, NonFiniteNumbersTravelByNameAndTheReportWritesNull) {
  const std::string sent = encodeJobMessage({false, {everyField(), "", {}}});
  EXPECT_NE(sent.find("\"max_error\":\"inf\""), std::string::npos);
  EXPECT_NE(sent.find("\"rmse\":\"nan\""), std::string::npos);
  // The JSON report's documented form: null where JSON has no number.
  const std::string report = jsonText(stepToJson(everyField()), -1);
  EXPECT_NE(report.find("\"max_error\":null"), std::string::npos);
  EXPECT_NE(report.find("\"rmse\":null"), std::string::npos);
}

TEST(JobMessage, BytesThatAreNotUtf8AreReplacedNotLost) {
  StepResult step;
  step.id = "s";
  step.reason = std::string("bad \xff byte");
  const auto got = decodeJobMessage(encodeJobMessage({false, {step, "", {}}}));
  ASSERT_TRUE(got);
  EXPECT_EQ(got->result.step.reason, "bad \xef\xbf\xbd byte");
}

TEST(JobMessage, WhatIsNotAMessageIsNothing) {
  EXPECT_FALSE(decodeJobMessage(""));
  EXPECT_FALSE(decodeJobMessage("{\"step\": 3}"));
  EXPECT_FALSE(decodeJobMessage("[1, 2]"));
  EXPECT_FALSE(decodeJobMessage("{\"step\": {\"id\": \"s\"}"));  // cut short
}

}  // namespace
}  // namespace phongcheck
