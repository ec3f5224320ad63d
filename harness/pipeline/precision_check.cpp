#include "harness/pipeline/precision_check.h"

#include "harness/bind/delivery.h"

#include <algorithm>
#include <cmath>

namespace phongcheck {
std::string withHighPrecision(const std::string& text) {
  const std::string defines = "#define mediump highp\n#define lowp highp\n";
  const auto version = text.find("#version");
  if (version == std::string::npos) return defines + text;
  const auto lineEnd = text.find('\n', version);
  if (lineEnd == std::string::npos) return text + "\n" + defines;
  return text.substr(0, lineEnd + 1) + defines + text.substr(lineEnd + 1);
}

PrecisionDrift checkPrecision(const StepSpec& step, const SceneSpec& scene, const ShaderPair& shaders, const CheckOptions& options,
                              Validator& validator, Renderer& renderer) {
  PrecisionDrift out;
  out.scene = scene.name;
  const ValidationResult validated = validator.validate(shaders);
  if (!validated.ok()) {
    out.error = "the shaders do not compile";
    return out;
  }
  const BindingPlan plan = planBindings(validated.interface, bindingRequestFor(step, shaders, options));
  if (!plan.ok()) {
    out.error = "the shaders' inputs cannot be bound";
    return out;
  }
  const reference::Mesh mesh = meshFor(scene);
  const Delivery inputs = deliver(plan, scene.scene, mesh);
  const DrawRequest draw{scene.scene.width, scene.scene.height, {0.0f, 0.0f, 0.0f}, &inputs, &mesh.indices};
  FloatImage images[2];
  const std::pair<std::string, std::string> programs[2] = {
      {validated.vertex.text, validated.fragment.text},
      {withHighPrecision(validated.vertex.text), withHighPrecision(validated.fragment.text)}};
  for (int i = 0; i < 2; ++i) {
    if (!renderer.compile(programs[i].first, programs[i].second).ok) {
      out.error = i == 0 ? "Mesa refused the shaders" : "Mesa refused the shaders with mediump redefined as highp";
      return out;
    }
    DrawResult drawn = renderer.draw(draw);
    if (!drawn.error.empty()) {
      out.error = "renderer: " + drawn.error;
      return out;
    }
    images[i] = std::move(drawn.image);
  }
  for (int y = 0; y < images[0].height; ++y) {
    for (int x = 0; x < images[0].width; ++x) {
      const auto a = images[0].at(x, y), b = images[1].at(x, y);
      double drift = 0.0;
      for (std::size_t c = 0; c < 3; ++c) drift = std::max(drift, std::abs(canvasStored(a[c]) - canvasStored(b[c])));
      if (drift > scene.compare.tolerance) ++out.driftingPixels;
      if (drift > out.maxDrift) out.maxDrift = drift, out.x = x, out.y = y;
    }
  }
  return out;
}

}  // namespace phongcheck
