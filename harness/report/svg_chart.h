// A line chart as SVG text: one polyline with markers per series, axes
// with ticks, labels with units, log scale on an axis whose data spans a
// decade or more. Written by hand: no image library on this path.
#pragma once

#include <string>
#include <vector>

namespace phongcheck {

struct ChartSeries {
  std::string name;
  std::string colour;                          // CSS colour
  std::vector<std::pair<double, double>> points;  // (x, y), drawn in this order
  std::vector<std::string> labels;             // optional, one per point, beside its marker
};

struct Chart {
  std::string title;
  std::string subtitle;  // conditions, in small print
  std::string xLabel, yLabel;  // with units
  std::vector<ChartSeries> series;
};

[[nodiscard]] std::string chartSvg(const Chart& chart);

}  // namespace phongcheck
