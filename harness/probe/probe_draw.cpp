#include "harness/probe/probe_draw.h"

#include "harness/probe/agreement.h"

#include <array>
#include <cmath>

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

bool probeReaches(const ShaderPair& shaders, ProbeSite site, const DrawRequest& request, int x, int y, Validator& validator,
                  Renderer& renderer) {
  constexpr std::array<float, 4> kConstant{0.25f, 0.5f, 0.75f, 1.0f};  // no channel a background or a clamp makes by chance
  site.expression = "vec4(0.25, 0.5, 0.75, 1.0)";
  const auto drawn = drawProbed(shaders, site, "vec4", request, validator, renderer);
  if (!drawn) return false;
  const auto got = drawn->at(x, y);
  for (std::size_t i = 0; i < 4; ++i)
    if (!(std::abs(double(got[i]) - kConstant[i]) <= kProbeAgreement)) return false;
  return true;
}

}  // namespace phongcheck
