// When a probed value is "the same" as a reference quantity: every
// component within 1e-3. The renderer matches the reference to ~1e-5; the
// rest is room for the student's own fp32 order of operations.
#pragma once

#include <cmath>
#include <limits>
#include <vector>

namespace phongcheck {

inline constexpr double kProbeAgreement = 1e-3;

// The largest component difference; infinite for different sizes or any NaN/Inf.
[[nodiscard]] inline double largestComponentDifference(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return std::numeric_limits<double>::infinity();
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = std::abs(a[i] - b[i]);
    if (!std::isfinite(d)) return std::numeric_limits<double>::infinity();
    worst = d > worst ? d : worst;
  }
  return worst;
}

[[nodiscard]] inline bool agrees(const std::vector<double>& a, const std::vector<double>& b) {
  return largestComponentDifference(a, b) <= kProbeAgreement;
}

}  // namespace phongcheck
