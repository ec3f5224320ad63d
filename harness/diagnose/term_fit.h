// What the colour is made of. A failing scene's image is set beside the
// lecture's sum split into its terms (emissive, ambient, diffuse and
// specular per light, each rendered alone by the reference) and simple
// changes of them: a term missing or scaled, a light missing, the channels
// in another order, a gamma applied, another exponent, Kd where Ks belongs,
// Is left out, ambient only where N·L > 0, diffuse per vertex in a per-pixel
// step. Each change is a whole image compared with the compare's own rule;
// one is named only when it explains the image (every failing pixel, or
// nine in ten and ten times better than the sum), with the share it explains.
#pragma once

#include "harness/compare/compare.h"
#include "harness/core/float_image.h"
#include "harness/diagnose/finding.h"
#include "reference/mesh.h"
#include "reference/models.h"
#include "reference/reference_image.h"
#include "reference/scene.h"

#include <map>
#include <set>
#include <string>
#include <vector>

namespace phongcheck {

struct TermFitInput {
  const FloatImage* image = nullptr;                   // what the shader drew
  const reference::Scene* scene = nullptr;             // as delivered
  const reference::Mesh* mesh = nullptr;
  const reference::ShadingModel* model = nullptr;      // the accepted variant closest to the image
  const reference::ReferenceImage* expected = nullptr; // that variant's reference
  double edgeBandPixels = 0.0;
  CompareSettings settings;
  int failingPixels = 0;  // against `expected`
  std::string sceneName;
  // By term ("emissive", "specular[0]"): the shader inputs holding a
  // quantity only that term uses (`u_Ks` for Ks) that were seen to change
  // the image. A term the image lacks is then not simply left out of the
  // code: the claim says what the image shows, and that they change it.
  std::map<std::string, std::vector<std::string>> termInputsRead;
  // The light and material colours no input carries ("Ka", "Is[0]";
  // coefficientsNotCarried): a reading that multiplies by one is dropped.
  std::set<std::string> notCarried;
};

// The best explaining change as a finding (kind term-fit), or nothing; every
// change that explains the image outright when several do (this scene cannot
// tell them apart; another may).
// `shares`, when given, gets every change tried, by subject, with the share
// of the failing pixels it explains here: evidence for or against a reading
// another scene suggests.
[[nodiscard]] std::vector<Finding> fitTerms(const TermFitInput& input, std::map<std::string, double>* shares = nullptr);

}  // namespace phongcheck
