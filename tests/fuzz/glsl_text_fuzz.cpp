// What phongcheck reads of GLSL text itself: before glslang, the #version
// line, the line map, the character-set and WebGL name checks, the loop-step
// rewrite glslang sees; after it, the scans that
// find an operation's extent around the point glslang records (glsl_text.h),
// from every offset of any bytes.
#include "harness/source/shader_source.h"
#include "harness/validate/character_set.h"
#include "harness/validate/glsl_text.h"
#include "harness/validate/webgl_names.h"
#include "harness/validate/webgl_text.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  phongcheck::ShaderSource source;
  source.file = "f.frag";
  source.text.assign(reinterpret_cast<const char*>(data), size);
  const auto prepared = phongcheck::prepareForCompile(source);
  if (prepared.esVersion != 100 && prepared.esVersion != 300) std::abort();
  for (const auto& d : phongcheck::checkCharacterSet(prepared)) {
    if (d.line < 1 || d.column < 1) std::abort();  // every error is located
  }
  for (const auto& d : phongcheck::checkWebglNames(prepared, {})) {
    if (d.line < 1 || d.column < 1) std::abort();
  }
  // What glslang is given keeps every line; every warning is located.
  phongcheck::WebglTarget page;
  page.extensions = {"OES_standard_derivatives"};
  const auto forGlslang = phongcheck::webglTextForGlslang(prepared, page);
  if (std::count(forGlslang.text.begin(), forGlslang.text.end(), '\n') != std::count(prepared.text.begin(), prepared.text.end(), '\n')) std::abort();
  for (const auto& d : forGlslang.diagnostics)
    if (d.line < 1 || d.column < 1) std::abort();
  (void)prepared.map(-5), (void)prepared.map(1 << 30), (void)prepared.userLine(7);

  namespace text = phongcheck::glsl_text;
  const std::string code = text::codeOnly(source.text);
  if (code.size() != source.text.size()) std::abort();  // same offsets
  const std::string postfix = text::withPostfixLoopSteps(source.text);
  if (postfix.size() != source.text.size()) std::abort();  // what glslang sees keeps every offset
  // Every line stays: before any offset, the rewrite has no more newlines
  // than the original, and none fewer than two places on (a step's white
  // space moves two places earlier, ahead of the name).
  std::vector<std::size_t> linesBefore(source.text.size() + 1, 0);
  for (std::size_t i = 0; i < source.text.size(); ++i) linesBefore[i + 1] = linesBefore[i] + (source.text[i] == '\n');
  for (std::size_t i = 0, rewritten = 0; i <= postfix.size(); ++i) {
    if (rewritten < linesBefore[i] || rewritten > linesBefore[std::min(i + 2, source.text.size())]) std::abort();
    if (i < postfix.size()) rewritten += postfix[i] == '\n';
  }
  for (std::size_t i = 0; i < code.size(); ++i)
    if ((code[i] == '\n') != (source.text[i] == '\n')) std::abort();  // same lines
  const auto within = [&](std::size_t at, std::size_t from) { return at == phongcheck::kNoOffset || (at >= from && at <= code.size()); };
  // Each scan is linear: at most 256 starting offsets, spread over the input.
  const std::size_t stride = code.size() / 256 + 1;
  for (std::size_t at = 0; at < code.size(); at += stride) {
    const std::size_t close = text::matchingClose(code, at);
    if (close != phongcheck::kNoOffset && (close <= at || close >= code.size())) std::abort();
    const std::size_t open = text::matchingOpen(code, at);
    if (open != phongcheck::kNoOffset && open >= at) std::abort();
    if (!within(text::unaryExpressionEnd(code, at), at) || !within(text::expressionEnd(code, at), at)) std::abort();
    if (const auto call = text::enclosingCall(code, at, "pow"); call != phongcheck::kNoOffset && (call >= at || code[call] != '(')) std::abort();
    const auto id = text::identifierBefore(code, at);
    if (id.found() && id.end > at) std::abort();
  }
  (void)text::offsetAt(source.text, 3, 2), (void)text::offsetAt(source.text, 1 << 30, 1 << 30);
  return 0;
}
