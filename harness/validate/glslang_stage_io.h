// Internal to the glslang module: what each stage declares, reads and writes
// among its varyings and uniforms, collected from glslang's AST. glslang
// checks none of this between stages; Mesa's and browsers' linkers do.
#pragma once

#include "harness/core/diagnostic.h"
#include "harness/source/shader_source.h"

#include <map>
#include <string>
#include <vector>

#include <glslang/Include/intermediate.h>

namespace glslang {
class TIntermediate;
}

namespace phongcheck::glslang_detail {

struct StageVariable {
  std::string type;       // "vec3", "mat4", "float[2]", "LampT"
  std::string precision;  // "highp", "mediump", "lowp" or ""
  bool read = false;
  bool written = false;
  bool invariant = false;
  // What GLSL ES 1.00 §A.7 packs: `rows` of `columns` components (a vec3: 1 of 3,
  // a mat4: 4 of 4, a float[5]: 5 of 1).
  int columns = 4, rows = 1;
  // The uniform vectors a browser counts for it: a row per float, vector and
  // array element, N per matN, a struct's fields summed; none for a sampler.
  int vectors = 1;
};

struct StageIo {
  std::map<std::string, StageVariable> varyings;  // outputs in a vertex shader, inputs in a fragment shader
  std::map<std::string, StageVariable> uniforms;
  bool writesColour = false;  // a fragment shader assigns gl_FragColor, gl_FragData or an `out` somewhere
};

// GLSL's spelling of a type ("vec3", "mat4", "float[2]", a struct's name)
// and of its precision ("highp", … or "").
[[nodiscard]] std::string typeName(const glslang::TType& type);
[[nodiscard]] std::string precisionName(const glslang::TType& type);
[[nodiscard]] bool isAssignment(glslang::TOperator op);
// The variable an l-value expression ends in: v, v.xy, v[i], s.member …
[[nodiscard]] const glslang::TIntermSymbol* baseSymbol(const TIntermNode* node);

// `invariantAll`: the stage has `#pragma STDGL invariant(all)`, so every output is invariant.
// An error at the line and column where `name` is declared (line 0 where it cannot be found).
[[nodiscard]] Diagnostic atDeclaration(const PreparedSource& source, const std::string& name, std::string message);
// The for loop of a sequence glslang made of it and its initialiser, or null.
[[nodiscard]] const glslang::TIntermLoop* forLoopIn(const glslang::TIntermAggregate& sequence);

[[nodiscard]] StageIo collectStageIo(const glslang::TIntermediate& intermediate, bool invariantAll = false);

// Cross-stage rules of GLSL ES 1.00 and WebGL: every varying the fragment
// shader reads is declared by the vertex shader with the same type and
// invariance; a uniform both declare has one type, and one precision where
// both use it (as Chromium links). A varying
// declared but never written links in WebGL (its value is undefined): a
// warning, and listed, so that the step can say why it cannot be judged.
struct InterfaceCheck {
  std::vector<Diagnostic> diagnostics;
  std::vector<std::string> unwrittenVaryings;
};
// A uniform `self` declares but never uses, which `other` declares with
// another precision: the browser links the pair (it compares only what both
// stages use), glslang's linker does not; it is taken out of `self`'s linker
// objects, which only the linker and reflection read.
void forgetUnusedMismatchedUniforms(glslang::TIntermediate& self, const StageIo& selfIo, const StageIo& otherIo);

[[nodiscard]] InterfaceCheck checkInterface(const StageIo& vertex, const StageIo& fragment, const PreparedSource& vertexSource,
                                            const PreparedSource& fragmentSource);

}  // namespace phongcheck::glslang_detail
