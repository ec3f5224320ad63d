// An RGBA float image in image order: row 0 is the top row the user sees,
// x right, y down. Renderers flip GL's bottom-up rows once, at read-back.
#pragma once

#include <array>
#include <vector>

namespace phongcheck {

struct FloatImage {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;  // width·height·4
  [[nodiscard]] std::array<float, 4> at(int x, int y) const {
    const float* p = &rgba[(std::size_t(y) * width + x) * 4];
    return {p[0], p[1], p[2], p[3]};
  }
};

}  // namespace phongcheck
