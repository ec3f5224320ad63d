#include "harness/probe/first_use.h"

#include "harness/bind/delivery.h"
#include "harness/probe/instrument.h"
#include "harness/probe/probe_draw.h"

#include <fmt/format.h>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <regex>
#include <set>

namespace phongcheck {
namespace {

struct Product {
  int line = 0;
  std::string text;       // as written: "u_Mvp * a_Position"
  std::string matrix;     // the uniform
  std::string attribute;  // the attribute inside the other operand
  bool matrixFirst = true;
  std::string operand;    // the other operand as written
};

const InputBinding* inputNamed(const BindingPlan& plan, const std::string& name) {
  for (const auto& b : plan.inputs)
    if (b.variable == name && b.quantity) return &b;
  return nullptr;
}

bool isMatrix(const InputBinding* b) { return b && !b->attribute && (b->type == GlslType::Mat4 || b->type == GlslType::Mat3); }

// The first product of each matrix and attribute, in source order.
std::vector<Product> productsIn(const ShaderSource& vertex, const BindingPlan& plan) {
  static const std::regex operand(R"((vec[34]\s*\([^()]*\)|[A-Za-z_]\w*(?:\.\w+)?))");
  static const std::regex product(R"((vec[34]\s*\([^()]*\)|[A-Za-z_]\w*(?:\.\w+)?)\s*\*\s*(vec[34]\s*\([^()]*\)|[A-Za-z_]\w*(?:\.\w+)?))");
  std::vector<Product> out;
  std::set<std::pair<std::string, std::string>> seen;
  for (const auto& [line, code] : linesOfMain(vertex)) {
    for (auto it = std::sregex_iterator(code.begin(), code.end(), product); it != std::sregex_iterator(); ++it) {
      const std::string left = (*it)[1], right = (*it)[2];
      const bool matrixFirst = isMatrix(inputNamed(plan, left));
      if (!matrixFirst && !isMatrix(inputNamed(plan, right))) continue;
      const std::string& other = matrixFirst ? right : left;
      std::string attribute;
      static const std::regex word(R"([A-Za-z_]\w*)");
      for (auto w = std::sregex_iterator(other.begin(), other.end(), word); w != std::sregex_iterator(); ++w) {
        const auto* b = inputNamed(plan, w->str());
        if (b && b->attribute && (b->quantity->kind == QuantityKind::Position || b->quantity->kind == QuantityKind::Normal)) attribute = w->str();
      }
      if (attribute.empty()) continue;
      const std::string matrix = matrixFirst ? left : right;
      if (!seen.insert({matrix, attribute}).second) continue;
      out.push_back({line, it->str(), matrix, attribute, matrixFirst, other});
    }
  }
  return out;
}

// The attribute's model-space value interpolated to the pixel, as its
// quantity means it: a point has w = 1, a direction w = 0.
glm::dvec4 interpolatedAttribute(const reference::Mesh& mesh, const reference::Fragment& f, bool normal) {
  glm::dvec3 v(0.0);
  for (int k = 0; k < 3; ++k) {
    const auto index = mesh.indices[3 * std::size_t(f.triangle) + std::size_t(k)];
    v += f.weights[std::size_t(k)] * glm::dvec3(normal ? mesh.normalsModel[index] : mesh.positionsModel[index]);
  }
  return glm::dvec4(v, normal ? 0.0 : 1.0);
}

glm::dmat4 uploaded(const Delivery& inputs, const std::string& name, GlslType type) {
  for (const auto& u : inputs.uniforms) {
    if (u.name != name) continue;
    if (type == GlslType::Mat3 && u.floats.size() == 9) return glm::dmat4(glm::dmat3(glm::make_mat3(u.floats.data())));
    if (u.floats.size() == 16) return glm::dmat4(glm::make_mat4(u.floats.data()));
  }
  return glm::dmat4(0.0);
}

bool near(const std::vector<double>& a, const glm::dvec4& b, int n) {
  for (int i = 0; i < n; ++i)
    if (!(std::abs(a[std::size_t(i)] - b[i]) <= 1e-3 * std::max(1.0, std::abs(b[i])))) return false;
  return true;
}

}  // namespace

std::vector<std::string> firstUseProblems(const SceneSpec& spec, const ShaderPair& shaders, const BindingPlan& plan,
                                          const reference::Mesh& mesh, const reference::Raster& raster, int x, int y,
                                          Validator& validator, Renderer& renderer) {
  std::vector<std::string> problems;
  const reference::Fragment& fragment = raster.at(x, y);
  if (fragment.triangle < 0) return problems;
  const Delivery inputs = deliver(plan, spec.scene, mesh);
  const DrawRequest request{spec.scene.width, spec.scene.height, {0.0f, 0.0f, 0.0f}, &inputs, &mesh.indices};
  const auto products = productsIn(shaders.vertex, plan);
  // `a * M` is Mᵀ·a whatever the values: said without probing. It also moves
  // the geometry, so the pixel's interpolation weights are not the
  // reference's: the other products are not probed then.
  for (const auto& p : products) {
    if (p.matrixFirst) continue;
    problems.push_back(fmt::format("{}:{}: `{}` multiplies by the transpose of {} (GLSL matrices are column-major and act on the "
                                   "column vector to their right): write `{} * {}`",
                                   shaders.vertex.file, p.line, p.text, p.matrix, p.matrix, p.operand));
  }
  if (!problems.empty() || products.empty()) return problems;
  if (!probeReaches(shaders, {Stage::Vertex, "", std::nullopt}, request, x, y, validator, renderer)) return problems;
  for (const auto& p : products) {
    const InputBinding* m = inputNamed(plan, p.matrix);
    const int n = m->type == GlslType::Mat3 ? 3 : 4;
    const std::string type = n == 3 ? "vec3" : "vec4";
    const auto drawn = drawProbed(shaders, {Stage::Vertex, p.text, std::nullopt}, type, request, validator, renderer);
    if (!drawn) continue;
    std::vector<double> value;
    for (int i = 0; i < n; ++i) value.push_back(drawn->at(x, y)[std::size_t(i)]);

    const bool normal = inputNamed(plan, p.attribute)->quantity->kind == QuantityKind::Normal;
    const glm::dmat4 matrix = uploaded(inputs, p.matrix, m->type);
    const glm::dvec4 attribute = interpolatedAttribute(mesh, fragment, normal);
    const int compared = normal ? 3 : n;  // a direction's w is nobody's business
    if (near(value, matrix * attribute, compared)) continue;
    const std::string where = fmt::format("{}:{}", shaders.vertex.file, p.line);
    if (near(value, glm::transpose(matrix) * attribute, compared)) {
      problems.push_back(fmt::format("{}: `{}` acts as the transpose of {} as sent: is the matrix built or uploaded transposed?",
                                     where, p.text, p.matrix));
    } else if (normal && near(value, matrix * glm::dvec4(glm::dvec3(attribute), 1.0), compared)) {
      problems.push_back(fmt::format("{}: `{}` gives the normal w = 1, so {}'s translation is added to a direction: give it "
                                     "w = 0 (vec4({}.xyz, 0.0)) or use a mat3",
                                     where, p.text, p.matrix, p.attribute));
    } else {
      problems.push_back(fmt::format("{}: `{}` at its first use is not {} × {} as sent", where, p.text, p.matrix, p.attribute));
    }
  }
  return problems;
}

}  // namespace phongcheck
