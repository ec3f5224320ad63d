#include "reference/intermediates.h"

#include "reference/reference_image.h"

#include <algorithm>

namespace reference {
namespace {

std::vector<double> v3(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

// One pixel of an image already rendered.
PixelIntermediates atPixel(const ReferenceImage& image, const ShadingContext& context, const Scene& scene, const Mesh& mesh,
                           const ShadingModel& model, int x, int y) {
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
    const auto v = shadeVertex(model, glm::dvec3(mesh.positionsModel[tri[k]]), glm::dvec3(mesh.normalsModel[tri[k]]), context);
    positionEye += frag.weights[std::size_t(k)] * v.positionEye;
    normalEye += frag.weights[std::size_t(k)] * v.normalEye;
    normalModel += frag.weights[std::size_t(k)] * glm::dvec3(mesh.normalsModel[tri[k]]);
  }
  const glm::dmat4 worldFromEye = glm::inverse(context.transforms.eyeFromWorld);
  const glm::dmat3 worldFromEyeDirections(worldFromEye);
  auto both = [&](const std::string& name, const glm::dvec3& eyeDirection, bool point) {
    out.values.push_back({name, "eye", v3(eyeDirection)});
    out.values.push_back({name, "world", v3(point ? glm::dvec3(worldFromEye * glm::dvec4(eyeDirection, 1.0)) : worldFromEyeDirections * eyeDirection)});
  };
  out.values.push_back({"N", "model", v3(normalModel)});
  out.values.push_back({"length(N)", "", {glm::length(normalEye)}});
  const glm::dvec3 N = glm::normalize(normalEye);
  both("N", N, false);
  both("P", positionEye, true);
  if (!context.lights.empty()) {
    const glm::dvec3 toLight = towardsLight(positionEye, context.lights.front(), {});
    const glm::dvec3 L = glm::normalize(toLight), V = glm::normalize(-positionEye);
    const glm::dvec3 R = glm::reflect(-L, N), H = glm::normalize(L + V);
    both("L", L, false);
    both("V", V, false);
    both("light − P", toLight, false);  // L before normalising
    both("eye − P", -positionEye, false);
    both("L + V", L + V, false);        // H before normalising
    both("R", R, false);
    both("H", H, false);
    out.values.push_back({"N·L", "", {glm::dot(N, L)}});
    out.values.push_back({"max(0, N·L)", "", {std::max(0.0, glm::dot(N, L))}});
    out.values.push_back({"R·V", "", {glm::dot(R, V)}});
    out.values.push_back({"max(0, R·V)", "", {std::max(0.0, glm::dot(R, V))}});
    out.values.push_back({"N·H", "", {glm::dot(N, H)}});
    out.values.push_back({"max(0, N·H)", "", {std::max(0.0, glm::dot(N, H))}});
    out.values.push_back({"d", "", {glm::length(toLight)}});
    out.values.push_back({"Att", "", {attenuation(context.lights.front().light, glm::length(toLight))}});
    const LightingTerms t = lightPoint(positionEye, N, context.lights, scene.material, model.lighting);
    out.values.push_back({"emissive", "", v3(t.emissive)});
    out.values.push_back({"ambient", "", v3(t.ambient)});
    out.values.push_back({"diffuse", "", v3(t.diffuse)});
    out.values.push_back({"specular", "", v3(t.specular)});
  }
  out.values.push_back({"colour", "", v3(image.colourAt(x, y))});
  return out;
}

}  // namespace

std::vector<PixelIntermediates> intermediatesIn(const Scene& scene, const Mesh& mesh, const ShadingModel& model, int x0, int y0,
                                                int width, int height, double band) {
  std::vector<PixelIntermediates> out;
  const ReferenceImage image = renderReference(scene, mesh, model, band);
  if (!image.ok() || x0 < 0 || y0 < 0 || width < 1 || height < 1 || x0 + width > scene.width || y0 + height > scene.height) {
    out.push_back({false, {}, image.ok() ? "region outside the image" : image.error});
    return out;
  }
  const ShadingContext context = makeShadingContext(scene);
  out.reserve(std::size_t(width) * height);
  for (int y = y0; y < y0 + height; ++y)
    for (int x = x0; x < x0 + width; ++x) out.push_back(atPixel(image, context, scene, mesh, model, x, y));
  return out;
}

PixelIntermediates intermediatesAt(const Scene& scene, const Mesh& mesh, const ShadingModel& model, int x, int y, double band) {
  if (x < 0 || y < 0 || x >= scene.width || y >= scene.height) return {false, {}, "pixel outside the image"};
  return intermediatesIn(scene, mesh, model, x, y, 1, 1, band).front();
}

}  // namespace reference
