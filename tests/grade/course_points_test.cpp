#include "harness/grade/course_points.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

namespace phongcheck {
namespace {

namespace fs = std::filesystem;

CoursePointsOrError loadText(const std::string& text) {
  static const auto suite = loadSuite(PHONGCHECK_SHADERS_DIR "/ladder.toml").suite;
  const fs::path file = fs::temp_directory_path() / ("phongcheck-points-" + std::to_string(::getpid()) + ".toml");
  std::ofstream(file) << text;
  auto loaded = loadCoursePoints(file, suite);
  fs::remove(file);
  return loaded;
}

StepResult withScenes(Status status, std::vector<Status> scenes) {
  StepResult s;
  s.id = "3-specular";
  s.status = status;
  for (Status scene : scenes) s.scenes.push_back({}), s.scenes.back().status = scene;
  return s;
}

TEST(CoursePoints, NamedStepsWeighTheirsAndOthersOne) {
  const auto loaded = loadText("[points]\n\"3-specular\" = 3\n\"1-normals\" = 0.5\n");
  ASSERT_TRUE(loaded.errors.empty());
  EXPECT_EQ(loaded.points.of("3-specular"), 3.0);
  EXPECT_EQ(loaded.points.of("1-normals"), 0.5);
  EXPECT_EQ(loaded.points.of("3-diffuse"), 1.0);
  EXPECT_EQ(loaded.points.earned(withScenes(Status::Pass, {Status::Pass})), 3.0);
  EXPECT_EQ(loaded.points.earned(withScenes(Status::Fail, {Status::Pass, Status::Fail, Status::Pass})), 0.0);  // off by default
}

TEST(CoursePoints, PartialCreditIsTheShareOfPassingScenesOfAFailOnly) {
  const auto loaded = loadText("partial_credit = true\n[points]\n\"3-specular\" = 3\n");
  ASSERT_TRUE(loaded.errors.empty());
  EXPECT_EQ(loaded.points.earned(withScenes(Status::Fail, {Status::Pass, Status::Fail, Status::Pass})), 2.0);
  EXPECT_EQ(loaded.points.earned(withScenes(Status::Timeout, {Status::Pass, Status::Timeout})), 0.0);
}

TEST(CoursePoints, AnUnknownStepANegativeNumberOrAnUnknownKeyIsAnErrorAtItsLine) {
  for (const char* text : {"[points]\n\"3-specularr\" = 1\n", "[points]\n\"3-specular\" = -1\n", "partial = true\n", "[points]\n\"3-specular\" = \"two\"\n"}) {
    const auto loaded = loadText(text);
    ASSERT_FALSE(loaded.errors.empty()) << text;
    EXPECT_GT(loaded.errors.front().line, 0) << text;
  }
}

}  // namespace
}  // namespace phongcheck
