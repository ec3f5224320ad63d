#include "harness/bind/quantity.h"

#include <algorithm>
#include <array>
#include <charconv>

namespace phongcheck {
namespace {

using K = QuantityKind;
using S = Shape;

constexpr std::array kQuantities{
    QuantityInfo{K::Position, "position", false, true, S::Point, "vertex position, model space"},
    QuantityInfo{K::Normal, "normal", false, true, S::Direction, "vertex normal, model space"},
    QuantityInfo{K::Color, "color", false, true, S::Colour, "per-vertex surface colour = Kd"},
    QuantityInfo{K::ClipFromModel, "clip_from_model", false, false, S::Matrix4, "projection · view · model (MVP)"},
    QuantityInfo{K::WorldFromModel, "world_from_model", false, false, S::Matrix4, "model matrix"},
    QuantityInfo{K::EyeFromWorld, "eye_from_world", false, false, S::Matrix4, "view matrix"},
    QuantityInfo{K::ClipFromEye, "clip_from_eye", false, false, S::Matrix4, "projection"},
    QuantityInfo{K::EyeFromModel, "eye_from_model", false, false, S::Matrix4, "model-view"},
    QuantityInfo{K::ClipFromWorld, "clip_from_world", false, false, S::Matrix4, "projection · view"},
    QuantityInfo{K::NormalWorldFromModel, "normal_world_from_model", false, false, S::NormalMatrix,
                 "inverse transpose of world_from_model"},
    QuantityInfo{K::NormalEyeFromModel, "normal_eye_from_model", false, false, S::NormalMatrix,
                 "inverse transpose of eye_from_model"},
    QuantityInfo{K::EyePositionWorld, "eye_position_world", false, false, S::Point, "camera position, world space"},
    QuantityInfo{K::LightPositionWorld, "position_world", true, false, S::Point, "point light position, world space"},
    QuantityInfo{K::LightPositionEye, "position_eye", true, false, S::Point, "point light position, eye space"},
    QuantityInfo{K::LightAmbient, "ambient", true, false, S::Colour, "Ia"},
    QuantityInfo{K::LightDiffuse, "diffuse", true, false, S::Colour, "Id"},
    QuantityInfo{K::LightSpecular, "specular", true, false, S::Colour, "Is"},
    QuantityInfo{K::LightColor, "color", true, false, S::Colour, "one light colour for Id and Is"},
    QuantityInfo{K::LightAmbientProduct, "ambient_product", true, false, S::Colour, "Ia·Ka"},
    QuantityInfo{K::LightDiffuseProduct, "diffuse_product", true, false, S::Colour, "Id·Kd"},
    QuantityInfo{K::LightSpecularProduct, "specular_product", true, false, S::Colour, "Is·Ks"},
    QuantityInfo{K::LightAttenuation, "attenuation", true, false, S::Coefficients, "c1, c2, c3"},
    QuantityInfo{K::LightEnabled, "enabled", true, false, S::Flag, "1 when the scene has that light"},
    QuantityInfo{K::AmbientGlobal, "ambient_global", false, false, S::Colour, "Σ Ia over the lights"},
    QuantityInfo{K::MaterialEmissive, "material.emissive", false, false, S::Colour, "Ke"},
    QuantityInfo{K::MaterialAmbient, "material.ambient", false, false, S::Colour, "Ka"},
    QuantityInfo{K::MaterialDiffuse, "material.diffuse", false, false, S::Colour, "Kd"},
    QuantityInfo{K::MaterialSpecular, "material.specular", false, false, S::Colour, "Ks"},
    QuantityInfo{K::MaterialShininess, "material.shininess", false, false, S::Scalar, "Se"},
};

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) == std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::span<const QuantityInfo> allQuantities() { return kQuantities; }

const QuantityInfo& infoOf(QuantityKind kind) {
  return *std::find_if(kQuantities.begin(), kQuantities.end(), [&](const QuantityInfo& q) { return q.kind == kind; });
}

std::optional<Quantity> parseQuantity(std::string_view text) {
  int light = 0;
  bool perLight = false;
  if (text.rfind("light[", 0) == 0) {
    const std::size_t close = text.find("].");
    if (close == std::string_view::npos) return std::nullopt;
    const auto digits = text.substr(6, close - 6);
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), light);
    if (ec != std::errc() || end != digits.data() + digits.size() || light < 0 || light > 7) return std::nullopt;
    text = text.substr(close + 2);
    perLight = true;
  }
  for (const auto& q : kQuantities) {
    if (q.perLight == perLight && q.name == text) return Quantity{q.kind, light};
  }
  return std::nullopt;
}

std::string quantityName(const Quantity& q) {
  const auto& info = infoOf(q.kind);
  if (!info.perLight) return std::string(info.name);
  return "light[" + std::to_string(q.light) + "]." + std::string(info.name);
}

bool accepts(Shape shape, GlslType t) {
  switch (shape) {
    case Shape::Point: case Shape::Direction: case Shape::Colour: return t == GlslType::Vec3 || t == GlslType::Vec4;
    case Shape::Coefficients: return t == GlslType::Vec3;
    case Shape::Matrix4: return t == GlslType::Mat4;
    case Shape::NormalMatrix: return t == GlslType::Mat3 || t == GlslType::Mat4;
    case Shape::Scalar: return t == GlslType::Float || t == GlslType::Int;
    case Shape::Flag: return t == GlslType::Bool || t == GlslType::Int || t == GlslType::Float;
  }
  return false;
}

std::string acceptedTypesText(Shape shape) {
  switch (shape) {
    case Shape::Point: case Shape::Direction: case Shape::Colour: return "vec3 or vec4";
    case Shape::Coefficients: return "vec3";
    case Shape::Matrix4: return "mat4";
    case Shape::NormalMatrix: return "mat3 or mat4";
    case Shape::Scalar: return "float or int";
    case Shape::Flag: return "bool, int or float";
  }
  return "?";
}

std::vector<std::string> allQuantityNames() {
  std::vector<std::string> names;
  for (const auto& q : kQuantities) names.push_back(q.perLight ? "light[0]." + std::string(q.name) : std::string(q.name));
  return names;
}

std::vector<std::string> quantityNamesFor(GlslType type, bool attribute) {
  std::vector<std::string> names;
  for (const auto& q : kQuantities) {
    if (q.attribute != attribute || !accepts(q.shape, type)) continue;
    names.push_back(q.perLight ? "light[0]." + std::string(q.name) : std::string(q.name));
  }
  return names;
}

std::vector<std::string> closestNames(std::string_view name, const std::vector<std::string>& candidates, std::size_t n) {
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const auto& c : candidates) scored.emplace_back(editDistance(name, c), c);
  std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  const std::size_t limit = std::max<std::size_t>(3, name.size() / 2);  // beyond this a guess is noise
  for (const auto& [distance, c] : scored) {
    if (out.size() == n || distance > limit) break;
    out.push_back(c);
  }
  return out;
}

}  // namespace phongcheck
