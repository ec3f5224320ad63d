// The reference's quantities at one pixel — the values a probe of the
// student's shader is compared with: N, P, L, V, R, H in eye and world
// space, N·L, R·V, N·H, the distance and attenuation, each term of the sum
// and the colour; evaluated at the interpolated P and N (what a fragment
// shader sees) or, with `atVertices`, at the triangle's vertices and
// interpolated (what a vertex shader's value becomes at the pixel).
#pragma once

#include "reference/mesh.h"
#include "reference/models.h"

#include <string>
#include <vector>

namespace reference {

struct NamedValue {
  std::string name;   // "N", "L", "N·L", "diffuse", …
  std::string space;  // "eye", "world", "model" or "" for scalars and colours
  std::vector<double> value;
  // In `wrongForms` only: what the known wrong form is ("H made with −V").
  std::string mistake;
};

struct PixelIntermediates {
  bool covered = false;
  std::vector<NamedValue> values;
  std::string error;
  // Known wrong forms (normalize(L − V)), kept apart so that no reader can
  // take one for a right quantity: said of a value that equals none of
  // `values`.
  std::vector<NamedValue> wrongForms;
};

// Every pixel of a region, row by row (one render); a single entry with
// `error` set when the region leaves the image.
[[nodiscard]] std::vector<PixelIntermediates> intermediatesIn(const Scene& scene, const Mesh& mesh, const ShadingModel& model,
                                                              int x0, int y0, int width, int height, double edgeBandPixels,
                                                              bool atVertices = false);

[[nodiscard]] PixelIntermediates intermediatesAt(const Scene& scene, const Mesh& mesh, const ShadingModel& model, int x,
                                                 int y, double edgeBandPixels, bool atVertices = false);

}  // namespace reference
