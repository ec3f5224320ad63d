#include "harness/bind/conventions.h"

#include <array>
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
};

}  // namespace

std::optional<Quantity> conventionalQuantity(const std::string& variableName) {
  for (const auto& c : kConventions) {
    if (c.variable == variableName) return parseQuantity(c.quantity);
  }
  return std::nullopt;
}

std::vector<std::string> conventionalNames() {
  std::vector<std::string> names;
  for (const auto& c : kConventions) names.emplace_back(c.variable);
  return names;
}

}  // namespace phongcheck
