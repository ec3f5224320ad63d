#include "harness/init/webgl_version.h"

namespace phongcheck {

bool isGlslEs300(const ShaderSource& source) { return glslEsVersion(source.text) == 300; }

ValidationResult ContextOfTheShaders::validate(const ShaderPair& pair) {
  if (!isGlslEs300(pair.vertex) && !isGlslEs300(pair.fragment)) return inner_.validate(pair);
  ShaderPair webgl2 = pair;
  webgl2.target.webgl = 2;
  return inner_.validate(webgl2);
}

}  // namespace phongcheck
