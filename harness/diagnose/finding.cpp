#include "harness/diagnose/finding.h"

#include <algorithm>

namespace phongcheck {

const char* certaintyName(Certainty c) { return c == Certainty::Proven ? "proven" : "likely"; }
Certainty certaintyFrom(const std::string& name) { return name == "proven" ? Certainty::Proven : Certainty::Likely; }

void orderFindings(std::vector<Finding>& findings) {
  const auto share = [](const Finding& f) { return f.pixelsFailing > 0 ? double(f.pixelsExplained) / f.pixelsFailing : 0.0; };
  std::stable_sort(findings.begin(), findings.end(), [&](const Finding& a, const Finding& b) {
    if (a.certainty != b.certainty) return a.certainty == Certainty::Proven;
    return share(a) > share(b);
  });
  const auto image = std::find_if(findings.begin(), findings.end(), [](const Finding& f) { return f.describesImage; });
  const auto suspect = std::find_if(image, findings.end(), [](const Finding& f) { return f.namesSuspect; });
  if (suspect != findings.end()) std::rotate(image, suspect, suspect + 1);
}

std::string findingLine(const Finding& f) {
  return std::string("finding (") + certaintyName(f.certainty) + (f.scene.empty() ? "" : ", scene " + f.scene) + "): " + f.claim;
}

}  // namespace phongcheck
