#include "harness/diagnose/term_fit.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <optional>

namespace phongcheck {
namespace {

using Colours = std::vector<glm::dvec3>;

enum class Term { Emissive, Ambient, Diffuse, Specular };
constexpr std::array<const char*, 4> kTermNames{"emissive", "ambient", "diffuse", "specular"};
constexpr std::array<const char*, 4> kCoefficientNames{"Ke", "Ka", "Kd", "Ks"};  // the material's colour of each term
constexpr std::array<const char*, 4> kLightColourNames{"", "Ia", "Id", "Is"};    // a light's colour of each term

// A light's colour for a term (Ia, Id or Is), and the material's (Ka, Kd or Ks).
glm::dvec3& lightColour(reference::Light& l, Term t) { return t == Term::Ambient ? l.ambient : t == Term::Diffuse ? l.diffuse : l.specular; }
const glm::dvec3& lightColour(const reference::Light& l, Term t) { return lightColour(const_cast<reference::Light&>(l), t); }
glm::dvec3& materialColour(reference::Material& m, Term t) {
  return t == Term::Emissive ? m.emissive : t == Term::Ambient ? m.ambient : t == Term::Diffuse ? m.diffuse : m.specular;
}
const glm::dvec3& materialColour(const reference::Material& m, Term t) { return materialColour(const_cast<reference::Material&>(m), t); }

// The scene with every term but one switched off: Ke, Ia·Ka, Id·Kd or Is·Ks
// of light `light` (-1: every light). The neutral values do it: a zero
// coefficient contributes nothing, whatever the geometry.
reference::Scene alone(reference::Scene scene, Term term, int light) {
  auto& m = scene.material;
  if (term != Term::Emissive) m.emissive = glm::dvec3(0.0);
  for (int i = 0; i < int(scene.lights.size()); ++i) {
    auto& l = scene.lights[std::size_t(i)];
    const bool keep = light < 0 || light == i;
    if (term != Term::Ambient || !keep) l.ambient = glm::dvec3(0.0);
    if (term != Term::Diffuse || !keep) l.diffuse = glm::dvec3(0.0);
    if (term != Term::Specular || !keep) l.specular = glm::dvec3(0.0);
  }
  return scene;
}

// What a term the image lacks is said as. Where the term's own inputs
// change the image (the arrival check nudged them), the term is computed
// and only adds nothing where the lecture's does (a highlight turned
// elsewhere): the image is said, not a claim that the code leaves it out.
std::string missingClaim(const std::string& term, const std::map<std::string, std::vector<std::string>>& read, const std::string& id) {
  const auto found = read.find(id);
  if (found == read.end() || found->second.empty())
    return term + " is missing from the colour: the image is the lecture's sum without it";
  std::string inputs;
  for (std::size_t i = 0; i < found->second.size(); ++i)
    inputs += (i == 0 ? "" : i + 1 == found->second.size() ? " and " : ", ") + ("`" + found->second[i] + "`");
  return term + " adds nothing to the colour: the image is the lecture's sum without it, though " + inputs +
         ", which only that term uses, change the image";
}

bool nonZero(const Colours& c) {
  return std::any_of(c.begin(), c.end(), [](const glm::dvec3& v) { return std::abs(v.r) + std::abs(v.g) + std::abs(v.b) > 1e-6; });
}

struct Hypothesis {
  std::string subject;  // "missing:specular[0]"
  std::string claim;    // without the share it explains
  Colours colours;
  bool describesImage = false;  // says what the image is, not which code makes it (Finding::describesImage)
  std::vector<std::string> reads;  // the scene's colours its product reads ("Ka", "Is[0]"), where it names them
};

class Fitter {
 public:
  explicit Fitter(const TermFitInput& in) : in_(in) {}

  // One term's colour on the surface; 0 off it (the background is not a term).
  std::optional<Colours> render(const reference::Scene& scene, const reference::ShadingModel& model) const {
    auto image = reference::renderReference(scene, *in_.mesh, model, in_.edgeBandPixels);
    if (!image.ok()) return std::nullopt;
    for (std::size_t p = 0; p < image.colour.size(); ++p)
      if (!surface(p)) image.colour[p] = glm::dvec3(0.0);
    return std::move(image.colour);
  }

