// Shader text as the user wrote it, and as it is handed to a compiler: a
// `#version 100` line is inserted where the source has none (Mesa would read
// it as desktop GLSL 1.10), and a line map takes every compiler line back to
// the user's file and line, so diagnostics point where the user edits.
#pragma once

#include "harness/source/webgl_target.h"

#include <memory>
#include <string>
#include <vector>

namespace phongcheck {

enum class Stage { Vertex, Fragment };
[[nodiscard]] const char* stageName(Stage stage);

struct SourceLine {
  std::string file;
  int line = 0;          // in the user's file
  int columnOffset = 0;  // where this line's text starts in that file's line, minus one
};

struct ShaderSource {
  std::string file;  // as shown in diagnostics
  std::string text;
  // For text taken out of a .js or .html file: where each line of `text`
  // starts in that file, and that file's lines (for columns). Empty for a
  // plain shader file, whose line i is the user's line i. The file's lines
  // are shared by every shader taken out of it.
  std::vector<SourceLine> lineOrigins;
  std::shared_ptr<const std::vector<std::string>> fileLines;
};

// Text taken out of a .js or .html file a character at a time, recording
// where in that file each of its lines starts (ShaderSource::lineOrigins).
struct LineOriginWriter {
  std::string file;
  std::string& text;
  std::vector<SourceLine>& origins;
  bool atLineStart = true;
  void put(char c, int line, int column) {
    if (atLineStart) origins.push_back({file, line, column - 1});
    atLineStart = c == '\n';
    text += c;
  }
};

struct ShaderPair {
  ShaderSource vertex;
  ShaderSource fragment;
  WebglTarget target;  // what the page compiles them for
  [[nodiscard]] const ShaderSource& of(Stage s) const { return s == Stage::Vertex ? vertex : fragment; }
};

struct PreparedSource {
  std::string text;                 // what the compiler gets
  std::vector<SourceLine> origin;   // origin[compilerLine - 1]
  std::shared_ptr<const std::vector<std::string>> userLines;  // the user's file, line by line (for columns)
  int esVersion = 100;              // 100 or 300
  bool versionInserted = false;
  int versionLine = 1;              // the compiler line of the #version directive
  [[nodiscard]] SourceLine map(int compilerLine) const;
  [[nodiscard]] std::string userLine(int line) const;
};

[[nodiscard]] PreparedSource prepareForCompile(const ShaderSource& source);

// The GLSL ES version a text states (300 for `#version 300 es`; 100 for
// `#version 100` or none), read as prepareForCompile reads it, without preparing.
[[nodiscard]] int glslEsVersion(const std::string& text);

// The lines of the user's file that hold `source` (the HTML report shows
// them): a plain file's every line; for text taken out of a .js or .html
// file, that file's lines from the first that gives it text to the last.
struct UserText {
  int firstLine = 1;
  std::vector<std::string> lines;
};
[[nodiscard]] UserText userTextOf(const ShaderSource& source);

// A macro the page's JavaScript puts into the shader before compiling
// (`NUM_POINT_LIGHTS` replaced by a number): the manifest's `defines`.
struct Define {
  std::string name, value;
};

// `source` with one `#define NAME VALUE` line per define after its
// `#version` line (or first, where it has none). The inserted lines belong
// to the line they follow (or line 1), so every other line keeps its place.
[[nodiscard]] ShaderSource withDefines(const ShaderSource& source, const std::vector<Define>& defines);

}  // namespace phongcheck
