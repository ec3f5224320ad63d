#include "harness/images/image_plugin.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cstdio>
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

int write(const OIIO::ImageBuf& image, const char* path, char* error, std::size_t size) {
  OIIO::ImageBuf clamped = OIIO::ImageBufAlgo::clamp(image, 0.0f, 1.0f);
  if (!clamped.write(path, OIIO::TypeDesc::UINT8)) return fail(error, size, clamped.geterror());
  return 0;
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
  if (!image.write(path, OIIO::TypeDesc::FLOAT)) return fail(error, errorSize, image.geterror());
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
