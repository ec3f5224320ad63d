// The glslang-backed Validator. GLSL ES 1.00 is judged under WebGL 1's rules:
// glslang enforces ES 1.00 Appendix A (loops with a constant bound, constant
// indexing) only when the resource limits switch the general forms off.
#include "harness/validate/character_set.h"
#include "harness/validate/glsl_text.h"
#include "harness/validate/glslang_complexity.h"
#include "harness/validate/glslang_facts.h"
#include "harness/validate/glslang_global_init.h"
#include "harness/validate/glslang_hidden_locals.h"
#include "harness/validate/glslang_unset_locals.h"
#include "harness/validate/glslang_loop_check.h"
#include "harness/validate/glslang_resource_limits.h"
#include "harness/validate/glslang_stage_io.h"
#include "harness/validate/info_log.h"
#include "harness/validate/validator.h"
#include "harness/validate/webgl_names.h"
#include "harness/validate/webgl_text.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <mutex>

namespace phongcheck {
namespace {

TBuiltInResource webglResources(int esVersion) {
  TBuiltInResource resources = *GetDefaultResources();
  if (esVersion == 100) {
    TLimits& limits = resources.limits;
    limits.nonInductiveForLoops = false;
    limits.whileLoops = false;
    limits.doWhileLoops = false;
    limits.generalUniformIndexing = false;
    limits.generalAttributeMatrixVectorIndexing = false;
    limits.generalVaryingIndexing = false;
    limits.generalSamplerIndexing = false;
    limits.generalVariableIndexing = false;
    limits.generalConstantMatrixVectorIndexing = false;
  }
  return resources;
}

// WebGL 1 compiles GLSL ES 1.00 only; WebGL 2 either, but one version for both stages.
std::vector<Diagnostic> checkVersions(const PreparedSource& vertex, const PreparedSource& fragment, const WebglTarget& target) {
  std::vector<Diagnostic> out;
  const auto versionLine = [](const PreparedSource& source) { return source.map(source.versionLine); };
  for (const PreparedSource* source : {&vertex, &fragment}) {
    if (source->esVersion == 100 || target.webgl == 2) continue;
    const SourceLine where = versionLine(*source);
    out.push_back({where.file, where.line, 1, Severity::Error,
                   "#version 300 es is GLSL ES 3.00, which a WebGL 1 page cannot compile; write GLSL ES 1.00 (no #version line, "
                   "attribute/varying, gl_FragColor), or, if the page makes a WebGL 2 context, say so: [webgl] version = 2 in "
                   "phongcheck.toml (`check --webgl 2`)",
                   "phongcheck"});
  }
  if (out.empty() && vertex.esVersion != fragment.esVersion) {
    const SourceLine where = versionLine(fragment.esVersion == 300 ? fragment : vertex);
    out.push_back({where.file, where.line, 1, Severity::Error,
                   "the vertex shader is GLSL ES " + std::string(vertex.esVersion == 300 ? "3.00" : "1.00") + " and the fragment shader " +
                       (fragment.esVersion == 300 ? "3.00" : "1.00") + "; a browser links only two of one version",
                   "phongcheck"});
  }
  return out;
}

EShLanguage language(Stage stage) { return stage == Stage::Vertex ? EShLangVertex : EShLangFragment; }

constexpr auto kMessages = static_cast<EShMessages>(EShMsgCascadingErrors);

struct ParsedStage {
  bool ok = false;
  bool invariantAll = false;  // #pragma STDGL invariant(all), which glslang does not apply to the outputs
};

ParsedStage parseStage(glslang::TShader& shader, const PreparedSource& source, const WebglTarget& target, std::vector<Diagnostic>& diagnostics) {
  // What the browser accepts (or only warns about) and glslang's ES 1.00 front end does not.
  GlslangText accepted = webglTextForGlslang(source, target);
  diagnostics.insert(diagnostics.end(), accepted.diagnostics.begin(), accepted.diagnostics.end());
  const char* text = accepted.text.c_str();
  const int length = int(accepted.text.size());
  // No name: locations come back through the line map, and __FILE__ is 0 as in the browser.
  shader.setStringsWithLengths(&text, &length, 1);
  // A global initialised from a uniform or another global: WebGL 1 allows it
  // for old content, with a warning (checkGlobalInitialisers); glslang only with this extension.
  if (source.esVersion == 100) shader.setPreamble("#extension GL_EXT_shader_non_constant_global_initializers : enable\n");
  const TBuiltInResource resources = webglResources(source.esVersion);
  const bool ok = shader.parse(&resources, 100, EEsProfile, false, false, kMessages);
  auto parsed = parseGlslangLog(shader.getInfoLog(), source);
  diagnostics.insert(diagnostics.end(), parsed.begin(), parsed.end());
  return {ok, accepted.invariantAll};
}

std::vector<ActiveVariable> reflectUniforms(const glslang::TProgram& program) {
  std::vector<ActiveVariable> out;
  for (int i = 0; i < program.getNumUniformVariables(); ++i) {
    const auto& u = program.getUniform(i);
    const GlslType type = glslTypeFromGlEnum(u.glDefineType);
    // With EShReflectionBasicArraySuffix an array reads "name[0]" with size N,
    // as GL reports it; expand it to the elements a binding can name.
    const std::string& name = u.name;
    const std::size_t bracket = name.size() >= 3 && name.compare(name.size() - 3, 3, "[0]") == 0 ? name.size() - 3 : std::string::npos;
    if (bracket != std::string::npos && u.size > 1) {
      for (int e = 0; e < u.size; ++e) out.push_back({name.substr(0, bracket) + "[" + std::to_string(e) + "]", type});
    } else {
      out.push_back({name, type});
    }
  }
  return out;
}

std::vector<ActiveVariable> reflectAttributes(const glslang::TProgram& program) {
  std::vector<ActiveVariable> out;
  for (int i = 0; i < program.getNumPipeInputs(); ++i) {
    const auto& a = program.getPipeInput(i);
    if (a.name.compare(0, 3, "gl_") == 0) continue;
    out.push_back({a.name, glslTypeFromGlEnum(a.glDefineType)});
  }
  return out;
}

class GlslangValidator final : public Validator {
 public:
  GlslangValidator() {
    static std::once_flag once;
    std::call_once(once, [] { glslang::InitializeProcess(); });
  }

