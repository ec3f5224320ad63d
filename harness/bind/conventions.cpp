#include "harness/bind/conventions.h"

#include <array>
#include <regex>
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

// Per-light names of the course starter code, for any light index i:
// struct arrays u_LampSet[i].pos/ambi/diff/spec (world space), and the older
// flat u_Lamp<i>Pos/Amb/Diff/Spec; materials u_MatlSet[0].emit/ambi/diff/
// spec/shiny and the flat u_Ke/u_Ka/u_Kd/u_Ks/u_Kshiny.
std::optional<std::string> patternQuantity(const std::string& name) {
  static const std::regex lampSet(R"(^u_LampSet\[([0-7])\]\.(pos|ambi|diff|spec)$)");
  static const std::regex flatLamp(R"(^u_Lamp([0-7])(Pos|Amb|Diff|Spec)$)");
  static const std::regex material(R"(^u_MatlSet\[0\]\.(emit|ambi|diff|spec|shiny)$)");
  static const std::regex flatMaterial(R"(^u_(Ke|Ka|Kd|Ks|Kshiny)$)");
  std::smatch m;
  auto lightField = [](const std::string& f) {
    if (f == "pos" || f == "Pos") return std::string("position_world");
    if (f == "ambi" || f == "Amb") return std::string("ambient");
    if (f == "diff" || f == "Diff") return std::string("diffuse");
    return std::string("specular");
  };
  auto materialField = [](const std::string& f) {
    if (f == "emit" || f == "Ke") return std::string("emissive");
    if (f == "ambi" || f == "Ka") return std::string("ambient");
    if (f == "diff" || f == "Kd") return std::string("diffuse");
    if (f == "spec" || f == "Ks") return std::string("specular");
    return std::string("shininess");
  };
  if (std::regex_match(name, m, lampSet) || std::regex_match(name, m, flatLamp)) return "light[" + m[1].str() + "]." + lightField(m[2]);
  if (std::regex_match(name, m, material) || std::regex_match(name, m, flatMaterial)) return "material." + materialField(m[1]);
  return std::nullopt;
}

}  // namespace

std::optional<Quantity> conventionalQuantity(const std::string& variableName) {
  for (const auto& c : kConventions) {
    if (c.variable == variableName) return parseQuantity(c.quantity);
  }
  if (const auto q = patternQuantity(variableName)) return parseQuantity(*q);
  return std::nullopt;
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
