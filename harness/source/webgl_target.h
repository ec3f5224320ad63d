// What the page compiles a shader pair for: the WebGL version of its
// context, the extensions it enables with getExtension, and the device limits
// its shaders must fit. A manifest's [webgl] table sets it; by default WebGL 1
// with no extension, at the limits every WebGL 1 device guarantees.
#pragma once

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace phongcheck {

// The WebGL 1 extensions a shader names with #extension: its GLSL name, and
// the name the page enables it by (gl.getExtension).
struct ShaderExtension {
  const char* glsl;
  const char* webgl;
};
inline constexpr std::array<ShaderExtension, 4> kShaderExtensions{{
    {"GL_OES_standard_derivatives", "OES_standard_derivatives"},
    {"GL_EXT_frag_depth", "EXT_frag_depth"},
    {"GL_EXT_shader_texture_lod", "EXT_shader_texture_lod"},
    {"GL_EXT_draw_buffers", "WEBGL_draw_buffers"},
}};

// Their WebGL names, as a manifest and `check --extension` give them.
[[nodiscard]] inline std::vector<std::string> shaderExtensionNames() {
  std::vector<std::string> names;
  for (const auto& e : kShaderExtensions) names.push_back(e.webgl);
  return names;
}

struct WebglLimits {
  // WebGL 1.0's guaranteed minimums (GLSL ES 1.00 Appendix A.7, OpenGL ES 2.0 table 6.20).
  int maxVaryingVectors = 8;
  int maxVertexUniformVectors = 128;
  int maxFragmentUniformVectors = 16;
  int maxVertexAttribs = 8;
  friend bool operator==(const WebglLimits&, const WebglLimits&) = default;
};

// Each limit under the name a manifest's [webgl] table gives it.
struct WebglLimitKey {
  const char* key;
  int WebglLimits::*field;
};
inline constexpr std::array<WebglLimitKey, 4> kWebglLimitKeys{{{"max_varying_vectors", &WebglLimits::maxVaryingVectors},
                                                               {"max_vertex_uniform_vectors", &WebglLimits::maxVertexUniformVectors},
                                                               {"max_fragment_uniform_vectors", &WebglLimits::maxFragmentUniformVectors},
                                                               {"max_vertex_attribs", &WebglLimits::maxVertexAttribs}}};

// The rule for a limit a manifest or `check --limit` raises: a whole number
// from what every WebGL 1 device has to 2^20. An error message, or "" when
// `value` was set.
[[nodiscard]] inline std::string setWebglLimit(WebglLimits& limits, const std::string& key, long long value) {
  constexpr long long kMost = 1 << 20;
  const WebglLimits guaranteed;
  std::string keys;
  for (const auto& [name, field] : kWebglLimitKeys) {
    keys += (keys.empty() ? "" : ", ") + std::string(name);
    if (key != name) continue;
    if (value < guaranteed.*field || value > kMost)
      return key + " is a whole number from " + std::to_string(guaranteed.*field) + " (what every WebGL 1 device has) to " + std::to_string(kMost);
    limits.*field = int(value);
    return "";
  }
  return "'" + key + "' is no WebGL limit phongcheck checks; those are " + keys;
}

struct WebglTarget {
  int webgl = 1;                        // 1: GLSL ES 1.00 only; 2: GLSL ES 1.00 or 3.00
  std::vector<std::string> extensions;  // as the page names them: "OES_standard_derivatives"
  WebglLimits limits;
  [[nodiscard]] bool enables(const std::string& extension) const {
    return std::find(extensions.begin(), extensions.end(), extension) != extensions.end();
  }
  // Every field, for the keys of remembered results (program_key, RememberingValidator).
  [[nodiscard]] std::string key() const {
    std::string out = "webgl " + std::to_string(webgl) + "; extensions";
    for (const auto& e : extensions) out += " " + e;  // names from kShaderExtensions: no spaces
    for (int limit : {limits.maxVaryingVectors, limits.maxVertexUniformVectors, limits.maxFragmentUniformVectors, limits.maxVertexAttribs})
      out += "; " + std::to_string(limit);
    return out;
  }
  friend bool operator==(const WebglTarget&, const WebglTarget&) = default;
};

// phongcheck's own rewrites of a program (a probe, the undefined-operation
// watch) add variables of their own: they are held to no device limit.
[[nodiscard]] inline WebglTarget withoutLimits(WebglTarget target) {
  constexpr int kAny = 1 << 20;
  target.limits = {kAny, kAny, kAny, kAny};
  return target;
}

}  // namespace phongcheck
