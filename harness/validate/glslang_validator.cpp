// The glslang-backed Validator. GLSL ES 1.00 is judged under WebGL 1's rules:
// glslang enforces ES 1.00 Appendix A (loops with a constant bound, constant
// indexing) only when the resource limits switch the general forms off.
#include "harness/validate/character_set.h"
#include "harness/validate/glsl_text.h"
#include "harness/validate/glslang_facts.h"
#include "harness/validate/glslang_loop_check.h"
#include "harness/validate/glslang_stage_io.h"
#include "harness/validate/info_log.h"
#include "harness/validate/validator.h"
#include "harness/validate/webgl_names.h"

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

EShLanguage language(Stage stage) { return stage == Stage::Vertex ? EShLangVertex : EShLangFragment; }

constexpr auto kMessages = static_cast<EShMessages>(EShMsgCascadingErrors);

bool parseStage(glslang::TShader& shader, const PreparedSource& source, std::vector<Diagnostic>& diagnostics) {
  // What WebGL accepts and glslang's ES 1.00 check does not: `++i` as a loop's step.
  const std::string accepted = source.esVersion == 100 ? glsl_text::withPostfixLoopSteps(source.text) : source.text;
  const char* text = accepted.c_str();
  const int length = int(accepted.size());
  const char* name = "shader";  // locations come back through the line map, not this name
  shader.setStringsWithLengthsAndNames(&text, &length, &name, 1);
  const TBuiltInResource resources = webglResources(source.esVersion);
  const bool ok = shader.parse(&resources, 100, EEsProfile, false, false, kMessages);
  auto parsed = parseGlslangLog(shader.getInfoLog(), source);
  diagnostics.insert(diagnostics.end(), parsed.begin(), parsed.end());
  return ok;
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
    for (const PreparedSource* source : {&result.vertex, &result.fragment}) {
      if (source->esVersion != 100) continue;  // WebGL 1's rules
      auto names = checkWebglNames(*source);
      result.diagnostics.insert(result.diagnostics.end(), names.begin(), names.end());
    }

    glslang::TShader vertex(language(Stage::Vertex));
    glslang::TShader fragment(language(Stage::Fragment));
    const bool vertexOk = parseStage(vertex, result.vertex, result.diagnostics);
    const bool fragmentOk = parseStage(fragment, result.fragment, result.diagnostics);
    if (!vertexOk || !fragmentOk) return result;

    // The cross-stage rules, checked by us with the user's lines and names.
    // glslang's linker catches some of them too, but says neither where nor
    // which variable; its words are kept only when ours find nothing.
    const auto vertexIo = glslang_detail::collectStageIo(*vertex.getIntermediate());
    const auto fragmentIo = glslang_detail::collectStageIo(*fragment.getIntermediate());
    result.writesColour = fragmentIo.writesColour;
    result.vertexFacts = glslang_detail::collectFacts(*vertex.getIntermediate(), result.vertex.text);
    result.fragmentFacts = glslang_detail::collectFacts(*fragment.getIntermediate(), result.fragment.text);
    auto interface = glslang_detail::checkInterface(vertexIo, fragmentIo, result.vertex, result.fragment);
    result.unwrittenVaryings = interface.unwrittenVaryings;
    const bool interfaceErrors = hasErrors(interface.diagnostics);
    result.diagnostics.insert(result.diagnostics.end(), interface.diagnostics.begin(), interface.diagnostics.end());
    for (auto [shader, source] : {std::pair{&vertex, &result.vertex}, std::pair{&fragment, &result.fragment}}) {
      auto loops = glslang_detail::checkLoopBounds(*shader->getIntermediate(), *source);
      result.diagnostics.insert(result.diagnostics.end(), loops.begin(), loops.end());
    }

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
    return result;
  }
};

}  // namespace

std::unique_ptr<Validator> makeGlslangValidator() { return std::make_unique<GlslangValidator>(); }

}  // namespace phongcheck
