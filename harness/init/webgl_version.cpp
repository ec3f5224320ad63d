#include "harness/init/webgl_version.h"

namespace phongcheck {

bool isGlslEs300(const ShaderSource& source) { return glslEsVersion(source.text) == 300; }

ValidationResult ContextOfTheShaders::validate(const ShaderPair& pair) {
  ShaderPair theirs = pair;
  theirs.target.limits = kNoWebglLimits;
  if (isGlslEs300(pair.vertex) || isGlslEs300(pair.fragment)) theirs.target.webgl = 2;
  return inner_.validate(theirs);
}

}  // namespace phongcheck
