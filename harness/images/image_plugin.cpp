#include "harness/images/image_plugin.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

int fail(char* error, std::size_t size, const std::string& message) {
  std::snprintf(error, size, "%s", message.c_str());
  return 1;
}

OIIO::ImageBuf wrap(int width, int height, const float* rgb) {
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::FLOAT);
  return OIIO::ImageBuf(spec, const_cast<float*>(rgb));
}

// Written whole or not at all: into a temporary file beside `path` (same
// extension, so the format is the same), flushed, read back, renamed over
// it. OpenImageIO's writers can report success on a full disk and leave an
// empty or truncated file; reading it back is what shows that.
int writeChecked(const OIIO::ImageBuf& image, const char* path, OIIO::TypeDesc format, char* error, std::size_t size) {
  const std::string target(path);
  const std::size_t slash = target.rfind('/');
  const std::size_t dot = target.rfind('.');
  const std::string extension = dot == std::string::npos || (slash != std::string::npos && dot < slash) ? "" : target.substr(dot);
  std::string temporary = target.substr(0, slash == std::string::npos ? 0 : slash + 1) + "." +
                          target.substr(slash == std::string::npos ? 0 : slash + 1) + ".XXXXXX" + extension;
  const int fd = ::mkstemps(temporary.data(), int(extension.size()));
  if (fd < 0) return fail(error, size, "cannot create " + temporary + ": " + std::strerror(errno));
  ::fchmod(fd, 0644);
  ::close(fd);
  std::string why;
  if (!image.write(temporary, format)) why = image.geterror();
  if (why.empty()) {
    const int check = ::open(temporary.c_str(), O_RDONLY);
    if (check < 0 || ::fsync(check) != 0) why = std::string("cannot flush it: ") + std::strerror(errno);
    if (check >= 0) ::close(check);
  }
  if (why.empty()) {
    OIIO::ImageBuf back(temporary);
    if (!back.read(0, 0, true) || back.spec().width != image.spec().width || back.spec().height != image.spec().height)
      why = "it does not read back whole (a full disk?)";
  }
  if (why.empty() && std::rename(temporary.c_str(), path) != 0) why = std::strerror(errno);
  if (!why.empty()) {
    ::unlink(temporary.c_str());
    return fail(error, size, why);
  }
  return 0;
}

int write(const OIIO::ImageBuf& image, const char* path, char* error, std::size_t size) {
  OIIO::ImageBuf clamped = OIIO::ImageBufAlgo::clamp(image, 0.0f, 1.0f);
  return writeChecked(clamped, path, OIIO::TypeDesc::UINT8, error, size);
}

}  // namespace

extern "C" int phongcheck_write_rgb_png(const char* path, int width, int height, const float* rgb, char* error,
                                        std::size_t errorSize) {
  return write(wrap(width, height, rgb), path, error, errorSize);
}

extern "C" int phongcheck_write_float_exr(const char* path, int width, int height, int channels, const float* values, char* error,
                                          std::size_t errorSize) {
  OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::FLOAT);
  OIIO::ImageBuf image(spec, const_cast<float*>(values));
  if (writeChecked(image, path, OIIO::TypeDesc::FLOAT, error, errorSize) != 0) return 1;
  return 0;
}

extern "C" int phongcheck_write_error_map_png(const char* path, int width, int height, const float* actualRgb,
                                              const float* expectedRgb, const unsigned char* flags, float tolerance,
                                              char* error, std::size_t errorSize) {
  using namespace OIIO;
  ImageBuf difference = ImageBufAlgo::maxchan(ImageBufAlgo::absdiff(wrap(width, height, actualRgb), wrap(width, height, expectedRgb)));
  ImageBuf scaled = ImageBufAlgo::clamp(ImageBufAlgo::mul(difference, 1.0f / (8.0f * tolerance)), 0.0f, 1.0f);
  ImageBuf map = ImageBufAlgo::color_map(scaled, 0, "inferno");
  if (map.has_error()) return fail(error, errorSize, map.geterror());
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const unsigned char f = flags[std::size_t(y) * width + x];
      if (f == 0) continue;
      const float magenta[3] = {1, 0, 1}, cyan[3] = {0, 1, 1};
      map.setpixel(x, y, f == 1 ? magenta : cyan, 3);
    }
  }
  return write(map, path, error, errorSize);
}
