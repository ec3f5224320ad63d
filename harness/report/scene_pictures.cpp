#include "harness/report/scene_pictures.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace phongcheck {
namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The images are ours, a few kB each; anything past this is not.
constexpr std::uintmax_t kLargestPicture = std::uintmax_t(64) << 20;

bool readWhole(const std::string& path, std::string& bytes) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size > kLargestPicture) return false;
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  bytes = buffer.str();
  return in.good() || in.eof();
}

}  // namespace

std::pair<int, int> pngSize(const std::string& bytes) {
  static constexpr unsigned char kSignature[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 24 || bytes.compare(0, 8, reinterpret_cast<const char*>(kSignature), 8) != 0 || bytes.compare(12, 4, "IHDR") != 0)
    return {0, 0};
  const auto be32 = [&](std::size_t at) {
    unsigned long v = 0;
    for (std::size_t k = 0; k < 4; ++k) v = v << 8 | static_cast<unsigned char>(bytes[at + k]);
    return v;
  };
  const unsigned long w = be32(16), h = be32(20);
  if (w == 0 || h == 0 || w > 1u << 16 || h > 1u << 16) return {0, 0};
  return {int(w), int(h)};
}

void takeScenePictures(RunResult& run, bool filesAreTemporary) {
  for (auto& step : run.steps) {
    for (auto& scene : step.scenes) {
      if (scene.artifacts.empty()) continue;
      ScenePictures pictures;
      bool unreadable = false;
      for (const auto& file : scene.artifacts) {
        std::string* into = endsWith(file, ".actual.png") ? &pictures.actualPng
                            : endsWith(file, ".expected.png") ? &pictures.expectedPng
                            : endsWith(file, ".error.png") ? &pictures.errorPng
                                                            : nullptr;
        if (!into) continue;
        if (!readWhole(file, *into)) unreadable = true;
        if (filesAreTemporary) {
          std::error_code ec;
          std::filesystem::remove(file, ec);
        }
      }
      std::tie(pictures.width, pictures.height) = pngSize(pictures.actualPng);
      if (unreadable || pictures.width == 0)
        step.warnings.push_back("scene " + scene.name + ": its images could not be read back for the HTML report");
      else scene.pictures = std::move(pictures);
      if (filesAreTemporary) scene.artifacts.clear();
    }
  }
}

}  // namespace phongcheck
