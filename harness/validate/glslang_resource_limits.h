// Internal to the glslang module: the device limits a browser's link checks
// and glslang does not, at the page's limits (WebglTarget; by default what
// every WebGL 1 device guarantees).
// - Varyings the fragment shader uses, packed into MAX_VARYING_VECTORS rows
//   of four by GLSL ES 1.00 §A.7's algorithm (as Chromium packs them).
// - Uniform vectors each stage uses, a row per float, vector and array
//   element and N per matN (Chromium counts them so, unpacked), against
//   MAX_VERTEX_UNIFORM_VECTORS and MAX_FRAGMENT_UNIFORM_VECTORS; samplers apart.
// - Attribute slots the vertex shader uses, N per matN, against MAX_VERTEX_ATTRIBS.
// A declared but unused variable counts nowhere, as in the browser.
#pragma once

#include "harness/core/diagnostic.h"
#include "harness/source/shader_source.h"
#include "harness/validate/glslang_stage_io.h"
#include "harness/validate/validator.h"

#include <vector>

namespace phongcheck::glslang_detail {

struct PackedVarying {
  std::string name;
  int columns = 4, rows = 1;
};
// The first varying §A.7's packing cannot place in `maxRows` rows, or "" when all fit.
[[nodiscard]] std::string firstUnpacked(std::vector<PackedVarying> varyings, int maxRows);

struct ResourceCheck {
  std::vector<Diagnostic> diagnostics;  // a limit passed, at the declaration that takes the most
  WebglLimits uses;                     // the least limits at which the pair links: what it uses
};
// `attributes`: the linked program's active ones.
[[nodiscard]] ResourceCheck checkResourceLimits(const std::vector<ActiveVariable>& attributes, const StageIo& vertexIo, const StageIo& fragmentIo,
                                                          const PreparedSource& vertex, const PreparedSource& fragment,
                                                          const WebglLimits& limits);

}  // namespace phongcheck::glslang_detail
