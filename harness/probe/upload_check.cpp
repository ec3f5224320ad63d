#include "harness/probe/upload_check.h"

#include "harness/bind/delivery.h"
#include "harness/probe/instrument.h"
#include "harness/probe/probe_draw.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <regex>

namespace phongcheck {
namespace {

std::string literal(double v) { return fmt::format("{:.9e}", v); }

std::string vector(const std::vector<float>& v, std::size_t from, std::size_t n) {
  std::string s = n == 1 ? "" : "vec" + std::to_string(n) + "(";
  for (std::size_t i = 0; i < n; ++i) s += (i ? ", " : "") + literal(v[from + i]);
  return s + (n == 1 ? "" : ")");
}

// GLSL that is true when `u` holds what was sent; empty for types not checked.
std::string arrivedCondition(const UniformValue& u) {
  double largest = 1.0;
  for (float f : u.floats) largest = std::max(largest, double(std::abs(f)));
  const std::string tolerance = literal(1e-6 * largest);
  const auto close = [&](const std::string& value, std::size_t from, std::size_t n) {
    const std::string sent = vector(u.floats, from, n);
    if (n == 1) return "(abs(" + value + " - " + sent + ") <= " + tolerance + ")";
    const std::string t = "vec" + std::to_string(n) + "(" + tolerance + ")";
    return "all(lessThanEqual(abs(" + value + " - " + sent + "), " + t + "))";
  };
  switch (u.type) {
    case GlslType::Float: return close(u.name, 0, 1);
    case GlslType::Vec2: return close(u.name, 0, 2);
    case GlslType::Vec3: return close(u.name, 0, 3);
    case GlslType::Vec4: return close(u.name, 0, 4);
    case GlslType::Mat3:
    case GlslType::Mat4: {
      const std::size_t n = u.type == GlslType::Mat3 ? 3 : 4;
      std::string all;
      for (std::size_t c = 0; c < n; ++c) all += (c ? " && " : "") + close(u.name + "[" + std::to_string(c) + "]", c * n, n);
      return "(" + all + ")";
    }
    case GlslType::Int: return u.ints.empty() ? "" : "(" + u.name + " == " + std::to_string(u.ints.front()) + ")";
    default: return "";
  }
}

// The uniforms a stage declares by name (plain `uniform TYPE NAME;`).
std::vector<std::string> declaredUniforms(const ShaderSource& source) {
  static const std::regex declaration(R"(\buniform\s+(?:(?:lowp|mediump|highp)\s+)?\w+\s+(\w+)\s*;)");
  std::vector<std::string> names;
  for (auto it = std::sregex_iterator(source.text.begin(), source.text.end(), declaration); it != std::sregex_iterator(); ++it)
    names.push_back((*it)[1]);
  return names;
}

}  // namespace

std::vector<std::string> uploadsThatDidNotArrive(bool corruptUploads, const SceneSpec& spec, const ShaderPair& shaders,
                                                 const BindingPlan& plan, const reference::Mesh& mesh, int x, int y,
                                                 Validator& validator, Renderer& renderer) {
  std::vector<std::string> problems;
  const Delivery sent = deliver(plan, spec.scene, mesh);
  Delivery uploaded = sent;
  if (corruptUploads)
    for (auto& u : uploaded.uniforms)
      for (auto& f : u.floats) f += 0.25f;  // what a broken upload path would do
  const DrawRequest request{spec.scene.width, spec.scene.height, {0.0f, 0.0f, 0.0f}, &uploaded, &mesh.indices};
  // 1 at the pixel when every condition holds.
  const auto holds = [&](Stage stage, const std::string& condition) {
    const auto drawn = drawProbed(shaders, {stage, "float(" + condition + ")", std::nullopt}, "float", request, validator, renderer);
    return !drawn || drawn->at(x, y)[0] > 0.5f;  // nothing drawn: cannot ask, no claim
  };
  for (Stage stage : {Stage::Vertex, Stage::Fragment}) {
    std::vector<const UniformValue*> checked;
    std::string all;
    for (const auto& name : declaredUniforms(stage == Stage::Vertex ? shaders.vertex : shaders.fragment)) {
      const auto it = std::find_if(sent.uniforms.begin(), sent.uniforms.end(), [&](const UniformValue& u) { return u.name == name; });
      if (it == sent.uniforms.end() || arrivedCondition(*it).empty()) continue;
      checked.push_back(&*it);
      all += (all.empty() ? "" : " && ") + arrivedCondition(*it);
    }
    if (all.empty() || holds(stage, all)) continue;
    if (!holds(stage, "true")) continue;  // the control: a probe that cannot read back `true` here proves nothing
    std::string names;
    for (const UniformValue* u : checked)
      if (!holds(stage, arrivedCondition(*u))) names += (names.empty() ? "" : ", ") + u->name;
    problems.push_back(fmt::format("harness self-check: {} in the {} shader do not hold what the harness sent; the harness is at "
                                   "fault, not the shader: please report it",
                                   names.empty() ? "the uniforms together" : names, stageName(stage)));
  }
  return problems;
}

}  // namespace phongcheck
