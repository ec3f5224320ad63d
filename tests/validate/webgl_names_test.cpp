#include "harness/validate/webgl_names.h"

#include <gtest/gtest.h>

namespace {

using phongcheck::checkWebglNames;
using phongcheck::prepareForCompile;

// Three rules Chromium's WebGL 1 applies and glslang does not (issue 16).
TEST(WebglNames, ReservedPrefixesLongNamesAndFragDataPastZero) {
  const std::string longName(257, 'n');
  const auto d = checkWebglNames(prepareForCompile(
      {"a.frag", "precision mediump float;\n"
                 "uniform vec3 webgl_tint;\n"
                 "float _webgl_k = 1.0;\n"
                 "float " + longName + " = 2.0;\n"
                 "void main() { gl_FragData[1] = vec4(webgl_tint, 1.0); }\n"}), {});
  ASSERT_EQ(d.size(), 5u);
  EXPECT_EQ(phongcheck::formatDiagnostic(d[0]),
            "a.frag:2:14: error: 'webgl_tint': WebGL reserves identifiers that start with webgl_ or _webgl_; rename it");
  EXPECT_EQ(d[1].line, 3);
  EXPECT_NE(d[2].message.find("257 characters long; WebGL allows at most 256"), std::string::npos);
  EXPECT_EQ(d[3].line, 5);
  EXPECT_NE(d[3].message.find("gl_FragData[1]: WebGL 1 has only gl_FragData[0]"), std::string::npos);
  EXPECT_EQ(d[4].line, 5);  // webgl_tint used again
}

TEST(WebglNames, WhatWebglAcceptsSaysNothing) {
  const std::string name256(256, 'n');
  const auto d = checkWebglNames(prepareForCompile(
      {"b.frag", "precision mediump float;\n"
                 "// webgl_ in a comment, gl_FragData[3] too\n"
                 "#define MY_webgl_LIKE 1\n"
                 "float " + name256 + " = 1.0e5;\n"
                 "float mywebgl_x = 0x1F;\n"
                 "void main() { gl_FragData[0] = vec4(1.0); }\n"}), {});
  EXPECT_TRUE(d.empty()) << phongcheck::formatDiagnostic(d.front());
  // Where the page enables WEBGL_draw_buffers (the manifest says so), more outputs exist.
  const phongcheck::ShaderSource twoOutputs{"c.frag", "#extension GL_EXT_draw_buffers : require\nprecision mediump float;\nvoid main() { gl_FragData[1] = vec4(1.0); }\n"};
  phongcheck::WebglTarget drawBuffersPage;
  drawBuffersPage.extensions = {"WEBGL_draw_buffers"};
  const auto drawBuffers = checkWebglNames(prepareForCompile(twoOutputs), drawBuffersPage);
  EXPECT_TRUE(drawBuffers.empty()) << phongcheck::formatDiagnostic(drawBuffers.front());
  // The #extension line alone does not make it so: the page must enable it.
  const auto named = checkWebglNames(prepareForCompile(twoOutputs), {});
  ASSERT_EQ(named.size(), 1u);
  EXPECT_NE(named[0].message.find("[webgl] extensions = [\"WEBGL_draw_buffers\"]"), std::string::npos) << named[0].message;
}

}  // namespace
