#include "harness/bind/conventions.h"

#include "harness/core/ascii.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <map>
#include <regex>
#include <set>
#include <string_view>

namespace phongcheck {
namespace {

struct Convention {
  std::string_view variable;
  std::string_view quantity;
};

// The course starter style (cuon-matrix era WebGL code).
constexpr std::array kConventions{
    Convention{"a_Position", "position"},
    Convention{"a_Normal", "normal"},
    Convention{"a_Color", "color"},
    Convention{"u_MvpMatrix", "clip_from_model"},
    Convention{"u_ModelMatrix", "world_from_model"},
    Convention{"u_ViewMatrix", "eye_from_world"},
    Convention{"u_ProjMatrix", "clip_from_eye"},
    Convention{"u_ModelViewMatrix", "eye_from_model"},
    Convention{"u_NormalMatrix", "normal_world_from_model"},
    Convention{"u_eyePosWorld", "eye_position_world"},
    // The textbook style of WebGL Programming Guide: one light colour, an
    // ambient light, the surface colour as a per-vertex attribute.
    Convention{"u_LightPosition", "light[0].position_world"},
    Convention{"u_LightColor", "light[0].color"},
    Convention{"u_AmbientLight", "ambient_global"},
    // The textbook style of Angel's Interactive Computer Graphics: products
    // of light and material, eye space, a mat3 normal matrix.
    Convention{"ambientProduct", "light[0].ambient_product"},
    Convention{"diffuseProduct", "light[0].diffuse_product"},
    Convention{"specularProduct", "light[0].specular_product"},
    Convention{"shininess", "material.shininess"},
    Convention{"lightPosition", "light[0].position_eye"},
    Convention{"modelViewMatrix", "eye_from_model"},
    Convention{"projectionMatrix", "clip_from_eye"},
    Convention{"normalMatrix", "normal_eye_from_model"},
    Convention{"vPosition", "position"},
    Convention{"vNormal", "normal"},
    // Flat light and material names.
    Convention{"u_Ia", "light[0].ambient"},
    Convention{"u_Id", "light[0].diffuse"},
    Convention{"u_Is", "light[0].specular"},
    Convention{"u_Se", "material.shininess"},
    Convention{"u_shiny", "material.shininess"},
};

// More names seen in course projects (../shared/REAL-CODE.md), compared in
// lower case, as every name is on the second look.
constexpr std::array kAliases{
    Convention{"a_pos", "position"},
    Convention{"a_norm", "normal"},
    Convention{"position", "position"},
    Convention{"normal", "normal"},
    Convention{"a_colr", "color"},
    Convention{"u_mvp", "clip_from_model"},
    Convention{"u_modelmat", "world_from_model"},
    Convention{"modelmatrix", "world_from_model"},  // beside Angel's modelViewMatrix, and three.js's name
    Convention{"u_normalmat", "normal_world_from_model"},
    Convention{"u_viewmat", "eye_from_world"},
    Convention{"u_projectionmatrix", "clip_from_eye"},
    Convention{"u_projview", "clip_from_world"},
    Convention{"u_viewprojmatrix", "clip_from_world"},
    Convention{"u_normalviewmatrix", "normal_eye_from_model"},
    Convention{"u_lightposeye", "light[0].position_eye"},
    Convention{"u_lightpos", "light[0].position_world"},
    Convention{"u_diffuselight", "light[0].diffuse"},
    Convention{"u_specularlight", "light[0].specular"},
    // The eye position under its common names (u_eyeDirection holds a position too).
    Convention{"u_eyepos", "eye_position_world"},
    Convention{"u_eyeposition", "eye_position_world"},
    Convention{"u_eyeworld", "eye_position_world"},
    Convention{"u_eyedirection", "eye_position_world"},
    Convention{"u_camerapos", "eye_position_world"},
    Convention{"u_cameraposition", "eye_position_world"},
    // Light on/off switches: 1 when the scene has that light.
    Convention{"u_lighton", "light[0].enabled"},
    Convention{"u_islighton", "light[0].enabled"},
    Convention{"u_islit", "light[0].enabled"},
    Convention{"ka", "material.ambient"},
    Convention{"kd", "material.diffuse"},
    Convention{"ks", "material.specular"},
    Convention{"ke", "material.emissive"},
    Convention{"shininessval", "material.shininess"},
    // A material's reflectances named for it (WebGL Programming Guide projects that add specular).
    Convention{"u_shininess", "material.shininess"},
    Convention{"u_ambientmat", "material.ambient"},
    Convention{"u_diffusemat", "material.diffuse"},
    Convention{"u_specularmat", "material.specular"},
    Convention{"u_emissivemat", "material.emissive"},
};

std::optional<std::string> lightFieldQuantity(std::string field) {
  if (field.rfind("u_", 0) == 0) field.erase(0, 2);
  if (field == "pos" || field == "position") return "position_world";
  if (field == "ambi" || field == "amb" || field == "ambient" || field == "ia") return "ambient";
  if (field == "diff" || field == "diffuse" || field == "id") return "diffuse";
  if (field == "spec" || field == "specular" || field == "is") return "specular";
  if (field == "color" || field == "colour") return "color";
  if (field == "on" || field == "enabled" || field == "ison" || field == "islit" || field == "lit" || field == "lighton" || field == "islighton")
    return "enabled";
  // One switch per term (`ambi_on`, `diff_on`, `spec_on`): at 1 each term
  // is there, as for the light's own switch; left at 0 the sphere is black.
  for (const char* term : {"ambi", "amb", "ambient", "diff", "diffuse", "spec", "specular"})
    if (field == std::string(term) + "_on" || field == std::string(term) + "on") return "enabled";
  return std::nullopt;
}

std::optional<std::string> materialFieldQuantity(std::string field) {
  if (field.rfind("u_", 0) == 0) field.erase(0, 2);
  if (field == "emit" || field == "ke" || field == "emissive") return "emissive";
  if (field == "ambi" || field == "ka" || field == "ambient") return "ambient";
  if (field == "diff" || field == "kd" || field == "diffuse") return "diffuse";
  if (field == "spec" || field == "ks" || field == "specular") return "specular";
  if (field == "shiny" || field == "kshiny" || field == "se" || field == "shininess") return "shininess";
  return std::nullopt;
}

// A struct's field in lower case, taken apart: u_lampset[1].diff is
// ("u_lampset", 1, "diff"), u_light0.id ("u_light", 0, "id"), u_material.kd
// ("u_material", 0, "kd"). The index is the array's or the name's last
// digit, 0 to 7.
struct StructField {
  std::string base;
  int index = 0;
  std::string field;
};
std::optional<StructField> structFieldOf(const std::string& name) {
  const auto dot = name.rfind('.');
  if (dot == std::string::npos) return std::nullopt;
  StructField out{name.substr(0, dot), 0, name.substr(dot + 1)};
  std::string index = "0";
  if (const auto open = out.base.find('['); open != std::string::npos) {
    index = out.base.substr(open + 1, out.base.find(']') - open - 1);
    out.base.resize(open);
  } else if (!out.base.empty() && std::isdigit(static_cast<unsigned char>(out.base.back()))) {
    index = out.base.substr(out.base.size() - 1);
    out.base.pop_back();
  }
  if (index.size() != 1 || index[0] < '0' || index[0] > '7') return std::nullopt;
  out.index = index[0] - '0';
  return out;
}

bool namesALight(const std::string& base) {
  return base.find("lamp") != std::string::npos || base.find("light") != std::string::npos;
}

// A per-light name in lower case: the set of lights it belongs to, its
// index in that set and the light quantity it holds. The course starter's
// flat u_lamp<i>pos/amb/diff/spec (set "u_lamp") and the fields of a lamp
// or light struct (set: the struct's name).
struct LightName {
  std::string set;
  int index = 0;
  std::string quantity;  // position_world, ambient, …
};
std::optional<LightName> lightNameOf(const std::string& lowered) {
  static const std::regex flatLamp(R"(^(u_lamp)([0-7])(pos|amb|diff|spec)$)");
  std::smatch m;
  if (std::regex_match(lowered, m, flatLamp)) return LightName{m[1].str(), m[2].str()[0] - '0', *lightFieldQuantity(m[3])};
  const auto field = structFieldOf(lowered);
  if (!field || !namesALight(field->base)) return std::nullopt;
  const auto quantity = lightFieldQuantity(field->field);
  if (!quantity) return std::nullopt;
  return LightName{field->base, field->index, *quantity};
}

// A name in lower case against the tables, the per-light names above, the
// flat material names (u_Ka, u_Kshiny, …) and a material struct's fields
// (u_matlset[0].emit, u_material.kd: one material, index 0).
std::optional<std::string> lowerCaseQuantity(const std::string& lowered) {
  for (const auto& c : kConventions)
    if (asciiLower(std::string(c.variable)) == lowered) return std::string(c.quantity);
  for (const auto& c : kAliases)
    if (c.variable == lowered) return std::string(c.quantity);
  if (const auto light = lightNameOf(lowered)) return "light[" + std::to_string(light->index) + "]." + light->quantity;
  static const std::regex flatMaterial(R"(^u_(ke|ka|kd|ks|kshiny|se)$)");
  std::smatch m;
  if (std::regex_match(lowered, m, flatMaterial)) return "material." + *materialFieldQuantity(m[1]);
  const auto field = structFieldOf(lowered);
  if (!field || namesALight(field->base) || field->base.find("mat") == std::string::npos || field->index != 0) return std::nullopt;
  if (const auto f = materialFieldQuantity(field->field)) return "material." + *f;
  return std::nullopt;
}

}  // namespace

std::optional<Quantity> conventionalQuantity(const std::string& variableName) {
  // In any case (u_KD, a_position), then without a per-program digit suffix
  // (a_Pos1, u_MvpMatrix1); names whose digit is a light's index
  // (u_Lamp1Pos, u_light1.pos) are read before any digit is taken off.
  if (variableName.size() > 64) return std::nullopt;  // no listed name is longer; a long one never reaches the regexes
  const std::string lowered = asciiLower(variableName);
  if (const auto q = lowerCaseQuantity(lowered)) return parseQuantity(*q);
  std::string stripped = lowered;
  while (!stripped.empty() && std::isdigit(static_cast<unsigned char>(stripped.back()))) stripped.pop_back();
  if (stripped.size() < lowered.size() && stripped.size() >= 2 && std::isalpha(static_cast<unsigned char>(stripped.back())))
    if (const auto q = lowerCaseQuantity(stripped)) return parseQuantity(*q);
  return std::nullopt;
}

ProgramConventions::ProgramConventions(const std::vector<std::string>& inputNames) {
  // Each set's indices, in the order the sets are first named.
  std::vector<std::pair<std::string, std::set<int>>> sets;
  for (const auto& name : inputNames) {
    if (name.size() > 64 || !conventionalQuantity(name)) continue;
    const auto slot = lightNameOf(asciiLower(name));
    if (!slot) continue;
    auto it = std::find_if(sets.begin(), sets.end(), [&](const auto& s) { return s.first == slot->set; });
    if (it == sets.end()) it = sets.insert(sets.end(), {slot->set, {}});
    it->second.insert(slot->index);
  }
  std::set<int> taken;
  for (const auto& [set, indices] : sets) {
    const bool meets = std::any_of(indices.begin(), indices.end(), [&](int i) { return taken.count(i) > 0; });
    const int offset = meets ? *taken.rbegin() + 1 - *indices.begin() : 0;
    if (offset != 0) offsets_[set] = offset;
    for (const int i : indices) taken.insert(i + offset);
  }
}

std::optional<Quantity> ProgramConventions::quantity(const std::string& variableName) const {
  auto q = conventionalQuantity(variableName);
  if (!q || offsets_.empty() || !infoOf(q->kind).perLight) return q;
  if (const auto slot = lightNameOf(asciiLower(variableName)))
    if (const auto it = offsets_.find(slot->set); it != offsets_.end()) q->light += it->second;
  return q;
}

std::vector<std::string> conventionalNames() {
  std::vector<std::string> names;
  for (const auto& c : kConventions) names.emplace_back(c.variable);
  for (const char* n : {"u_LampSet[0].pos", "u_LampSet[0].ambi", "u_LampSet[0].diff", "u_LampSet[0].spec", "u_Lamp0Pos",
                        "u_MatlSet[0].emit", "u_MatlSet[0].ambi", "u_MatlSet[0].diff", "u_MatlSet[0].spec",
                        "u_MatlSet[0].shiny", "u_Ke", "u_Ka", "u_Kd", "u_Ks", "u_Kshiny"})
    names.emplace_back(n);
  return names;
}

}  // namespace phongcheck
