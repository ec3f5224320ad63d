// The C interface of libphongcheck_images.so, the one piece that links
// OpenImageIO. It is loaded with dlopen only when an image is written: a
// process linking OpenImageIO starts ~0.5 s slower (it loads ~260 libraries).
#pragma once

#include <cstddef>

extern "C" {

// RGB floats, image order, written as 8-bit PNG (clamped, as a canvas shows).
// 0 on success; else a message in `error`.
int phongcheck_write_rgb_png(const char* path, int width, int height, const float* rgb, char* error, std::size_t errorSize);

// A heat map of max-channel |actual − expected| in units of the tolerance
// (colour map "inferno", saturating at 8× the tolerance), with NaN pixels
// magenta and implausible edge pixels cyan (`flags`: 1 NaN, 2 edge).
// Float values, `channels` per pixel (1 to 4), image order, as an OpenEXR
// file (half-free: 32-bit float), NaN and Inf kept.
int phongcheck_write_float_exr(const char* path, int width, int height, int channels, const float* values, char* error,
                               std::size_t errorSize);

int phongcheck_write_error_map_png(const char* path, int width, int height, const float* actualRgb,
                                   const float* expectedRgb, const unsigned char* flags, float tolerance, char* error,
                                   std::size_t errorSize);
}
