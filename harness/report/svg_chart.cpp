#include "harness/report/svg_chart.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace phongcheck {
namespace {

constexpr double kWidth = 760, kHeight = 500, kLeft = 90, kRight = 170, kTop = 50, kBottom = 70;

std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else out += c;
  }
  return out;
}

// One axis: its range, whether it is logarithmic, and where ticks go.
struct Axis {
  double low = 0, high = 1;
  bool log = false;
  [[nodiscard]] double unit(double v) const {  // 0..1 along the axis
    return log ? (std::log10(v) - std::log10(low)) / (std::log10(high) - std::log10(low)) : (v - low) / (high - low);
  }
  [[nodiscard]] std::vector<double> ticks() const {
    std::vector<double> out;
    if (log) {
      for (double p = std::floor(std::log10(low)); p <= std::ceil(std::log10(high)); ++p) {
        for (double m : {1.0, 2.0, 5.0}) {
          const double v = m * std::pow(10.0, p);
          if (v >= low * 0.999 && v <= high * 1.001) out.push_back(v);
        }
      }
    } else {
      const double step = std::pow(10.0, std::floor(std::log10((high - low) / 4.0)));
      for (double v = std::ceil(low / step) * step; v <= high + 1e-12; v += step) out.push_back(v);
    }
    return out;
  }
};

Axis axisFor(const std::vector<double>& values) {
  Axis a;
  double low = std::numeric_limits<double>::max(), high = std::numeric_limits<double>::lowest();
  for (double v : values) low = std::min(low, v), high = std::max(high, v);
  if (values.empty()) low = 0, high = 1;
  a.log = low > 0 && high / low >= 10.0;  // spans a decade: log scale
  if (a.log) {
    a.low = low / 1.3;
    a.high = high * 1.3;
  } else {
    const double pad = (high - low) * 0.08 + (high == low ? std::max(std::abs(high) * 0.1, 1e-9) : 0.0);
    a.low = std::max(0.0, low - pad);
    a.high = high + pad;
  }
  return a;
}

std::string tickText(double v) { return fmt::format("{:g}", v); }

}  // namespace

std::string chartSvg(const Chart& chart) {
  std::vector<double> xs, ys;
  for (const auto& s : chart.series)
    for (const auto& [x, y] : s.points) xs.push_back(x), ys.push_back(y);
  const Axis xAxis = axisFor(xs), yAxis = axisFor(ys);
  const double plotW = kWidth - kLeft - kRight, plotH = kHeight - kTop - kBottom;
  const auto px = [&](double x) { return kLeft + xAxis.unit(x) * plotW; };
  const auto py = [&](double y) { return kTop + (1.0 - yAxis.unit(y)) * plotH; };

  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\" font-family=\"sans-serif\" "
      "font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
      kWidth, kHeight, kWidth, kHeight);
  svg += fmt::format("<text x=\"{}\" y=\"22\" font-size=\"15\" text-anchor=\"middle\">{}</text>\n", kLeft + plotW / 2, escaped(chart.title));
  svg += fmt::format("<text x=\"{}\" y=\"38\" font-size=\"9\" fill=\"#555\" text-anchor=\"middle\">{}</text>\n", kLeft + plotW / 2,
                     escaped(chart.subtitle));
  svg += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>\n", kLeft, kTop, plotW, plotH);
  for (double t : xAxis.ticks()) {
    svg += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"#ddd\"/>"
                       "<text x=\"{0:.1f}\" y=\"{3}\" text-anchor=\"middle\">{4}</text>\n",
                       px(t), kTop, kTop + plotH, kTop + plotH + 16, tickText(t));
  }
  for (double t : yAxis.ticks()) {
    svg += fmt::format("<line x1=\"{1}\" y1=\"{0:.1f}\" x2=\"{2}\" y2=\"{0:.1f}\" stroke=\"#ddd\"/>"
                       "<text x=\"{3}\" y=\"{4:.1f}\" text-anchor=\"end\">{5}</text>\n",
                       py(t), kLeft, kLeft + plotW, kLeft - 6, py(t) + 4, tickText(t));
  }
  svg += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}{}</text>\n", kLeft + plotW / 2, kHeight - 24,
                     escaped(chart.xLabel), xAxis.log ? " (log scale)" : "");
  svg += fmt::format("<text transform=\"translate(22 {}) rotate(-90)\" text-anchor=\"middle\">{}{}</text>\n", kTop + plotH / 2,
                     escaped(chart.yLabel), yAxis.log ? " (log scale)" : "");
  double legendY = kTop + 10;
  for (const auto& s : chart.series) {
    std::string points;
    for (const auto& [x, y] : s.points) points += fmt::format("{:.1f},{:.1f} ", px(x), py(y));
    svg += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"/>\n", points, s.colour);
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      const auto [x, y] = s.points[i];
      svg += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3.5\" fill=\"{}\"/>", px(x), py(y), s.colour);
      if (i < s.labels.size())
        svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"9\" fill=\"{}\">{}</text>", px(x) + 5, py(y) - 5, s.colour,
                           escaped(s.labels[i]));
      svg += "\n";
    }
    svg += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"{3}\" stroke-width=\"2\"/>"
                       "<text x=\"{4}\" y=\"{5}\">{6}</text>\n",
                       kLeft + plotW + 12, legendY, kLeft + plotW + 36, s.colour, kLeft + plotW + 42, legendY + 4, escaped(s.name));
    legendY += 20;
  }
  return svg + "</svg>\n";
}

}  // namespace phongcheck
