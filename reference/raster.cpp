#include "reference/raster.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

namespace reference {
namespace {

struct WindowVertex {
  double x, y, z, w;  // x, y in pixels (y up), z in [0, 1], w = clip w
};

WindowVertex toWindow(const glm::dvec4& clip, int width, int height) {
  const double invW = 1.0 / clip.w;
  return {(clip.x * invW + 1.0) * 0.5 * width, (clip.y * invW + 1.0) * 0.5 * height,
          clip.z * invW * 0.5 + 0.5, clip.w};
}

double signedArea(const WindowVertex& a, const WindowVertex& b, const WindowVertex& c) {
  return (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
}

// Edge a→b of a counter-clockwise triangle (y up): positive inside. A centre
// exactly on the edge belongs to the triangle when the edge is a left edge
// (going down) or a bottom edge (going right) — llvmpipe's rule.
struct Edge {
  double ax, ay, dx, dy;
  bool ownsTies;
  Edge(const WindowVertex& a, const WindowVertex& b)
      : ax(a.x), ay(a.y), dx(b.x - a.x), dy(b.y - a.y), ownsTies(dy < 0.0 || (dy == 0.0 && dx > 0.0)) {}
  [[nodiscard]] double at(double px, double py) const { return dx * (py - ay) - dy * (px - ax); }
  [[nodiscard]] bool includes(double value) const { return value > 0.0 || (value == 0.0 && ownsTies); }
};

double distanceToSegment(double px, double py, const WindowVertex& a, const WindowVertex& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double lengthSquared = dx * dx + dy * dy;
  double t = lengthSquared > 0.0 ? ((px - a.x) * dx + (py - a.y) * dy) / lengthSquared : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(px - (a.x + t * dx), py - (a.y + t * dy));
}

std::string checkClipVolume(const std::vector<glm::dvec4>& clip) {
  for (const auto& c : clip) {
    // Triangles crossing the near or far plane would be clipped by GL; the
    // reference does not clip, so such scenes are refused, not approximated.
    if (!(c.w > 0.0) || c.z < -c.w || c.z > c.w) {
      return "geometry crosses the near or far plane; the reference does not clip";
    }
  }
  return {};
}

// Meshes repeat vertices along seams and at poles (one normal each); for
// adjacency, vertices at the same clip position are one vertex.
std::vector<std::uint32_t> weldByPosition(const std::vector<glm::dvec4>& clip) {
  struct Less {
    bool operator()(const glm::dvec4& a, const glm::dvec4& b) const {
      for (int i = 0; i < 4; ++i)
        if (a[i] != b[i]) return a[i] < b[i];
      return false;
    }
  };
  std::map<glm::dvec4, std::uint32_t, Less> first;
  std::vector<std::uint32_t> canonical(clip.size());
  for (std::uint32_t v = 0; v < clip.size(); ++v) canonical[v] = first.emplace(clip[v], v).first->second;
  return canonical;
}

// Silhouette edges: on one triangle only, or between triangles facing opposite
// ways on screen. Coverage can change only across these.
void markSilhouetteBand(const std::vector<WindowVertex>& verts, const std::vector<std::uint32_t>& canonical,
                        const std::vector<std::uint32_t>& indices, const std::vector<double>& areas, double band,
                        Raster& raster) {
  struct EdgeUse { int count = 0; int firstTriangle = -1; bool silhouette = false; };
  std::unordered_map<std::uint64_t, EdgeUse> edges;
  const std::size_t triangles = indices.size() / 3;
  for (std::size_t t = 0; t < triangles; ++t) {
    for (int e = 0; e < 3; ++e) {
      std::uint32_t a = canonical[indices[3 * t + e]], b = canonical[indices[3 * t + (e + 1) % 3]];
      if (a == b) continue;  // collapsed edge
      if (a > b) std::swap(a, b);
      EdgeUse& use = edges[(std::uint64_t(a) << 32) | b];
      if (use.count == 1) {
        const double other = areas[std::size_t(use.firstTriangle)];
        use.silhouette = (other > 0.0) != (areas[t] > 0.0) || other == 0.0 || areas[t] == 0.0;
      }
      if (use.count == 0) use.firstTriangle = int(t);
      ++use.count;
    }
  }
  for (const auto& [key, use] : edges) {
    if (use.count >= 2 && !use.silhouette) continue;
    const WindowVertex& a = verts[key >> 32];
    const WindowVertex& b = verts[key & 0xffffffffu];
    const int x0 = std::max(0, int(std::floor(std::min(a.x, b.x) - band - 0.5)));
    const int x1 = std::min(raster.width - 1, int(std::ceil(std::max(a.x, b.x) + band - 0.5)));
    const int y0 = std::max(0, int(std::floor(std::min(a.y, b.y) - band - 0.5)));
    const int y1 = std::min(raster.height - 1, int(std::ceil(std::max(a.y, b.y) + band - 0.5)));
    for (int wy = y0; wy <= y1; ++wy) {
      for (int x = x0; x <= x1; ++x) {
        if (distanceToSegment(x + 0.5, wy + 0.5, a, b) <= band) {
          raster.coverage[std::size_t(raster.height - 1 - wy) * raster.width + x] = Coverage::Uncertain;
        }
      }
    }
  }
}

}  // namespace

RasterResult rasterize(const RasterInput& input) {
  RasterResult result;
  if (input.indices == nullptr || input.width <= 0 || input.height <= 0) {
    result.error = "rasterize: no triangles or an empty image";
    return result;
  }
  result.error = checkClipVolume(input.clipPositions);
  if (!result.ok()) return result;

  Raster& raster = result.raster;
  raster.width = input.width;
  raster.height = input.height;
  raster.fragments.assign(std::size_t(input.width) * input.height, Fragment{});
  raster.coverage.assign(raster.fragments.size(), Coverage::Background);

  std::vector<WindowVertex> verts;
  verts.reserve(input.clipPositions.size());
  for (const auto& c : input.clipPositions) verts.push_back(toWindow(c, input.width, input.height));

  const auto& indices = *input.indices;
  const std::size_t triangles = indices.size() / 3;
  std::vector<double> areas(triangles);
  for (std::size_t t = 0; t < triangles; ++t) {
    std::array<std::uint32_t, 3> id{indices[3 * t], indices[3 * t + 1], indices[3 * t + 2]};
    const double area = signedArea(verts[id[0]], verts[id[1]], verts[id[2]]);
    areas[t] = area;
    if (area == 0.0) continue;
    // Work counter-clockwise; remember which slot holds which vertex.
    std::array<int, 3> slot{0, 1, 2};
    if (area < 0.0) std::swap(slot[1], slot[2]);
    const WindowVertex& v0 = verts[id[slot[0]]];
    const WindowVertex& v1 = verts[id[slot[1]]];
    const WindowVertex& v2 = verts[id[slot[2]]];
    const Edge e12(v1, v2), e20(v2, v0), e01(v0, v1);  // edge opposite each vertex
    const double absArea = std::abs(area);
    const int x0 = std::max(0, int(std::floor(std::min({v0.x, v1.x, v2.x}) - 0.5)));
    const int x1 = std::min(input.width - 1, int(std::ceil(std::max({v0.x, v1.x, v2.x}) - 0.5)));
    const int y0 = std::max(0, int(std::floor(std::min({v0.y, v1.y, v2.y}) - 0.5)));
    const int y1 = std::min(input.height - 1, int(std::ceil(std::max({v0.y, v1.y, v2.y}) - 0.5)));
    for (int wy = y0; wy <= y1; ++wy) {
      const double py = wy + 0.5;
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5;
        const double f0 = e12.at(px, py), f1 = e20.at(px, py), f2 = e01.at(px, py);
        if (!e12.includes(f0) || !e20.includes(f1) || !e01.includes(f2)) continue;
        const double l0 = f0 / absArea, l1 = f1 / absArea, l2 = f2 / absArea;  // screen-space weights
        const double depth = l0 * v0.z + l1 * v1.z + l2 * v2.z;                  // z is screen-linear
        Fragment& frag = raster.fragments[std::size_t(input.height - 1 - wy) * input.width + x];
        if (!(depth < frag.depth)) continue;
        // Perspective-correct weights: interpolate attribute/w, then divide by 1/w.
        const double q0 = l0 / v0.w, q1 = l1 / v1.w, q2 = l2 / v2.w;
        const double invSum = 1.0 / (q0 + q1 + q2);
        frag.triangle = int(t);
        frag.depth = depth;
        frag.weights[std::size_t(slot[0])] = q0 * invSum;
        frag.weights[std::size_t(slot[1])] = q1 * invSum;
        frag.weights[std::size_t(slot[2])] = q2 * invSum;
      }
    }
  }
  for (std::size_t i = 0; i < raster.fragments.size(); ++i) {
    raster.coverage[i] = raster.fragments[i].triangle >= 0 ? Coverage::Covered : Coverage::Background;
  }
  markSilhouetteBand(verts, weldByPosition(input.clipPositions), indices, areas, input.edgeBandPixels, raster);
  return result;
}

}  // namespace reference
