// The checker's own check: mutants of every bundled reference shader — the
// catalogue's real mistakes and generic ones (flipped signs, swapped
// operands, dropped terms, wrong swizzles, a wrong matrix) — each run
// through the whole pipeline (glslang, Mesa, llvmpipe, reference, compare).
// Every mutant must be detected (fail or invalid: an error or a timeout is
// not a detection); a mutant made to be a catalogue mistake must also be
// diagnosed as that mistake, by one of the findings the terminal shows, unless it is listed in
// kNotDiagnosed with the reason. Prints
//   mutants: N, detected: D, diagnosed: G
#include "harness/pipeline/check_step.h"
#include "harness/source/read_source.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <vector>

namespace {

using namespace phongcheck;

struct Mutant {
  const char* step;
  const char* stage;  // "vertex" or "fragment"
  const char* find;
  const char* replace;
  const char* wrongModel;  // the catalogue id it should be diagnosed as, or ""
  // Another finding that names the same mistake in other words, when the
  // step says it that way (a term fit is preferred to a wrong model on a tie).
  const char* namedAs = "";
};

// Catalogue mutants no finding names yet, and why: data, not silence.
struct NotDiagnosed {
  const char* step;
  const char* wrongModel;
  const char* why;
};
// None today: add {step, wrong model, why} when a mutant cannot be named.
const std::vector<NotDiagnosed> kNotDiagnosed{};

// At least three per step; each `find` must occur in the bundled file.
const Mutant kMutants[] = {
    {"1-normals", "vertex", "a_Normal.xyz + vec3(1.0, 1.0, 1.0)", "vec3(1.0, 1.0, 1.0) - a_Normal.xyz", ""},
    {"1-normals", "vertex", "a_Normal.xyz", "a_Normal.xzy", ""},
    {"1-normals", "vertex", "0.5 * (", "0.6 * (", ""},
    {"1-normals", "vertex", "0.5 * (a_Normal.xyz + vec3(1.0, 1.0, 1.0))", "abs(a_Normal.xyz)", "normals-as-absolute"},
    {"2-n-dot-l", "vertex", "normalize(u_NormalViewMatrix * a_Normal.xyz)", "normalize(mat3(u_ModelViewMatrix) * a_Normal.xyz)", "model-matrix-for-normals"},
    {"2-n-dot-l", "vertex", "u_LightPosEye - positionEye", "positionEye - u_LightPosEye", ""},
    {"2-n-dot-l", "vertex", "normalize(u_LightPosEye - positionEye)", "normalize(u_LightPosEye - normalize(positionEye))", "point-normalised"},
    {"3-diffuse", "vertex", "vec3(u_NormalMatrix * a_Normal)", "vec3(u_ModelMatrix * a_Normal)", "model-matrix-for-normals"},
    {"3-diffuse", "vertex", "u_Kd * u_Lamp0Diff * nDotL", "u_Kd * nDotL", ""},
    {"3-diffuse", "vertex", "normalize(u_Lamp0Pos - positionWorld)", "normalize(u_Lamp0Pos + positionWorld)", ""},
    {"3-ambient", "vertex", "float nDotL = max(dot(normal, lightDirection), 0.0);", "float nDotL = dot(normal, lightDirection);", "no-max-on-n-dot-l"},
    {"3-ambient", "vertex", "v_Color = vec4(ambient + diffuse, 1.0);", "v_Color = vec4(diffuse, 1.0);", ""},
    {"3-ambient", "vertex", "u_Lamp0Amb * u_Ka", "u_Lamp0Amb * u_Kd", ""},
    {"3-specular", "vertex", "reflect(-lightDirection, normal)", "reflect(lightDirection, normal)", "reflect-l-about-n"},
    {"3-specular", "vertex", "pow(rDotV, u_Kshiny)", "pow(rDotV, 20.0)", "shininess-fixed-20", "the specular exponent is 20"},
    {"3-specular", "vertex", "normalize(u_eyePosWorld - positionWorld)", "lightDirection", "light-as-viewer"},
    {"3-specular", "vertex", "ambient + diffuse + specular", "ambient + specular", ""},
    {"4-phong-diffuse", "fragment", "vec3 normal = normalize(v_Normal);", "vec3 normal = v_Normal;", "normal-not-renormalised"},
    {"4-phong-diffuse", "fragment", "u_Lamp0Diff * u_Kd * nDotL", "u_Lamp0Diff * u_Kd", ""},
    {"4-phong-diffuse", "fragment", "u_Lamp0Pos - v_Position", "u_Lamp0Pos - normalize(v_Position)", "point-normalised-in-world"},
    {"4-phong-specular", "fragment", "pow(rDotV, u_Kshiny)", "pow(rDotV, 20.0)", "shininess-fixed-20", "the specular exponent is 20"},
    {"4-phong-specular", "fragment", "reflect(-lightDirection, normal)", "reflect(lightDirection, normal)", "reflect-l-about-n"},
    {"4-phong-specular", "fragment", "vec3 normal = normalize(v_Normal);", "vec3 normal = v_Normal;", "normal-not-renormalised"},
    {"4-phong-specular", "fragment", "max(dot(reflected, eyeDirection), 0.0)", "max(dot(reflected, -eyeDirection), 0.0)", ""},
    {"4-blinn-phong", "fragment", "vec3 halfway = normalize(lightDirection + eyeDirection);", "vec3 halfway = lightDirection + eyeDirection;", "half-vector-not-unit"},
    {"4-blinn-phong", "fragment", "normalize(u_eyePosWorld - v_Position)", "lightDirection", "light-as-viewer"},
    {"4-blinn-phong", "fragment", "u_Lamp0Spec * u_Ks * pow(nDotH, u_Kshiny)", "u_Lamp0Spec * u_Ks * pow(nDotH, u_Kshiny) * nDotL", ""},
    {"5-emissive", "fragment", "u_Ke + ambient", "ambient", ""},
    {"5-emissive", "fragment", "u_Ke + ambient", "u_Ke * 2.0 + ambient", ""},
    {"5-emissive", "fragment", "vec3 eyeDirection = normalize(u_eyePosWorld - v_Position);", "vec3 eyeDirection = lightDirection;", "light-as-viewer"},
    {"5-att-inverse-distance", "fragment", "float distance = length(toLight);", "float distance = length(u_eyePosWorld - v_Position);", "attenuation-distance-to-eye"},
    {"5-att-inverse-distance", "fragment", "float distance = length(toLight);", "float distance = length(lightDirection);", "attenuation-of-unit-vector"},
    {"5-att-inverse-distance", "fragment", "vec3 ambient = u_Lamp0Amb * u_Ka;", "vec3 ambient = u_Lamp0Amb * u_Ka * attenuation;", "ambient-attenuated"},
    {"5-att-inverse-square", "fragment", "1.0 / (distance * distance)", "1.0 / distance", "attenuation-1-over-d-for-d-squared"},
    {"5-att-inverse-square", "fragment", "vec3 ambient = u_Lamp0Amb * u_Ka;", "vec3 ambient = u_Lamp0Amb * u_Ka * attenuation;", "ambient-attenuated"},
    {"5-att-inverse-square", "fragment", "float distance = length(toLight);", "float distance = length(u_eyePosWorld - v_Position);", "attenuation-distance-to-eye"},
    {"5-att-opengl", "fragment", "u_Lamp0Att.y * distance", "u_Lamp0Att.z * distance", ""},
    {"5-att-opengl", "fragment", "min(1.0, 1.0 / (", "(1.0 / (", "attenuation-without-min"},
    {"5-att-opengl", "fragment", "float distance = length(toLight);", "float distance = length(lightDirection);", "attenuation-of-unit-vector"},
    {"5-two-lights", "fragment", "  colour += lamp(u_Lamp1Pos, u_Lamp1Amb, u_Lamp1Diff, u_Lamp1Spec, normal, eyeDirection);\n", "", ""},
    {"5-two-lights", "fragment", "reflect(-lightDirection, normal)", "reflect(lightDirection, normal)", "reflect-l-about-n"},
    {"5-two-lights", "fragment", "lamp(u_Lamp1Pos, u_Lamp1Amb, u_Lamp1Diff, u_Lamp1Spec", "lamp(u_Lamp1Pos, u_Lamp1Amb, u_Lamp1Spec, u_Lamp1Diff", ""},
};

TEST(Mutation, EveryMutantIsDetected) {
  auto loaded = loadSuite(PHONGCHECK_SHADERS_DIR "/ladder.toml");
  ASSERT_TRUE(loaded.errors.empty());
  auto made = makeRenderer({});
  ASSERT_TRUE(made.renderer) << made.error;
  auto validator = makeGlslangValidator();
  int mutants = 0, detected = 0, catalogued = 0, diagnosed = 0;
  for (const auto& m : kMutants) {
    const StepSpec* step = loaded.suite.find(m.step);
    ASSERT_NE(step, nullptr) << m.step;
    ShaderPair pair{readShaderFile(step->vertexShader).source, readShaderFile(step->fragmentShader).source};
    std::string& text = std::string(m.stage) == "vertex" ? pair.vertex.text : pair.fragment.text;
    const auto at = text.find(m.find);
    ASSERT_NE(at, std::string::npos) << m.step << ": '" << m.find << "' not in the bundled " << m.stage << " shader";
    text.replace(at, std::string(m.find).size(), m.replace);
    CheckOptions options;
    options.sharedBindings = step->bundledBindings;
    const StepResult r = checkStep(*step, pair, options, *validator, *made.renderer);
    ++mutants;
    const bool killed = r.status == Status::Fail || r.status == Status::Invalid;
    detected += killed;
    EXPECT_TRUE(killed) << m.step << " survived: '" << m.find << "' → '" << m.replace << "'";
    if (*m.wrongModel) {
      ++catalogued;
      // Among the findings the terminal shows (the best three): a true symptom
      // proven by a render (an input that changes nothing) may come first.
      const auto shown = r.findings.begin() + std::ptrdiff_t(std::min<std::size_t>(3, r.findings.size()));
      const bool named = std::any_of(r.findings.begin(), shown, [&](const Finding& f) {
        return (f.kind == finding_kind::kWrongModel && f.subject == m.wrongModel) || (*m.namedAs && f.claim.find(m.namedAs) != std::string::npos);
      });
      diagnosed += named;
      const bool excepted = std::any_of(std::begin(kNotDiagnosed), std::end(kNotDiagnosed), [&](const NotDiagnosed& n) {
        return std::string(n.step) == m.step && std::string(n.wrongModel) == m.wrongModel;
      });
      EXPECT_TRUE(named || excepted) << m.step << ": not diagnosed as " << m.wrongModel << " (" << r.diagnosis << ")";
      EXPECT_FALSE(named && excepted) << m.step << " / " << m.wrongModel << " is diagnosed now: take it out of kNotDiagnosed";
      if (!named) std::cout << "  not diagnosed as " << m.wrongModel << ": " << m.step << " (" << r.diagnosis << ")\n";
    }
  }
  std::cout << "mutants: " << mutants << ", detected: " << detected << ", diagnosed: " << diagnosed << "\n";
  std::cout << "(" << catalogued << " of the mutants are catalogue mistakes; the others are generic)\n";
  EXPECT_GE(mutants, 30);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
