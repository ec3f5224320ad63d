// What phongcheck reads of GLSL text itself, before glslang: the #version
// line, the line map and the character-set check, on any bytes.
#include "harness/source/shader_source.h"
#include "harness/validate/character_set.h"

#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  phongcheck::ShaderSource source;
  source.file = "f.frag";
  source.text.assign(reinterpret_cast<const char*>(data), size);
  const auto prepared = phongcheck::prepareForCompile(source);
  if (prepared.esVersion != 100 && prepared.esVersion != 300) std::abort();
  for (const auto& d : phongcheck::checkCharacterSet(prepared)) {
    if (d.line < 1 || d.column < 1) std::abort();  // every error is located
  }
  (void)prepared.map(-5), (void)prepared.map(1 << 30), (void)prepared.userLine(7);
  return 0;
}
