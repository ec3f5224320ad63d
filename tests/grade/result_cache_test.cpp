#include "harness/grade/result_cache.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

namespace phongcheck {
namespace {

namespace fs = std::filesystem;

class ResultCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("phongcheck-cache-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "suite");
    std::ofstream(root_ / "suite" / "ladder.toml") << "version = 1\n";
    suite_.file = root_ / "suite" / "ladder.toml";
  }
  void TearDown() override { fs::remove_all(root_); }
  static StepResult result(Status status) {
    StepResult s;
    s.id = "1-normals";
    s.status = status;
    s.scenes.push_back({});
    s.scenes.back().name = "front";
    s.scenes.back().status = status;
    return s;
  }
  fs::path root_;
  Suite suite_;
};

TEST_F(ResultCacheTest, AStoredResultComesBackWithItsImagesWhereverTheFolderIs) {
  const ResultCache cache(root_ / "cache", suite_);
  const std::string digest = cache.digestOf("program");
  fs::create_directories(cache.imagesFolder(digest));
  const fs::path image = cache.imagesFolder(digest) / "1-normals--front.actual.png";
  std::ofstream(image) << "png";
  StepResult failing = result(Status::Fail);
  failing.scenes[0].artifacts = {image.string()};
  ASSERT_EQ(cache.store(digest, failing, "llvmpipe"), "");
  fs::rename(root_ / "cache", root_ / "moved");
  const ResultCache moved(root_ / "moved", suite_);
  const auto found = moved.find(digest);
  ASSERT_TRUE(found);
  EXPECT_EQ(found->step.status, Status::Fail);
  EXPECT_EQ(found->renderer, "llvmpipe");
  EXPECT_EQ(found->step.scenes[0].artifacts, (std::vector<std::string>{(moved.imagesFolder(digest) / image.filename()).string()}));
  fs::remove(moved.imagesFolder(digest) / image.filename());
  EXPECT_FALSE(moved.find(digest)) << "an image gone: checked again";
}

TEST_F(ResultCacheTest, WhatTheMachineMayHaveCausedIsNotKept) {
  const ResultCache cache(root_ / "cache", suite_);
  for (Status s : {Status::Timeout, Status::Crash, Status::Error}) {
    const std::string digest = cache.digestOf(std::string(statusName(s)));
    EXPECT_EQ(cache.store(digest, result(s), ""), "");
    EXPECT_FALSE(cache.find(digest)) << statusName(s);
  }
  const std::string passing = cache.digestOf("pass");
  ASSERT_EQ(cache.store(passing, result(Status::Pass), ""), "");
  EXPECT_TRUE(cache.find(passing));
}

TEST_F(ResultCacheTest, AnotherSuiteOrProgramIsAnotherKeyAndABrokenEntryIsAMiss) {
  const ResultCache before(root_ / "cache", suite_);
  EXPECT_NE(before.digestOf("a"), before.digestOf("b"));
  const std::string digest = before.digestOf("a");
  std::ofstream(root_ / "suite" / "scene.toml") << "# a file beside the ladder changed\n";
  EXPECT_NE(ResultCache(root_ / "cache", suite_).digestOf("a"), digest);
  ASSERT_EQ(before.store(digest, result(Status::Pass), ""), "");
  std::ofstream(root_ / "cache" / "steps" / (digest + ".json")) << "{\"version\": ";
  EXPECT_FALSE(before.find(digest));
}

}  // namespace
}  // namespace phongcheck
