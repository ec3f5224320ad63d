// What `versions` says about a break whose shader lines did not change:
// outside them for a verdict; for a timeout, that the machine can be why.
#include "harness/report/versions_report.h"

#include <gtest/gtest.h>

#include <sstream>

namespace phongcheck {
namespace {

VersionRun version(const std::string& name, Status status, bool withSources = true) {
  StepResult step;
  step.id = "4-phong-specular";
  step.status = status;
  if (withSources) step.checkedSources.push_back({"fragment", "lit.frag", 1, {"void main() {", "}"}});
  VersionRun v{name, {}};
  v.run.steps.push_back(step);
  v.run.status = status;
  return v;
}

std::string printed(const std::vector<VersionRun>& versions) {
  std::ostringstream out;
  printVersions(out, historyOf(versions), versions);
  return out.str();
}

TEST(VersionsReport, SameLinesAndAFailSaysTheChangeIsOutsideThem) {
  const std::string out = printed({version("ver1", Status::Pass), version("ver2", Status::Fail)});
  EXPECT_NE(out.find("4-phong-specular broke in ver2 (passed in ver1)"), std::string::npos) << out;
  EXPECT_NE(out.find("no line of its shaders changed: what changed is outside them"), std::string::npos) << out;
}

TEST(VersionsReport, SameLinesAndATimeoutClaimsNoChange) {
  const std::string out = printed({version("ver1", Status::Pass), version("ver2", Status::Timeout)});
  EXPECT_EQ(out.find("what changed is outside them"), std::string::npos) << out;
  EXPECT_NE(out.find("a timeout can come from the machine rather than the code"), std::string::npos) << out;
}

TEST(VersionsReport, NoLinesBackClaimsNoDiff) {
  const std::string out = printed({version("ver1", Status::Pass), version("ver2", Status::Crash, false)});
  EXPECT_NE(out.find("no diff: its shader lines did not come back from both checks"), std::string::npos) << out;
}

}  // namespace
}  // namespace phongcheck
