#include "harness/report/ci_annotations.h"

#include <gtest/gtest.h>

#include <sstream>

namespace phongcheck {
namespace {

RunResult hostileRun() {
  RunResult run;
  run.status = Status::Fail;
  StepResult invalid;
  invalid.id = "3-specular";
  invalid.status = Status::Invalid;
  invalid.reason = "the shaders do not compile";
  invalid.diagnostics.push_back({"a,b:c.frag", 7, 3, Severity::Error, "bad token\n::error::forged | cell", "glslang"});
  invalid.diagnostics.push_back({"", 0, 0, Severity::Error, "no file", "glslang"});
  StepResult failing;
  failing.id = "1-normals";
  failing.status = Status::Fail;
  Finding f;
  f.claim = "N is not renormalised";
  f.certainty = Certainty::Likely;
  f.file = "lit.frag";
  f.line = 12;
  failing.findings.push_back(f);
  StepResult passing;
  passing.id = "2-n-dot-l";
  passing.status = Status::Pass;
  passing.findings.push_back(f);  // a passing step's findings are not claimed
  run.steps = {invalid, failing, passing};
  return run;
}

TEST(CiAnnotations, EveryClaimStaysOneCommandWhateverItHolds) {
  const std::string text = githubAnnotations(locatedClaims(hostileRun(), "sub"));
  std::istringstream lines(text);
  std::vector<std::string> all;
  for (std::string line; std::getline(lines, line);) all.push_back(line);
  ASSERT_EQ(all.size(), 3u) << text;
  EXPECT_EQ(all[0], "::error file=sub/a%2Cb%3Ac.frag,line=7,col=3,title=phongcheck 3-specular::bad token%0A::error::forged | cell");
  // A likely finding is a warning at its line, and the step, with no error located, an error of its own.
  EXPECT_EQ(all[1], "::warning file=sub/lit.frag,line=12,title=phongcheck 1-normals::finding (likely): N is not renormalised");
  EXPECT_EQ(all[2], "::error title=phongcheck 1-normals::fail: finding (likely): N is not renormalised");
}

TEST(CiAnnotations, SummaryTableCellsCannotBreakTheTable) {
  const std::string summary = githubStepSummary(hostileRun());
  EXPECT_NE(summary.find("| 3-specular | invalid | the shaders do not compile |\n"), std::string::npos) << summary;
  EXPECT_NE(summary.find("| 2-n-dot-l | pass |  |\n"), std::string::npos) << summary;
  RunResult run = hostileRun();
  run.steps[0].reason = "a | b\n| c";
  EXPECT_NE(githubStepSummary(run).find("| a \\| b \\| c |\n"), std::string::npos) << githubStepSummary(run);
}

TEST(CiAnnotations, CodeQualityHasGitlabsFieldsAndStableDistinctFingerprints) {
  const auto issues = toCodeQuality(locatedClaims(hostileRun(), ""), "phongcheck.toml");
  ASSERT_EQ(issues.size(), 3u);
  std::set<std::string> fingerprints;
  for (const auto& i : issues) {
    for (const char* key : {"description", "check_name", "fingerprint", "severity", "location"}) EXPECT_TRUE(i.contains(key)) << key;
    EXPECT_TRUE(i["location"]["path"].is_string());
    EXPECT_GE(i["location"]["lines"]["begin"].get<int>(), 1);
    fingerprints.insert(i["fingerprint"].get<std::string>());
  }
  EXPECT_EQ(fingerprints.size(), 3u);
  EXPECT_EQ(issues[0]["severity"], "major");
  EXPECT_EQ(issues[1]["severity"], "minor");
  EXPECT_EQ(issues[2]["location"]["path"], "phongcheck.toml");
  EXPECT_EQ(toCodeQuality(locatedClaims(hostileRun(), ""), "phongcheck.toml"), issues);
}

}  // namespace
}  // namespace phongcheck
