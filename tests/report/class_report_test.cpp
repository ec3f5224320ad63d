#include "harness/report/class_report.h"

#include <gtest/gtest.h>

#include <sstream>

namespace phongcheck {
namespace {

GradedStep step(const std::string& id, Status status, double points, std::string reason = "", std::vector<Finding> findings = {}) {
  return {id, status, std::move(reason), std::move(findings), points, 1.0};
}

Finding finding(const std::string& subject, const std::string& claim, Certainty certainty = Certainty::Likely) {
  Finding f;
  f.kind = finding_kind::kWrongModel;
  f.subject = subject;
  f.claim = claim;
  f.certainty = certainty;
  return f;
}

ClassGrade threeStudents() {
  ClassGrade g;
  g.stepIds = {"1-normals", "3-specular"};
  g.submissions.push_back({"ana", ManifestOrigin::Own, "", {step("1-normals", Status::Pass, 1), step("3-specular", Status::Pass, 1)}});
  g.submissions.push_back({"ben", ManifestOrigin::Init, "init wrote it",
                           {step("1-normals", Status::Pass, 1),
                            step("3-specular", Status::Fail, 0, "", {finding("no-clamp", "max(0, R·V) is missing", Certainty::Proven)})}});
  g.submissions.push_back({"=cmd(), \"x\"", ManifestOrigin::None, "no manifest",
                           {step("1-normals", Status::Invalid, 0, "no manifest"),
                            step("3-specular", Status::Fail, 0, "", {finding("no-clamp", "max(0, R·V) is missing (seen at 0.3)")})}});
  return g;
}

TEST(ClassReport, CausesAreCountedByKindAndSubjectMostFrequentFirst) {
  const auto summaries = summariseClass(threeStudents());
  ASSERT_EQ(summaries.size(), 2u);
  EXPECT_EQ(summaries[0].passed, 2u);
  EXPECT_EQ(summaries[0].notPassed, 1u);
  ASSERT_EQ(summaries[1].causes.size(), 1u);  // two claims worded apart, one cause
  EXPECT_EQ(summaries[1].causes[0].count, 2u);
  EXPECT_EQ(summaries[1].causes[0].proven, 1u);
  EXPECT_EQ(summaries[1].causes[0].text, "max(0, R·V) is missing");  // the first one's words
  EXPECT_EQ(summaries[1].causes[0].submissions, (std::vector<std::size_t>{1, 2}));
}

TEST(ClassReport, CsvQuotesSeparatorsAndDisarmsFormulas) {
  const std::string csv = classCsv(threeStudents());
  EXPECT_NE(csv.find("\nana,own,pass,1,pass,1,2,2\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nben,init,pass,1,fail,0,1,2\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n\"'=cmd(), \"\"x\"\"\",none,invalid,0,fail,0,0,2\n"), std::string::npos) << csv;
}

TEST(ClassReport, JsonReadsBackToTheSameFiles) {
  const ClassGrade g = threeStudents();
  const ClassGrade back = classFromJson(nlohmann::json::parse(classJson(g).dump()));
  EXPECT_EQ(classCsv(back), classCsv(g));
  EXPECT_EQ(classHtml(back), classHtml(g));
  EXPECT_EQ(classJson(back), classJson(g));
}

TEST(ClassReport, PageEscapesNamesAndLinksEachStepOfEachReport) {
  const std::string html = classHtml(threeStudents());
  EXPECT_EQ(html.find("=cmd(), \"x\"</a>"), std::string::npos);
  EXPECT_NE(html.find("=cmd(), &quot;x&quot;</a>"), std::string::npos) << html;
  EXPECT_NE(html.find("href=\"submissions/%3Dcmd%28%29%2C%20%22x%22/report.html#step-1\""), std::string::npos) << html;
  EXPECT_NE(html.find("<li>2 of 2 (1 proven): max(0, R·V) is missing —"), std::string::npos) << html;
}

TEST(ClassReport, TerminalSummaryNamesTheMostFrequentCause) {
  std::ostringstream out;
  printClassSummary(out, threeStudents());
  EXPECT_EQ(out.str(), "1-normals: 33 % did not pass (1 of 3); 1 of them: invalid: no manifest\n"
                       "3-specular: 67 % did not pass (2 of 3); 2 of them: max(0, R·V) is missing\n");
}

}  // namespace
}  // namespace phongcheck
