#include "harness/probe/nan_source.h"

#include "harness/bind/delivery.h"
#include "harness/probe/instrument.h"
#include "harness/probe/probe_draw.h"

#include <regex>
#include <sstream>
#include <vector>

namespace phongcheck {
namespace {

struct Candidate {
  Stage stage;
  int line;  // the user's line
  std::string operation, condition, why;
};

// The argument text of a call whose '(' is at `open`, if it closes on the line.
std::optional<std::string> argumentsAt(const std::string& line, std::size_t open) {
  int depth = 0;
  for (std::size_t i = open; i < line.size(); ++i) {
    if (line[i] == '(') ++depth;
    if (line[i] == ')' && --depth == 0) return line.substr(open + 1, i - open - 1);
  }
  return std::nullopt;
}

// Splits "a, b" at the top-level comma.
std::pair<std::string, std::string> splitArguments(const std::string& args) {
  int depth = 0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == '(') ++depth;
    if (args[i] == ')') --depth;
    if (args[i] == ',' && depth == 0) return {args.substr(0, i), args.substr(i + 1)};
  }
  return {args, ""};
}

// For float and vecN alike: some component below zero / zero or below.
std::string negative(const std::string& a) { return "(length(min(" + a + ", 0.0)) > 0.0)"; }
std::string zeroOrNegative(const std::string& a) { return "(" + negative(a) + " || !(length(" + a + ") > 0.0))"; }

std::vector<Candidate> candidatesIn(const ShaderSource& source, Stage stage) {
  static const std::regex call(R"(\b(normalize|pow|sqrt|inversesqrt|log|log2)\s*\()");
  static const std::regex division(R"(/\s*(\([^()]*\)|[A-Za-z_]\w*(?:\.\w+)?))");
  std::vector<Candidate> out;
  for (const auto& [userLine, code] : linesOfMain(source)) {
    for (auto it = std::sregex_iterator(code.begin(), code.end(), call); it != std::sregex_iterator(); ++it) {
      const std::string name = (*it)[1];
      const auto args = argumentsAt(code, std::size_t(it->position(0) + it->length(0)) - 1);
      if (!args) continue;
      const std::string op = name + "(" + *args + ")";
      if (name == "normalize") out.push_back({stage, userLine, op, "!(length(" + *args + ") > 0.0)", "its argument has zero length (or is already NaN)"});
      else if (name == "pow") out.push_back({stage, userLine, op, negative(splitArguments(*args).first), "its base is negative (pow of a negative number is NaN)"});
      else if (name == "sqrt") out.push_back({stage, userLine, op, negative(*args), "its argument is negative"});
      else out.push_back({stage, userLine, op, zeroOrNegative(*args), "its argument is zero or negative"});
    }
    for (auto it = std::sregex_iterator(code.begin(), code.end(), division); it != std::sregex_iterator(); ++it) {
      const std::string divisor = (*it)[1];
      out.push_back({stage, userLine, "… / " + divisor, "!(length(" + divisor + ") > 0.0)", "it divides by zero"});
    }
  }
  return out;
}

}  // namespace

std::optional<NanSource> findNanSource(const SceneSpec& spec, const ShaderPair& shaders, const BindingPlan& plan,
                                       const reference::Mesh& mesh, Validator& validator, Renderer& renderer) {
  std::vector<Candidate> candidates = candidatesIn(shaders.vertex, Stage::Vertex);
  for (auto& c : candidatesIn(shaders.fragment, Stage::Fragment)) candidates.push_back(std::move(c));
  const Delivery inputs = deliver(plan, spec.scene, mesh);
  const DrawRequest request{spec.scene.width, spec.scene.height, {0.0f, 0.0f, 0.0f}, &inputs, &mesh.indices};
  for (const auto& c : candidates) {
    // The flag written as the colour's red channel; 1 where the condition holds. Nothing drawn:
    // a condition that does not type-check for this operand, so not this one.
    const auto drawn = drawProbed(shaders, {c.stage, "float(" + c.condition + ")", c.line}, "float", request, validator, renderer);
    if (!drawn) continue;
    NanSource found{c.stage == Stage::Vertex ? shaders.vertex.file : shaders.fragment.file, c.line, c.operation, c.why};
    for (int y = 0; y < drawn->height; ++y)
      for (int x = 0; x < drawn->width; ++x)
        if (drawn->at(x, y)[0] > 0.5f) {
          if (found.pixels++ == 0) found.x = x, found.y = y;
        }
    if (found.pixels > 0) return found;
  }
  return std::nullopt;
}

}  // namespace phongcheck
