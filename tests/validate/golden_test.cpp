// Golden diagnostics: each case in cases/ is a broken shader pair (a missing
// stage is the bundled step-1 one); its expected diagnostics, formatted as
// the user sees them, live in golden/NAME.txt. A wording change is a
// reviewed diff: run with PHONGCHECK_UPDATE_GOLDEN=1 to rewrite the files.
#include "harness/source/read_source.h"
#include "harness/validate/validator.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

namespace {

namespace fs = std::filesystem;

const fs::path kHere = PHONGCHECK_TESTS_DIR "/validate";
const fs::path kShaders = PHONGCHECK_SHADERS_DIR;

std::vector<std::string> caseNames() {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(kHere / "cases")) names.insert(entry.path().stem().string());
  return {names.begin(), names.end()};
}

phongcheck::ShaderSource stage(const std::string& name, const char* extension) {
  fs::path path = kHere / "cases" / (name + extension);
  if (!fs::exists(path)) path = kShaders / (std::string("1-normals") + extension);
  auto read = phongcheck::readShaderFile(path);
  read.source.file = path.filename().string();  // goldens must not hold this machine's paths
  return read.source;
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class GoldenDiagnostics : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenDiagnostics, MatchesTheGoldenFile) {
  const std::string name = GetParam();
  auto validator = phongcheck::makeGlslangValidator();
  const auto result = validator->validate({stage(name, ".vert"), stage(name, ".frag")});
  std::string actual;
  for (const auto& d : result.diagnostics) actual += phongcheck::formatDiagnostic(d) + "\n";
  ASSERT_FALSE(result.ok()) << "every case here is broken on purpose; " << name << " validated cleanly";

  const fs::path golden = kHere / "golden" / (name + ".txt");
  if (const char* update = std::getenv("PHONGCHECK_UPDATE_GOLDEN"); update && std::string(update) == "1") {
    std::ofstream(golden) << actual;
    GTEST_SKIP() << "rewrote " << golden;
  }
  ASSERT_TRUE(fs::exists(golden)) << "no golden file; run with PHONGCHECK_UPDATE_GOLDEN=1 and review it";
  EXPECT_EQ(actual, readFile(golden));
}

INSTANTIATE_TEST_SUITE_P(Cases, GoldenDiagnostics, ::testing::ValuesIn(caseNames()),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n) if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(Validation, BundledPairIsCleanAndReflectsItsInputs) {
  auto validator = phongcheck::makeGlslangValidator();
  const auto result = validator->validate({stage("none", ".vert"), stage("none", ".frag")});
  ASSERT_TRUE(result.ok());
  ASSERT_NE(result.interface.findAttribute("a_Normal"), nullptr);
  EXPECT_EQ(result.interface.findAttribute("a_Normal")->type, phongcheck::GlslType::Vec4);
  ASSERT_NE(result.interface.findUniform("u_MvpMatrix"), nullptr);
  EXPECT_EQ(result.interface.findUniform("u_MvpMatrix")->type, phongcheck::GlslType::Mat4);
  EXPECT_TRUE(result.vertex.versionInserted);
}

TEST(Validation, StructAndArrayUniformsReflectPerMember) {
  const phongcheck::ShaderSource vertex{"s.vert", R"(
struct LampT { vec3 pos; vec3 diff; };
uniform LampT u_LampSet[2];
uniform vec3 u_extra[2];
uniform mat4 u_MvpMatrix;
attribute vec4 a_Position;
varying vec3 v_Color;
void main() {
  gl_Position = u_MvpMatrix * a_Position;
  v_Color = u_LampSet[0].pos + u_LampSet[1].diff + u_extra[0] + u_extra[1];
}
)"};
  const phongcheck::ShaderSource fragment{"s.frag", "precision mediump float;\nvarying vec3 v_Color;\nvoid main() { gl_FragColor = vec4(v_Color, 1.0); }\n"};
  auto validator = phongcheck::makeGlslangValidator();
  const auto result = validator->validate({vertex, fragment});
  ASSERT_TRUE(result.ok());
  EXPECT_NE(result.interface.findUniform("u_LampSet[0].pos"), nullptr);
  EXPECT_NE(result.interface.findUniform("u_LampSet[1].diff"), nullptr);
  EXPECT_NE(result.interface.findUniform("u_extra[1]"), nullptr);
  EXPECT_EQ(result.interface.findUniform("u_extra[1]")->type, phongcheck::GlslType::Vec3);
}

}  // namespace