  ValidationResult validate(const ShaderPair& pair) override {
    ValidationResult result;
    result.vertex = prepareForCompile(pair.vertex);
    result.fragment = prepareForCompile(pair.fragment);
    for (const PreparedSource* source : {&result.vertex, &result.fragment}) {
      auto outside = checkCharacterSet(*source);
      result.diagnostics.insert(result.diagnostics.end(), outside.begin(), outside.end());
    }
    if (!result.ok()) return result;  // glslang would only echo the stray bytes
    auto versions = checkVersions(result.vertex, result.fragment, pair.target);
    result.diagnostics.insert(result.diagnostics.end(), versions.begin(), versions.end());
    if (!result.ok()) return result;
    for (const PreparedSource* source : {&result.vertex, &result.fragment}) {
      if (source->esVersion != 100) continue;  // WebGL 1's rules
      auto names = checkWebglNames(*source, pair.target);
      result.diagnostics.insert(result.diagnostics.end(), names.begin(), names.end());
    }

    glslang::TShader vertex(language(Stage::Vertex));
    glslang::TShader fragment(language(Stage::Fragment));
    const ParsedStage vertexParsed = parseStage(vertex, result.vertex, pair.target, result.diagnostics);
    const ParsedStage fragmentParsed = parseStage(fragment, result.fragment, pair.target, result.diagnostics);
    if (!vertexParsed.ok || !fragmentParsed.ok) return result;

    // The cross-stage rules, checked by us with the user's lines and names.
    // glslang's linker catches some of them too, but says neither where nor
    // which variable; its words are kept only when ours find nothing.
    const auto vertexIo = glslang_detail::collectStageIo(*vertex.getIntermediate(), vertexParsed.invariantAll);
    const auto fragmentIo = glslang_detail::collectStageIo(*fragment.getIntermediate());
    result.writesColour = fragmentIo.writesColour;
    result.vertexFacts = glslang_detail::collectFacts(*vertex.getIntermediate(), result.vertex.text);
    result.fragmentFacts = glslang_detail::collectFacts(*fragment.getIntermediate(), result.fragment.text);
    auto interface = glslang_detail::checkInterface(vertexIo, fragmentIo, result.vertex, result.fragment);
    result.unwrittenVaryings = interface.unwrittenVaryings;
    const bool interfaceErrors = hasErrors(interface.diagnostics);
    result.diagnostics.insert(result.diagnostics.end(), interface.diagnostics.begin(), interface.diagnostics.end());
    for (auto [shader, source] : {std::pair{&vertex, &result.vertex}, std::pair{&fragment, &result.fragment}}) {
      const auto loops = glslang_detail::countLoopIterations(*shader->getIntermediate(), *source);
      if (loops.overBudget && result.undrawable.empty()) {
        result.diagnostics.push_back(*loops.overBudget);
        result.undrawable = "its loops run " + std::to_string(loops.iterations) + " iterations or more per " +
                            (shader == &vertex ? "vertex" : "pixel") + ", and Mesa's llvmpipe, which draws here, stops a shader after " +
                            std::to_string(glslang_detail::kLlvmpipeLoopIterations) +
                            ": phongcheck cannot draw it as a browser would, so it says neither pass nor fail";
      }
      auto pastTheEnd = glslang_detail::indicesPastTheEnd(*shader->getIntermediate(), *source);
      result.diagnostics.insert(result.diagnostics.end(), pastTheEnd.begin(), pastTheEnd.end());
      auto hidden = glslang_detail::hiddenLocalWarnings(shader == &vertex ? result.vertexFacts : result.fragmentFacts, *source);
      result.diagnostics.insert(result.diagnostics.end(), hidden.begin(), hidden.end());
      auto unset = glslang_detail::unsetReadWarnings(shader == &vertex ? result.vertexFacts : result.fragmentFacts, *source);
      result.diagnostics.insert(result.diagnostics.end(), unset.begin(), unset.end());
      auto complexity = glslang_detail::checkComplexity(*shader->getIntermediate(), *source);
      result.diagnostics.insert(result.diagnostics.end(), complexity.begin(), complexity.end());
      auto globals = glslang_detail::checkGlobalInitialisers(*shader->getIntermediate(), *source);
      result.diagnostics.insert(result.diagnostics.end(), globals.begin(), globals.end());
    }

    glslang_detail::forgetUnusedMismatchedUniforms(*vertex.getIntermediate(), vertexIo, fragmentIo);
    glslang_detail::forgetUnusedMismatchedUniforms(*fragment.getIntermediate(), fragmentIo, vertexIo);
    glslang::TProgram program;
    program.addShader(&vertex);
    program.addShader(&fragment);
    if (!program.link(kMessages)) {
      if (!interfaceErrors) {
        auto linkErrors = parseGlslangLog(program.getInfoLog(), result.fragment);
        result.diagnostics.insert(result.diagnostics.end(), linkErrors.begin(), linkErrors.end());
      }
      if (!hasErrors(result.diagnostics)) {
        result.diagnostics.push_back({pair.fragment.file, 0, 0, Severity::Error, "the shaders do not link", "glslang"});
      }
      return result;
    }
    program.buildReflection(EShReflectionBasicArraySuffix);
    result.interface.uniforms = reflectUniforms(program);
    result.interface.attributes = reflectAttributes(program);
    auto limits = glslang_detail::checkResourceLimits(result.interface.attributes, vertexIo, fragmentIo, result.vertex, result.fragment,
                                                      pair.target.limits);
    result.diagnostics.insert(result.diagnostics.end(), limits.diagnostics.begin(), limits.diagnostics.end());
    result.uses = limits.uses;
    return result;
  }
};

}  // namespace

std::unique_ptr<Validator> makeGlslangValidator() { return std::make_unique<GlslangValidator>(); }

void makeValidatorBuiltInsNow() {
  GlslangValidator validator;
  for (const std::string version : {"", "#version 300 es\n"}) {
    const bool es3 = !version.empty();
    ShaderPair pair;
    pair.vertex = {"built-ins.vert", version + "void main() { gl_Position = vec4(0.0); }\n", {}, nullptr};
    pair.fragment = {"built-ins.frag",
                     version + "precision mediump float;\n" + (es3 ? "out vec4 colour;\nvoid main() { colour = vec4(0.0); }\n"
                                                                  : "void main() { gl_FragColor = vec4(0.0); }\n"),
                     {},
                     nullptr};
    pair.target.webgl = es3 ? 2 : 1;
    (void)validator.validate(pair);
  }
}

}  // namespace phongcheck
