#include "harness/probe/probe_draw.h"

namespace phongcheck {

std::optional<FloatImage> drawProbed(const ShaderPair& shaders, const ProbeSite& site, const std::string& glslType,
                                     const DrawRequest& request, Validator& validator, Renderer& renderer) {
  std::string error;
  const auto instrumented = instrumentForProbe(shaders, site, glslType, error);
  if (!instrumented) return std::nullopt;
  const auto validated = validator.validate(*instrumented);
  if (!validated.ok() || !renderer.compile(validated.vertex.text, validated.fragment.text).ok) return std::nullopt;
  DrawResult drawn = renderer.draw(request);
  if (!drawn.error.empty()) return std::nullopt;
  return std::move(drawn.image);
}

}  // namespace phongcheck
