#include "reference/intermediates.h"

#include "reference/reference_image.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <utility>

namespace reference {
namespace {

std::vector<double> v3(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

// The named quantities at one evaluation point (colour aside), and the
// known wrong forms there.
struct Quantities {
  std::vector<NamedValue> values, wrongForms;
};

Quantities quantitiesAt(const glm::dvec3& positionEye, const glm::dvec3& normalEye, const glm::dvec3& normalModel,
                        const ShadingContext& context, const ShadingModel& model) {
  Quantities out;
  std::vector<NamedValue>& values = out.values;
  const glm::dmat4 worldFromEye = glm::inverse(context.transforms.eyeFromWorld);
  const glm::dmat3 worldFromEyeDirections(worldFromEye);
  auto both = [&](const std::string& name, const glm::dvec3& eyeDirection, bool point, const std::string& mistake = {}) {
    auto& into = mistake.empty() ? out.values : out.wrongForms;
    into.push_back({name, "eye", v3(eyeDirection), mistake});
    into.push_back({name, "world", v3(point ? glm::dvec3(worldFromEye * glm::dvec4(eyeDirection, 1.0)) : worldFromEyeDirections * eyeDirection),
                    mistake});
  };
  values.push_back({"length(N)", "", {glm::length(normalEye)}});
  const glm::dvec3 N = glm::normalize(normalEye);
  both("N", N, false);
  both("P", positionEye, true);
  // After the spaces lighting is done in: where the model matrix is the
  // identity a right normal equals this too, and is named by those first.
  values.push_back({"N", "model", v3(normalModel)});
  // Each light's own vectors, and in a scene of several its own terms: a
  // lamp loop's variables hold one light's values, and the sums hold them
  // all. Light 0 keeps the plain names.
  for (std::size_t k = 0; k < context.lights.size(); ++k) {
    const std::string of = k == 0 ? "" : " of light " + std::to_string(k);
    const EyeLight& light = context.lights[k];
    const glm::dvec3 toLight = towardsLight(positionEye, light, {});
    const glm::dvec3 L = glm::normalize(toLight), V = glm::normalize(-positionEye);
    const glm::dvec3 R = glm::reflect(-L, N), H = glm::normalize(L + V);
    both("L" + of, L, false);
    if (k == 0) {
      both("V", V, false);
      both("eye − P", -positionEye, false);
    }
    both("light − P" + of, toLight, false);  // L before normalising
    both("L + V" + of, L + V, false);        // H before normalising
    both("R" + of, R, false);
    both("H" + of, H, false);
    // A sign flipped inside H or R: the first diverging value is named as that form.
    both("normalize(L − V)" + of, glm::normalize(L - V), false, "H made with −V");
    both("normalize(V − L)" + of, glm::normalize(V - L), false, "H made with −L");
    both("reflect(L, N)" + of, glm::reflect(L, N), false, "R made with L where the lecture reflects −L");
    values.push_back({"N·L" + of, "", {glm::dot(N, L)}});
    values.push_back({"max(0, N·L)" + of, "", {std::max(0.0, glm::dot(N, L))}});
    values.push_back({"R·V" + of, "", {glm::dot(R, V)}});
    values.push_back({"max(0, R·V)" + of, "", {std::max(0.0, glm::dot(R, V))}});
    values.push_back({"N·H" + of, "", {glm::dot(N, H)}});
    values.push_back({"max(0, N·H)" + of, "", {std::max(0.0, glm::dot(N, H))}});
    // The highlight's factor before Is·Ks (`e64 = pow(…)`), with either cosine.
    const double se = context.scene->material.shininess;
    values.push_back({"max(0, R·V)^Se" + of, "", {std::pow(std::max(0.0, glm::dot(R, V)), se)}});
    values.push_back({"max(0, N·H)^Se" + of, "", {std::pow(std::max(0.0, glm::dot(N, H)), se)}});
    values.push_back({"d" + of, "", {glm::length(toLight)}});
    values.push_back({"d²" + of, "", {glm::dot(toLight, toLight)}});  // the inverse square's, as dot(toLight, toLight)
    values.push_back({"Att" + of, "", {attenuation(light.light, glm::length(toLight))}});
  }
  // The sum's terms: emissive, then each light's (one light: the plain names).
  std::vector<std::pair<std::string, glm::dvec3>> terms;
  if (!context.lights.empty()) {
    const LightingTerms t = lightPoint(positionEye, N, context.lights, context.scene->material, model.lighting);
    values.push_back({"emissive", "", v3(t.emissive)});
    values.push_back({"ambient", "", v3(t.ambient)});
    values.push_back({"diffuse", "", v3(t.diffuse)});
    values.push_back({"specular", "", v3(t.specular)});
    terms = {{"emissive", t.emissive}};
    if (context.lights.size() == 1) terms.insert(terms.end(), {{"ambient", t.ambient}, {"diffuse", t.diffuse}, {"specular", t.specular}});
  }
  for (std::size_t k = 0; context.lights.size() > 1 && k < context.lights.size(); ++k) {
    const LightingTerms t = lightPoint(positionEye, N, {context.lights[k]}, context.scene->material, model.lighting);
    const std::string of = " of light " + std::to_string(k);
    values.push_back({"ambient" + of, "", v3(t.ambient)});
    values.push_back({"diffuse" + of, "", v3(t.diffuse)});
    values.push_back({"specular" + of, "", v3(t.specular)});
    values.push_back({"ambient + diffuse + specular" + of, "", v3(t.ambient + t.diffuse + t.specular)});  // one lamp's sum
    terms.insert(terms.end(), {{"ambient" + of, t.ambient}, {"diffuse" + of, t.diffuse}, {"specular" + of, t.specular}});
  }
  // A light's diffuse and specular parts before its attenuation (`vec3 dif =
  // Id·Kd·N·L;` then `att * (dif + spc)`): right so far, so the walk goes on
  // to the line that attenuates them.
  for (std::size_t k = 0; k < context.lights.size(); ++k) {
    if (context.lights[k].light.attenuation == Attenuation::None) continue;
    EyeLight unattenuated = context.lights[k];
    unattenuated.light.attenuation = Attenuation::None;
    const LightingTerms t = lightPoint(positionEye, N, {unattenuated}, context.scene->material, model.lighting);
    const std::string of = k == 0 ? "" : " of light " + std::to_string(k);
    values.push_back({"diffuse before Att" + of, "", v3(t.diffuse)});
    values.push_back({"specular before Att" + of, "", v3(t.specular)});
    values.push_back({"diffuse + specular before Att" + of, "", v3(t.diffuse + t.specular)});
  }
  // Every partial sum of them (`vec3 c = Ke + Ia·Ka;` before the lamps are
  // added): a sum still being built is right so far, and a walk that took
  // it for a wrong value would stop a line early. Up to 7 terms (two lights).
  if (terms.size() <= 7)
    for (unsigned mask = 1; mask < (1u << terms.size()); ++mask) {
      if (std::popcount(mask) < 2) continue;
      std::string name;
      glm::dvec3 sum(0.0);
      for (std::size_t i = 0; i < terms.size(); ++i)
        if (mask & (1u << i)) name += (name.empty() ? "" : " + ") + terms[i].first, sum += terms[i].second;
      values.push_back({name, "", v3(sum)});
    }
  // Last, the scene's own inputs as delivered: a copy of one (`vec3 k =
  // u_Lamp.falloff;`) holds what was sent, which is no mistake.
  const Material& material = context.scene->material;
  values.push_back({"Ke", "", v3(material.emissive)});
  values.push_back({"Ka", "", v3(material.ambient)});
  values.push_back({"Kd", "", v3(material.diffuse)});
  values.push_back({"Ks", "", v3(material.specular)});
  values.push_back({"Se", "", {material.shininess}});
  for (std::size_t k = 0; k < context.lights.size(); ++k) {
    const std::string of = k == 0 ? "" : " of light " + std::to_string(k);
    const Light& light = context.lights[k].light;
    values.push_back({"Ia" + of, "", v3(light.ambient)});
    values.push_back({"Id" + of, "", v3(light.diffuse)});
    values.push_back({"Is" + of, "", v3(light.specular)});
    values.push_back({"c1, c2, c3" + of, "", v3(light.attenuationCoefficients)});
  }
  return out;
}

// Adds w × each value of `add` to `sum` (the same list, in the same order; empty: started).
void addWeighted(std::vector<NamedValue>& sum, const std::vector<NamedValue>& add, double w) {
  if (sum.empty()) {
    sum = add;
    for (auto& q : sum)
      for (auto& c : q.value) c *= w;
    return;
  }
  for (std::size_t i = 0; i < add.size(); ++i)
    for (std::size_t c = 0; c < add[i].value.size(); ++c) sum[i].value[c] += w * add[i].value[c];
}

// One pixel of an image already rendered. `atVertices`: each quantity is
// evaluated at the triangle's vertices and interpolated, as a vertex
// shader's value reaches the pixel; else at the interpolated P and N.
PixelIntermediates atPixel(const ReferenceImage& image, const ShadingContext& context, const Scene& scene, const Mesh& mesh,
                           const ShadingModel& model, int x, int y, bool atVertices) {
  PixelIntermediates out;
  const Fragment& frag = image.raster.at(x, y);
  out.covered = frag.triangle >= 0;
  if (!out.covered) {
    out.values.push_back({"colour", "", v3(scene.background)});
    return out;
  }
  const std::uint32_t* tri = &mesh.indices[3 * std::size_t(frag.triangle)];
  glm::dvec3 positionEye(0.0), normalEye(0.0), normalModel(0.0);
  for (int k = 0; k < 3; ++k) {
    const double w = frag.weights[std::size_t(k)];
    const glm::dvec3 vertexNormalModel(mesh.normalsModel[tri[k]]);
    const auto v = shadeVertex(model, glm::dvec3(mesh.positionsModel[tri[k]]), vertexNormalModel, context);
    positionEye += w * v.positionEye;
    normalEye += w * v.normalEye;
    normalModel += w * vertexNormalModel;
    if (!atVertices) continue;
    const auto atVertex = quantitiesAt(v.positionEye, v.normalEye, vertexNormalModel, context, model);
    addWeighted(out.values, atVertex.values, w);
    addWeighted(out.wrongForms, atVertex.wrongForms, w);
  }
  if (!atVertices) {
    auto here = quantitiesAt(positionEye, normalEye, normalModel, context, model);
    out.values = std::move(here.values);
    out.wrongForms = std::move(here.wrongForms);
  }
  out.values.push_back({"colour", "", v3(image.colourAt(x, y))});
  return out;
}

}  // namespace

std::vector<PixelIntermediates> intermediatesIn(const Scene& scene, const Mesh& mesh, const ShadingModel& model, int x0, int y0,
                                                int width, int height, double band, bool atVertices) {
  std::vector<PixelIntermediates> out;
  const ReferenceImage image = renderReference(scene, mesh, model, band);
  if (!image.ok() || x0 < 0 || y0 < 0 || width < 1 || height < 1 || x0 + width > scene.width || y0 + height > scene.height) {
    out.push_back({false, {}, image.ok() ? "region outside the image" : image.error, {}});
    return out;
  }
  const ShadingContext context = makeShadingContext(scene);
  out.reserve(std::size_t(width) * height);
  for (int y = y0; y < y0 + height; ++y)
    for (int x = x0; x < x0 + width; ++x) out.push_back(atPixel(image, context, scene, mesh, model, x, y, atVertices));
  return out;
}

PixelIntermediates intermediatesAt(const Scene& scene, const Mesh& mesh, const ShadingModel& model, int x, int y, double band,
                                   bool atVertices) {
  if (x < 0 || y < 0 || x >= scene.width || y >= scene.height) return {false, {}, "pixel outside the image", {}};
  return intermediatesIn(scene, mesh, model, x, y, 1, 1, band, atVertices).front();
}

}  // namespace reference
