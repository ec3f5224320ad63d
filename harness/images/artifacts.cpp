#include "harness/images/artifacts.h"

#include "harness/core/plugin_path.h"
#include "harness/images/image_plugin.h"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

namespace phongcheck {
namespace {

namespace fs = std::filesystem;

using WriteRgb = decltype(&phongcheck_write_rgb_png);
using WriteErrorMap = decltype(&phongcheck_write_error_map_png);
using WriteExr = decltype(&phongcheck_write_float_exr);

struct Plugin {
  WriteRgb writeRgb = nullptr;
  WriteErrorMap writeErrorMap = nullptr;
  WriteExr writeExr = nullptr;
  std::string error;
};

const Plugin& plugin() {
  static const Plugin loaded = [] {
    Plugin p;
    const fs::path path = pluginPath("PHONGCHECK_IMAGE_PLUGIN", "libphongcheck_images.so");
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      p.error = std::string("cannot load the image plug-in: ") + dlerror();
      return p;
    }
    p.writeRgb = reinterpret_cast<WriteRgb>(dlsym(handle, "phongcheck_write_rgb_png"));
    p.writeErrorMap = reinterpret_cast<WriteErrorMap>(dlsym(handle, "phongcheck_write_error_map_png"));
    p.writeExr = reinterpret_cast<WriteExr>(dlsym(handle, "phongcheck_write_float_exr"));
    if (!p.writeRgb || !p.writeErrorMap || !p.writeExr) p.error = "the image plug-in " + path.string() + " lacks its functions";
    return p;
  }();
  return loaded;
}

// The plug-in loaded and the directory there, or `out.error` says why not.
bool readyToWrite(ArtifactsWritten& out, const fs::path& directory) {
  if (!plugin().error.empty()) {
    out.error = plugin().error;
    return false;
  }
  std::error_code ec;
  fs::create_directories(directory.empty() ? fs::path(".") : directory, ec);
  return true;
}

std::string safeName(std::string s) {
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
  return s;
}

}  // namespace

ArtifactsWritten writeSceneArtifacts(const std::string& directory, const std::string& stepId, const std::string& sceneName,
                                     const FloatImage& actual, const reference::ReferenceImage& expected,
                                     const Comparison& comparison, double tolerance) {
  ArtifactsWritten out;
  if (!readyToWrite(out, directory)) return out;
  const Plugin& p = plugin();
  const std::size_t pixels = std::size_t(actual.width) * actual.height;
  std::vector<float> actualRgb(pixels * 3), expectedRgb(pixels * 3);
  std::vector<unsigned char> flags(pixels, 0);
  for (std::size_t i = 0; i < pixels; ++i) {
    for (int c = 0; c < 3; ++c) {
      const float v = actual.rgba[i * 4 + std::size_t(c)];
      actualRgb[i * 3 + std::size_t(c)] = float(canvasStored(v));
      expectedRgb[i * 3 + std::size_t(c)] = float(canvasStored(expected.colour[i][c]));
    }
    if (comparison.verdicts[i] == PixelVerdict::NotANumber) flags[i] = 1;
    if (comparison.verdicts[i] == PixelVerdict::ImplausibleEdge) flags[i] = 2;
  }
  const std::string stem = (fs::path(directory) / (safeName(stepId) + "--" + safeName(sceneName))).string();
  char error[512] = {0};
  auto keep = [&](int rc, const std::string& file) {
    if (rc == 0) out.files.push_back(file);
    else out.error = file + ": " + error;
  };
  keep(p.writeRgb((stem + ".actual.png").c_str(), actual.width, actual.height, actualRgb.data(), error, sizeof error), stem + ".actual.png");
  keep(p.writeRgb((stem + ".expected.png").c_str(), actual.width, actual.height, expectedRgb.data(), error, sizeof error), stem + ".expected.png");
  keep(p.writeErrorMap((stem + ".error.png").c_str(), actual.width, actual.height, actualRgb.data(), expectedRgb.data(),
                       flags.data(), float(tolerance), error, sizeof error),
       stem + ".error.png");
  return out;
}

ArtifactsWritten writeProbeImages(const std::string& stem, int width, int height, int channels, const std::vector<float>& values,
                                  const std::vector<float>& reference, double tolerance) {
  ArtifactsWritten out;
  if (!readyToWrite(out, fs::path(stem).parent_path())) return out;
  const Plugin& p = plugin();
  const std::size_t pixels = std::size_t(width) * height;
  // The heat map compares up to three channels, as colours.
  std::vector<float> yours(pixels * 3, 0.0f), theirs(pixels * 3, 0.0f);
  std::vector<unsigned char> flags(pixels, 0);
  double largest = 0.0;
  for (std::size_t i = 0; i < pixels; ++i) {
    for (int c = 0; c < std::min(channels, 3); ++c) {
      const float v = values[i * std::size_t(channels) + std::size_t(c)];
      if (!std::isfinite(v)) flags[i] = 1;
      yours[i * 3 + std::size_t(c)] = std::isfinite(v) ? v : 0.0f;
      if (!reference.empty()) theirs[i * 3 + std::size_t(c)] = reference[i * std::size_t(channels) + std::size_t(c)];
      largest = std::max(largest, double(std::abs(yours[i * 3 + std::size_t(c)])));
    }
  }
  const double unit = reference.empty() ? std::max(largest, 1e-30) / 8.0 : tolerance;
  char error[512] = {0};
  auto keep = [&](int rc, const std::string& file) {
    if (rc == 0) out.files.push_back(file);
    else out.error = file + ": " + error;
  };
  keep(p.writeExr((stem + ".exr").c_str(), width, height, channels, values.data(), error, sizeof error), stem + ".exr");
  keep(p.writeErrorMap((stem + ".heat.png").c_str(), width, height, yours.data(), theirs.data(), flags.data(), float(unit), error,
                       sizeof error),
       stem + ".heat.png");
  return out;
}

}  // namespace phongcheck