  [[nodiscard]] bool surface(std::size_t p) const { return in_.expected->raster.fragments[p].triangle >= 0; }

  int failingWith(const Colours& colours) const {
    reference::ReferenceImage hypothesis = *in_.expected;
    hypothesis.colour = colours;
    return compareImages(*in_.image, hypothesis, in_.settings).failingPixels;
  }

  // The scale k that best turns `base` + (k − 1)·term into the image, by least
  // squares over covered pixels whose canvas value is not clamped.
  double scaleOf(const Colours& term) const {
    double num = 0.0, den = 0.0;
    const auto& full = in_.expected->colour;
    for (std::size_t p = 0; p < full.size(); ++p) {
      if (in_.expected->raster.coverage[p] != reference::Coverage::Covered) continue;
      for (int c = 0; c < 3; ++c) {
        const double a = in_.image->rgba[p * 4 + std::size_t(c)];
        if (!(a > 0.002 && a < 0.998)) continue;
        const double rest = full[p][c] - term[p][c];
        num += (a - rest) * term[p][c];
        den += term[p][c] * term[p][c];
      }
    }
    return den > 0.0 ? num / den : 1.0;
  }

 private:
  const TermFitInput& in_;
};

// Whether a term shows anywhere: some channel above the compare's tolerance.
bool visible(const Colours& c, double tolerance) {
  return std::any_of(c.begin(), c.end(), [&](const glm::dvec3& v) { return v.r > tolerance || v.g > tolerance || v.b > tolerance; });
}

Colours combine(const Colours& a, const Colours& b, double kb) {
  Colours out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out[i] = a[i] + kb * b[i];
  return out;
}

std::string lightSuffix(int light, int lights) { return lights > 1 ? fmt::format(" of light {}", light) : ""; }

std::string simpleNumber(double k) {
  if (std::abs(k - std::round(k)) < 1e-9) return fmt::format("{}", int(std::round(k)));
  return fmt::format("{:g}", k);
}

}  // namespace

std::vector<Finding> fitTerms(const TermFitInput& in, std::map<std::string, double>* shares) {
  if (in.model->kind != reference::ModelKind::Lighting || in.failingPixels <= in.settings.allowedFailingPixels) return {};
  const Fitter fit(in);
  const reference::Scene& scene = *in.scene;
  const int lights = int(scene.lights.size());
  const Colours& full = in.expected->colour;

  std::vector<Hypothesis> hypotheses;
  struct Part {
    Term term;
    int light;  // -1 for emissive
    Colours colours;
  };
  std::vector<Part> parts;
  if (auto e = fit.render(alone(scene, Term::Emissive, -1), *in.model); e && nonZero(*e)) parts.push_back({Term::Emissive, -1, std::move(*e)});
  for (int i = 0; i < lights; ++i)
    for (Term t : {Term::Ambient, Term::Diffuse, Term::Specular})
      if (auto c = fit.render(alone(scene, t, i), *in.model); c && nonZero(*c)) parts.push_back({t, i, std::move(*c)});

  // A part as the readings' subjects name it: "emissive", "specular[0]".
  const auto termId = [](const Part& part) {
    return std::string(kTermNames[std::size_t(part.term)]) + (part.light >= 0 ? fmt::format("[{}]", part.light) : "");
  };
  // The scene's colours a part's product reads: Ke; or K and I of its term.
  const auto ownColours = [](const Part& part) -> std::vector<std::string> {
    if (part.term == Term::Emissive) return {"Ke"};
    return {kCoefficientNames[std::size_t(part.term)], fmt::format("{}[{}]", kLightColourNames[std::size_t(part.term)], part.light)};
  };
  // A term missing or scaled.
  for (const auto& part : parts) {
    const std::string name = std::string("the ") + kTermNames[std::size_t(part.term)] + " term" +
                             (part.light >= 0 ? lightSuffix(part.light, lights) : "");
    const std::string id = termId(part);
    const auto read = in.termInputsRead.find(id);
    const bool inputsRead = read != in.termInputsRead.end() && !read->second.empty();
    hypotheses.push_back({"missing:" + id, missingClaim(name, in.termInputsRead, id), combine(full, part.colours, -1.0), inputsRead});
    const double k = std::round(fit.scaleOf(part.colours) * 20.0) / 20.0;
    if (k > 0.04 && k < 20.0 && std::abs(k - 1.0) > 0.04)
      // The factor is part of the reading: 1.5× here and 2× in another scene are two readings, not one.
      hypotheses.push_back({"scaled:" + id + ":" + simpleNumber(k), name + " is " + simpleNumber(k) + "× the lecture's",
                            combine(full, part.colours, k - 1.0), true, ownColours(part)});
  }
  // A term multiplied by a colour of the scene it does not carry (Ke·Ia,
  // Ia·Ka·Kd): a product copied from the next line. A colour is constant
  // over the surface, so no render is needed.
  for (const auto& part : parts) {
    const auto multiply = [&](const glm::dvec3& by, const std::string& what, const std::string& subject) {
      std::vector<std::string> reads = ownColours(part);
      reads.push_back(subject);
      if (glm::all(glm::lessThan(glm::abs(by - glm::dvec3(1.0)), glm::dvec3(1e-9)))) return;  // no change
      Colours times = full;
      for (std::size_t p = 0; p < full.size(); ++p) times[p] += part.colours[p] * (by - glm::dvec3(1.0));
      const std::string id = termId(part);
      hypotheses.push_back({"times:" + id + ":" + subject,
                            fmt::format("the {} term{} is multiplied by {}, which the lecture's does not have", kTermNames[std::size_t(part.term)],
                                        part.light >= 0 ? lightSuffix(part.light, lights) : "", what),
                            std::move(times), false, std::move(reads)});
    };
    for (Term t : {Term::Ambient, Term::Diffuse, Term::Specular})
      if (t != part.term) multiply(materialColour(scene.material, t), kCoefficientNames[std::size_t(t)], kCoefficientNames[std::size_t(t)]);
    for (int i = 0; i < lights; ++i) {
      if (part.light >= 0 && part.light != i) continue;
      for (Term t : {Term::Ambient, Term::Diffuse, Term::Specular}) {
        if (t == part.term) continue;
        const std::string input = kLightColourNames[std::size_t(t)];
        multiply(lightColour(scene.lights[std::size_t(i)], t), lights > 1 ? fmt::format("light {}'s {}", i, input) : input,
                 fmt::format("{}[{}]", input, i));
      }
    }
  }
  // An attenuated light's diffuse or specular term without its Att (the
  // factor applied to one term of the sum only).
  for (const auto& part : parts) {
    if (part.light < 0 || (part.term != Term::Diffuse && part.term != Term::Specular) ||
        scene.lights[std::size_t(part.light)].attenuation == reference::Attenuation::None)
      continue;
    auto whole = alone(scene, part.term, part.light);
    whole.lights[std::size_t(part.light)].attenuation = reference::Attenuation::None;
    if (auto c = fit.render(whole, *in.model))
      hypotheses.push_back({fmt::format("unattenuated:{}[{}]", kTermNames[std::size_t(part.term)], part.light),
                            fmt::format("the {} term{} is not attenuated: the image has it without the Att the lecture multiplies it by",
                                        kTermNames[std::size_t(part.term)], lightSuffix(part.light, lights)),
                            combine(combine(full, part.colours, -1.0), *c, 1.0)});
  }
  // One light's term made with another light's colour (a copied line that
  // kept u_Lamp0Diff): that light's Ia, Id or Is in the other's place.
  for (int from = 0; from < lights; ++from)
    for (int taken = 0; taken < lights; ++taken)
      for (Term t : {Term::Ambient, Term::Diffuse, Term::Specular}) {
        if (taken == from) continue;
        reference::Scene swapped = alone(scene, t, taken);
        const glm::dvec3& fromColour = lightColour(scene.lights[std::size_t(from)], t);
        if (fromColour == lightColour(scene.lights[std::size_t(taken)], t) || fromColour == glm::dvec3(0.0)) continue;
        lightColour(swapped.lights[std::size_t(taken)], t) = fromColour;
        const auto with = fit.render(swapped, *in.model);
        if (!with) continue;
        const auto own = std::find_if(parts.begin(), parts.end(), [&](const Part& p) { return p.term == t && p.light == taken; });
        const char* term = kTermNames[std::size_t(t)];
        const char* input = kLightColourNames[std::size_t(t)];
        hypotheses.push_back({fmt::format("copied:{}[{}]<-[{}]", term, taken, from),
                              fmt::format("the {} term of light {} takes light {}'s {}: light {}'s {} is in its place", term, taken, from,
                                          input, from, input),
                              combine(own == parts.end() ? full : combine(full, own->colours, -1.0), *with, 1.0), false,
                              {kCoefficientNames[std::size_t(t)], fmt::format("{}[{}]", input, from)}});
      }
  // A light missing altogether.
  if (lights > 1) {
    for (int i = 0; i < lights; ++i) {
      Colours without = full;
      int terms = 0;
      for (const auto& part : parts)
        if (part.light == i) without = combine(without, part.colours, -1.0), ++terms;
      if (terms > 1)
        hypotheses.push_back({fmt::format("missing:light[{}]", i), fmt::format("light {} is missing: its ambient, diffuse and specular terms are all absent", i),
                              std::move(without)});
    }
    // One light's terms alone, the emissive and every other light's lost
    // (a sum started again for the last light). Without an emissive term
    // this is a light missing, said above.
    const bool glows = std::any_of(parts.begin(), parts.end(), [](const Part& p) { return p.term == Term::Emissive; });
    for (int i = 0; glows && i < lights; ++i) {
      Colours only(full.size(), glm::dvec3(0.0));
      for (std::size_t p = 0; p < full.size(); ++p)
        if (!fit.surface(p)) only[p] = full[p];
      for (const auto& part : parts)
        if (part.light == i) only = combine(only, part.colours, 1.0);
      hypotheses.push_back({fmt::format("only:light[{}]", i),
                            fmt::format("the colour is light {}'s terms alone: the emissive term and every other light's terms are all absent", i),
                            std::move(only)});
    }
  }
  // The channels in another order.
  constexpr std::array<std::array<int, 3>, 5> kOrders{{{0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (const auto& order : kOrders) {
    Colours swapped(full.size());
    for (std::size_t p = 0; p < full.size(); ++p)
      swapped[p] = fit.surface(p) ? glm::dvec3(full[p][order[0]], full[p][order[1]], full[p][order[2]]) : full[p];
    const char* rgb = "RGB";
    const std::string named = fmt::format("{}, {}, {}", rgb[order[0]], rgb[order[1]], rgb[order[2]]);
    hypotheses.push_back({"channels:" + named, "the channels come out in " + named + " order: the image is the lecture's colour with its channels swapped",
                          std::move(swapped)});
  }
  // A gamma applied.
  for (const double g : {1.0 / 2.2, 2.2}) {
    Colours powered(full.size());
    for (std::size_t p = 0; p < full.size(); ++p)
      for (int c = 0; c < 3; ++c) powered[p][c] = fit.surface(p) ? std::pow(std::max(full[p][c], 0.0), g) : full[p][c];
    hypotheses.push_back({fmt::format("gamma:{:g}", g),
                          g < 1.0 ? "output ≈ colour^(1/2.2): gamma applied, which the canvas does not want"
                                  : "output ≈ colour^2.2: the colour squared-ish (a gamma undone), which the lecture's sum does not ask for",
                          std::move(powered)});
  }
  // Ambient or emissive only where N·L > 0: the diffuse terms mark where
  // that holds (for emissive, which has no light, where any light's does).
  const auto gatedBy = [&](std::initializer_list<Term> terms) {
    Colours gated = full;
    bool any = false;
    for (const auto& a : parts) {
      if (std::find(terms.begin(), terms.end(), a.term) == terms.end()) continue;
      for (std::size_t p = 0; p < full.size(); ++p) {
        double lit = 0.0;
        for (const auto& d : parts)
          if (d.term == Term::Diffuse && (a.light < 0 || d.light == a.light)) lit += d.colours[p].r + d.colours[p].g + d.colours[p].b;
        if (!(lit > 0.0)) gated[p] -= a.colours[p], any = true;
      }
    }
    return any ? std::optional<Colours>(std::move(gated)) : std::nullopt;
  };
  if (auto gated = gatedBy({Term::Ambient}))
    hypotheses.push_back({"ambient-gated", "the ambient term is added only where N·L > 0, so the side away from the light gets none: ambient belongs outside that test",
                          std::move(*gated)});
  if (auto gated = gatedBy({Term::Emissive}))
    hypotheses.push_back({"emissive-gated", "the emissive term is added only where N·L > 0, so the side away from the light does not glow: emissive belongs outside that test",
                          std::move(*gated)});
  if (auto gated = gatedBy({Term::Ambient, Term::Emissive}))
    hypotheses.push_back({"ambient-emissive-gated", "the ambient and emissive terms are added only where N·L > 0, so the side away from the light gets neither: both belong outside that test",
                          std::move(*gated)});
  // A term made with another of its light's colours: Ia where Id belongs
  // (a copied line that kept u_Lamp0Amb). A colour is constant over the
  // surface, so the term is rescaled per channel; where the own colour has
  // a zero channel the other does not, nothing can be said.
  for (const auto& part : parts) {
    if (part.light < 0 || part.term == Term::Emissive) continue;
    const auto& light = scene.lights[std::size_t(part.light)];
    const glm::dvec3& own = lightColour(light, part.term);
    for (Term other : {Term::Ambient, Term::Diffuse, Term::Specular}) {
      const glm::dvec3& taken = lightColour(light, other);
      if (other == part.term || taken == own) continue;
      glm::dvec3 ratio(0.0);
      bool derivable = true;
      for (int c = 0; c < 3; ++c) {
        if (own[c] != 0.0) ratio[c] = taken[c] / own[c];
        else derivable = derivable && taken[c] == 0.0;
      }
      if (!derivable) continue;
      Colours with = full;
      for (std::size_t p = 0; p < full.size(); ++p) with[p] += part.colours[p] * (ratio - glm::dvec3(1.0));
      hypotheses.push_back({fmt::format("{}-{}[{}]", kTermNames[std::size_t(part.term)], kLightColourNames[std::size_t(other)], part.light),
                            fmt::format("the {} term{} uses {} where {} belongs", kTermNames[std::size_t(part.term)], lightSuffix(part.light, lights),
                                        kLightColourNames[std::size_t(other)], kLightColourNames[std::size_t(part.term)]),
                            std::move(with), false,
                            {kCoefficientNames[std::size_t(part.term)], fmt::format("{}[{}]", kLightColourNames[std::size_t(other)], part.light)}});
    }
  }
  // A term with its light's and material's colours added, not multiplied
  // (`(Id + Kd) * nDotL`): the term rescaled per channel by (I + K) / (I·K);
  // where I·K has a zero channel that I + K does not, nothing can be said.
  for (const auto& part : parts) {
    if (part.light < 0) continue;
    const glm::dvec3& light = lightColour(scene.lights[std::size_t(part.light)], part.term);
    const glm::dvec3& material = materialColour(scene.material, part.term);
    glm::dvec3 ratio(0.0);
    bool derivable = true;
    for (int c = 0; c < 3; ++c) {
      const double product = light[c] * material[c], sum = light[c] + material[c];
      if (product != 0.0) ratio[c] = sum / product;
      else derivable = derivable && sum == 0.0;
    }
    if (!derivable) continue;
    Colours with = full;
    for (std::size_t p = 0; p < full.size(); ++p) with[p] += part.colours[p] * (ratio - glm::dvec3(1.0));
    const char* term = kTermNames[std::size_t(part.term)];
    const char* lightName = kLightColourNames[std::size_t(part.term)];
    const char* materialName = kCoefficientNames[std::size_t(part.term)];
    hypotheses.push_back({fmt::format("sum-for-product:{}[{}]", term, part.light),
                          fmt::format("the {} term{} adds {} and {} where the lecture multiplies them ({}·{})", term, lightSuffix(part.light, lights),
                                      lightName, materialName, lightName, materialName),
                          std::move(with), false, {materialName, fmt::format("{}[{}]", lightName, part.light)}});
  }
  // Every light's terms together k× the lecture's, the emissive term not (a
  // lamps' sum averaged, or halved once it is made).
  {
    Colours lit(full.size(), glm::dvec3(0.0));
    int litParts = 0;
    for (const auto& part : parts)
      if (part.light >= 0) lit = combine(lit, part.colours, 1.0), ++litParts;
    const double k = std::round(fit.scaleOf(lit) * 20.0) / 20.0;
    if (litParts > 1 && k > 0.04 && k < 20.0 && std::abs(k - 1.0) > 0.04)
      hypotheses.push_back({"scaled:lights:" + simpleNumber(k),
                            (lights > 1 ? "every light's terms together are " : "the light's terms together (ambient, diffuse and specular) are ") +
                                simpleNumber(k) + "× the lecture's, the emissive term aside",
                            combine(full, lit, k - 1.0), true});
  }
  // A term made with another term's material colour: Kd where Ks belongs,
  // Ka where Kd does, Kd where Ka does (a copied line that kept the wrong K).
  for (const auto& part : parts) {
    if (part.light < 0) continue;
    for (Term other : {Term::Ambient, Term::Diffuse, Term::Specular}) {
      if (other == part.term) continue;
      auto swapped = alone(scene, part.term, part.light);
      if (materialColour(swapped.material, part.term) == materialColour(swapped.material, other)) continue;
      materialColour(swapped.material, part.term) = materialColour(swapped.material, other);
      if (auto c = fit.render(swapped, *in.model))
        hypotheses.push_back({fmt::format("{}-{}[{}]", kTermNames[std::size_t(part.term)], kCoefficientNames[std::size_t(other)], part.light),
                              fmt::format("the {} term{} uses {} where {} belongs", kTermNames[std::size_t(part.term)], lightSuffix(part.light, lights),
                                          kCoefficientNames[std::size_t(other)], kCoefficientNames[std::size_t(part.term)]),
                              combine(combine(full, part.colours, -1.0), *c, 1.0), false,
                              {fmt::format("{}[{}]", kLightColourNames[std::size_t(part.term)], part.light), kCoefficientNames[std::size_t(other)]}});
    }
  }
  // The emissive term made with another material colour (`vec3 emissive =
  // u_Ka;`): a colour is constant over the surface, so no render is needed.
  for (const auto& part : parts) {
    if (part.term != Term::Emissive) continue;
    for (Term other : {Term::Ambient, Term::Diffuse, Term::Specular}) {
      const glm::dvec3& taken = materialColour(scene.material, other);
      if (taken == scene.material.emissive) continue;
      Colours with = full;
      for (std::size_t p = 0; p < full.size(); ++p)
        if (fit.surface(p)) with[p] += taken - scene.material.emissive;
      hypotheses.push_back({fmt::format("emissive-{}", kCoefficientNames[std::size_t(other)]),
                            fmt::format("the emissive term uses {} where Ke belongs", kCoefficientNames[std::size_t(other)]), std::move(with),
                            false, {kCoefficientNames[std::size_t(other)]}});
    }
  }
  // Specular variants: Is or Ks left out, another exponent; diffuse per vertex.
  for (int i = 0; i < lights; ++i) {
    const auto specular = std::find_if(parts.begin(), parts.end(), [&](const Part& p) { return p.term == Term::Specular && p.light == i; });
    if (specular != parts.end()) {
      const Colours base = combine(full, specular->colours, -1.0);
      const std::string of = lightSuffix(i, lights);
      auto noKs = alone(scene, Term::Specular, i);
      noKs.material.specular = glm::dvec3(1.0);
      if (auto c = fit.render(noKs, *in.model))
        hypotheses.push_back({fmt::format("specular-no-ks[{}]", i), "the specular term" + of + " leaves out Ks, the material's specular colour", combine(base, *c, 1.0)});
      auto noIs = alone(scene, Term::Specular, i);
      noIs.lights[std::size_t(i)].specular = glm::dvec3(1.0);
      if (auto c = fit.render(noIs, *in.model))
        hypotheses.push_back({fmt::format("specular-no-is[{}]", i), "the specular term" + of + " leaves out Is, the light's specular colour", combine(base, *c, 1.0)});
      const double se = scene.material.shininess;
      for (const double other : {2.0 * se, se / 2.0, se * se, 1.0, 3.0, 5.0, 10.0, 20.0, 50.0, 100.0, 128.0}) {
        if (std::abs(other - se) < 1e-6 || (other == se * se && se <= 2.0)) continue;
        auto exponent = alone(scene, Term::Specular, i);
        exponent.material.shininess = other;
        // A highlight under the tolerance everywhere is the term missing, said again.
        if (auto c = fit.render(exponent, *in.model); c && visible(*c, in.settings.tolerance)) {
          const std::string how = std::abs(other - 2.0 * se) < 1e-9 ? fmt::format("2× Se ({:g} where Se = {:g})", other, se)
                                  : std::abs(other - se / 2.0) < 1e-9 ? fmt::format("Se / 2 ({:g} where Se = {:g})", other, se)
                                  : std::abs(other - se * se) < 1e-9  ? fmt::format("Se² ({:g} where Se = {:g})", other, se)
                                                                      : fmt::format("{:g} where the material's Se is {:g}", other, se);
          // Named relative to Se where it is one (the scenes' Se differ: one reading for all of them).
          const std::string subject = std::abs(other - 2.0 * se) < 1e-9 ? "2×Se" : std::abs(other - se / 2.0) < 1e-9 ? "Se/2"
                                      : std::abs(other - se * se) < 1e-9  ? "Se²" : fmt::format("{:g}", other);
          hypotheses.push_back({"exponent:" + subject, "the specular exponent" + of + " is " + how, combine(base, *c, 1.0)});
        }
      }
    }
    const auto diffuse = std::find_if(parts.begin(), parts.end(), [&](const Part& p) { return p.term == Term::Diffuse && p.light == i; });
    if (diffuse != parts.end() && in.model->evaluation == reference::Evaluation::PerPixel) {
      reference::ShadingModel perVertex = *in.model;
      perVertex.evaluation = reference::Evaluation::PerVertex;
      if (auto c = fit.render(alone(scene, Term::Diffuse, i), perVertex))
        hypotheses.push_back({fmt::format("diffuse-per-vertex[{}]", i),
                              "the diffuse term" + lightSuffix(i, lights) +
                                  " is evaluated per vertex (N·L interpolated from the vertex shader) where this step asks for it per pixel",
                              combine(combine(full, diffuse->colours, -1.0), *c, 1.0)});
    }
  }

  // A reading that multiplies by a colour no input carries is no code's.
  std::erase_if(hypotheses, [&](const Hypothesis& h) {
    return std::any_of(h.reads.begin(), h.reads.end(), [&](const std::string& c) { return in.notCarried.count(c) > 0; });
  });
  // The best; every one that explains the image outright.
  std::vector<int> failing(hypotheses.size());
  for (std::size_t i = 0; i < hypotheses.size(); ++i) {
    failing[i] = fit.failingWith(hypotheses[i].colours);
    if (shares) (*shares)[hypotheses[i].subject] = double(in.failingPixels - failing[i]) / in.failingPixels;
  }
  const auto bestAt = std::min_element(failing.begin(), failing.end());
  if (bestAt == failing.end() || *bestAt >= in.failingPixels) return {};
  const int bestFailing = *bestAt;
  const int explained = in.failingPixels - bestFailing;
  const bool outright = bestFailing <= in.settings.allowedFailingPixels;
  if (!outright && (explained * 10 < in.failingPixels * 9 || bestFailing * 10 > in.failingPixels)) return {};
  std::vector<Finding> out;
  const auto finding = [&](const Hypothesis& h, int remaining, Certainty certainty) {
    Finding f{finding_kind::kTermFit,
              h.claim + (remaining <= in.settings.allowedFailingPixels ? fmt::format(" (explains all {} failing pixels)", in.failingPixels)
                                                                    : fmt::format(" (explains {} of the {} failing pixels)",
                                                                                  in.failingPixels - remaining, in.failingPixels)),
              h.subject, certainty, in.sceneName};
    f.describesImage = h.describesImage;
    f.pixelsExplained = in.failingPixels - remaining;
    f.pixelsFailing = in.failingPixels;
    return f;
  };
  if (!outright) {
    out.push_back(finding(hypotheses[std::size_t(bestAt - failing.begin())], bestFailing, Certainty::Likely));
    return out;
  }
  const int explaining = int(std::count_if(failing.begin(), failing.end(), [&](int f) { return f <= in.settings.allowedFailingPixels; }));
  for (std::size_t i = 0; i < hypotheses.size(); ++i)
    if (failing[i] <= in.settings.allowedFailingPixels)
      out.push_back(finding(hypotheses[i], failing[i], explaining == 1 ? Certainty::Proven : Certainty::Likely));
  return out;
}

}  // namespace phongcheck
