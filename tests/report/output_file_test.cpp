#include "harness/report/output_file.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using phongcheck::checkOutputPaths;
using phongcheck::writeOutputFile;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class OutputFile : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("phongcheck-output-" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
};

TEST_F(OutputFile, ARegularFileIsReplacedWholeAndNoTemporaryIsLeft) {
  std::ofstream(dir / "r.json") << "old";
  EXPECT_EQ(writeOutputFile(dir / "r.json", "new"), "");
  EXPECT_EQ(slurp(dir / "r.json"), "new");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST_F(OutputFile, ASymbolicLinkIsFollowedNotReplaced) {
  fs::create_directories(dir / "reports");
  fs::create_symlink("reports/target.json", dir / "link.json");
  EXPECT_EQ(writeOutputFile(dir / "link.json", "through the link"), "");
  EXPECT_TRUE(fs::is_symlink(dir / "link.json"));
  EXPECT_EQ(slurp(dir / "reports" / "target.json"), "through the link");
  EXPECT_EQ(writeOutputFile(dir / "link.json", "again"), "");  // now the target exists
  EXPECT_TRUE(fs::is_symlink(dir / "link.json"));
  EXPECT_EQ(slurp(dir / "reports" / "target.json"), "again");
}

TEST_F(OutputFile, ADeviceIsWrittenDirectlyAndAFullOneSaysSo) {
  EXPECT_EQ(writeOutputFile("/dev/null", "gone"), "");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_NE(writeOutputFile("/dev/full", "x").find("No space left on device"), std::string::npos);
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST_F(OutputFile, UnusablePathsAreNamedBeforeTheRun) {
  fs::create_symlink("loop-b", dir / "loop-a");
  fs::create_symlink("loop-a", dir / "loop-b");
  const std::string longName(300, 'n');
  const auto problems = checkOutputPaths({{"--json", (dir / "loop-a").string()},
                                          {"--junit", dir.string()},
                                          {"--json", (dir / "missing" / "r.json").string()},
                                          {"--junit", (dir / longName).string()}});
  ASSERT_EQ(problems.size(), 4u);
  EXPECT_NE(problems[0].find("a loop of symbolic links"), std::string::npos) << problems[0];
  EXPECT_NE(problems[1].find("it is a folder"), std::string::npos) << problems[1];
  EXPECT_NE(problems[2].find("does not exist"), std::string::npos) << problems[2];
  EXPECT_NE(problems[3].find("too long"), std::string::npos) << problems[3];
}

TEST_F(OutputFile, TwoOutputsOnOneFileAreRefusedHoweverTheyAreSpelled) {
  fs::create_symlink("r.json", dir / "alias.json");
  EXPECT_EQ(checkOutputPaths({{"--json", (dir / "r.json").string()}, {"--junit", (dir / "r.xml").string()}}).size(), 0u);
  // Not there yet: the same name in the same folder.
  EXPECT_EQ(checkOutputPaths({{"--json", (dir / "r.json").string()}, {"--junit", (dir / "." / "r.json").string()}}).size(), 1u);
  // Through a link to it, once it exists.
  std::ofstream(dir / "r.json") << "{}";
  const auto problems = checkOutputPaths({{"--json", (dir / "r.json").string()}, {"--junit", (dir / "alias.json").string()}});
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("the same file as --json"), std::string::npos) << problems[0];
}

}  // namespace
