// Names WebGL 1 refuses and glslang does not: identifiers that start with
// `webgl_` or `_webgl_` (reserved by WebGL), identifiers longer than 256
// characters (WebGL's limit), and gl_FragData[N] for N other than 0 (only
// index 0 exists without the WEBGL_draw_buffers extension; a shader that
// names GL_EXT_draw_buffers is left alone). Read from the code with
// comments and preprocessor lines blanked.
#pragma once

#include "harness/core/diagnostic.h"
#include "harness/source/shader_source.h"

#include <vector>

namespace phongcheck {

inline constexpr std::size_t kWebglMaxIdentifierLength = 256;

[[nodiscard]] std::vector<Diagnostic> checkWebglNames(const PreparedSource& source, const WebglTarget& target);

}  // namespace phongcheck
