#include "harness/validate/glslang_resource_limits.h"

#include <algorithm>
#include <array>
#include <limits>
#include <tuple>

namespace phongcheck::glslang_detail {
namespace {

constexpr int kColumns = 4;

// §A.7: four-column variables take whole rows from the top; three-column
// ones the next rows; two-column ones columns 0–1 downwards, then 2–3 from
// the bottom; each one-column one the column with the smallest free run
// that holds it.
class Grid {
 public:
  explicit Grid(int rows) : used_(std::size_t(std::max(rows, 0))) {}
  [[nodiscard]] int rows() const { return int(used_.size()); }
  void fill(int top, int count, int column, int width) {
    for (int r = top; r < top + count; ++r)
      for (int c = column; c < column + width; ++c) used_[std::size_t(r)][std::size_t(c)] = true;
  }
  // The top of the smallest free run of at least `count` rows in `column`, and its size.
  [[nodiscard]] std::pair<int, int> smallestRun(int column, int count) const {
    int bestTop = -1, bestSize = rows() + 1;
    for (int r = 0; r < rows();) {
      if (used_[std::size_t(r)][std::size_t(column)]) {
        ++r;
        continue;
      }
      int end = r;
      while (end < rows() && !used_[std::size_t(end)][std::size_t(column)]) ++end;
      if (end - r >= count && end - r < bestSize) bestTop = r, bestSize = end - r;
      r = end;
    }
    return {bestTop, bestSize};
  }

 private:
  std::vector<std::array<bool, kColumns>> used_;
};

int attributeSlots(GlslType type) {
  switch (type) {
    case GlslType::Mat2: return 2;
    case GlslType::Mat3: return 3;
    case GlslType::Mat4: return 4;
    default: return 1;
  }
}

}  // namespace

std::string firstUnpacked(std::vector<PackedVarying> varyings, int maxRows) {
  long long rows = 0;
  for (const auto& v : varyings) rows += v.rows;
  if (rows <= maxRows) return "";  // a row each fits whatever the packing (and no grid is drawn up for a limit of millions)
  std::stable_sort(varyings.begin(), varyings.end(), [](const PackedVarying& a, const PackedVarying& b) {
    return a.columns != b.columns ? a.columns > b.columns : a.rows > b.rows;
  });
  Grid grid(maxRows);
  int top = 0;
  std::size_t i = 0;
  for (; i < varyings.size() && varyings[i].columns >= 3; ++i) {  // the four-column ones first: sorted so
    if (top + varyings[i].rows > maxRows) return varyings[i].name;
    grid.fill(top, varyings[i].rows, 0, varyings[i].columns);
    top += varyings[i].rows;
  }
  const int twoColumnRows = maxRows - top;
  int free01 = twoColumnRows, free23 = twoColumnRows;
  for (; i < varyings.size() && varyings[i].columns == 2; ++i) {
    const int rows = varyings[i].rows;
    if (rows <= free01) {
      grid.fill(top + (twoColumnRows - free01), rows, 0, 2);
      free01 -= rows;
    } else if (rows <= free23) {
      grid.fill(maxRows - (twoColumnRows - free23) - rows, rows, 2, 2);
      free23 -= rows;
    } else {
      return varyings[i].name;
    }
  }
  for (; i < varyings.size(); ++i) {
    int bestColumn = -1, bestTop = -1, bestSize = maxRows + 1;
    for (int column = 0; column < kColumns; ++column) {
      const auto [runTop, size] = grid.smallestRun(column, varyings[i].rows);
      if (runTop >= 0 && size < bestSize) bestColumn = column, bestTop = runTop, bestSize = size;
    }
    if (bestColumn < 0) return varyings[i].name;
    grid.fill(bestTop, varyings[i].rows, bestColumn, 1);
  }
  return "";
}

ResourceCheck checkResourceLimits(const std::vector<ActiveVariable>& attributes, const StageIo& vertexIo, const StageIo& fragmentIo,
                                  const PreparedSource& vertex, const PreparedSource& fragment, const WebglLimits& limits) {
  ResourceCheck check;
  std::vector<Diagnostic>& out = check.diagnostics;
  // At the default limits what every WebGL device has: a device with more would link it.
  const std::string raise =
      " (a course that targets more capable devices can raise it in phongcheck.toml's [webgl] table, or with --limit KEY=N on check and watch --step)";

  std::vector<PackedVarying> varyings;
  for (const auto& [name, v] : fragmentIo.varyings)
    if (v.read) varyings.push_back({name, std::clamp(v.columns, 1, 4), std::max(v.rows, 1)});
  // The fewest rows §A.7's packing fits them in (a row each always fits;
  // past 64 rows, twice what any device has, that count is said instead).
  long long rowsEach = 0;
  for (const auto& v : varyings) rowsEach += v.rows;
  check.uses.maxVaryingVectors = int(std::min<long long>(rowsEach, std::numeric_limits<int>::max()));
  for (int rows = 0; rows < rowsEach && rowsEach <= 64; ++rows)
    if (firstUnpacked(varyings, rows).empty()) {
      check.uses.maxVaryingVectors = rows;
      break;
    }
  if (const std::string unplaced = firstUnpacked(varyings, limits.maxVaryingVectors); !unplaced.empty()) {
    out.push_back(atDeclaration(fragment, unplaced,
                                "the varyings the fragment shader uses do not fit in " + std::to_string(limits.maxVaryingVectors) +
                                    " rows of four (MAX_VARYING_VECTORS, packed by GLSL ES 1.00 §A.7): '" + unplaced +
                                    "' has no room, and a browser on a device with no more will not link; pass fewer or smaller varyings" + raise));
  }

  for (const auto& [io, limit, used, source, stage, glName] :
       {std::tuple{&vertexIo, limits.maxVertexUniformVectors, &check.uses.maxVertexUniformVectors, &vertex, "vertex", "MAX_VERTEX_UNIFORM_VECTORS"},
        std::tuple{&fragmentIo, limits.maxFragmentUniformVectors, &check.uses.maxFragmentUniformVectors, &fragment, "fragment",
                   "MAX_FRAGMENT_UNIFORM_VECTORS"}}) {
    int vectors = 0, largest = 0;
    std::string largestName;
    for (const auto& [name, u] : io->uniforms) {
      if (!u.read) continue;
      vectors += u.vectors;
      if (u.vectors > largest) largest = u.vectors, largestName = name;
    }
    *used = vectors;
    if (vectors <= limit) continue;
    out.push_back(atDeclaration(*source, largestName,
                                std::string("the ") + stage + " shader uses " + std::to_string(vectors) +
                                    " uniform vectors (one per float, vector or array element, N per matN; '" + largestName + "' takes " +
                                    std::to_string(largest) + "), more than " + glName + " = " + std::to_string(limit) +
                                    ", and a browser on a device with no more will not link; use fewer or smaller uniforms" + raise));
  }

  int slots = 0, largest = 0;
  std::string largestName;
  for (const auto& a : attributes) {
    const int n = attributeSlots(a.type);
    slots += n;
    if (n > largest) largest = n, largestName = a.name;
  }
  check.uses.maxVertexAttribs = slots;
  if (slots > limits.maxVertexAttribs) {
    out.push_back(atDeclaration(vertex, largestName,
                                "the vertex shader uses " + std::to_string(slots) + " attribute slots (N per matN), more than MAX_VERTEX_ATTRIBS = " +
                                    std::to_string(limits.maxVertexAttribs) + ", and a browser on a device with no more will not link; use fewer attributes" + raise));
  }
  return check;
}

}  // namespace phongcheck::glslang_detail
