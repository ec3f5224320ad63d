// The step pipeline's sequencing and failure paths, with a fake renderer
// that can be told to fail (no GL here). A "correct GPU" fake draws the
// reference's own image, which tests the plumbing, not the renderer.
#include "harness/pipeline/check_step.h"

#include "harness/bind/delivery.h"
#include "reference/reference_image.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace {

using phongcheck::Status;

class FakeRenderer : public phongcheck::Renderer {
 public:
  enum class Mode { Correct, Black, CompileFails, DrawFails };
  explicit FakeRenderer(Mode mode) : mode_(mode) {}
  const phongcheck::StepSpec* step = nullptr;
  int draws = 0;

  std::string describe() const override { return "fake"; }
  phongcheck::CompileResult compile(const std::string&, const std::string&) override {
    phongcheck::CompileResult r;
    r.ok = mode_ != Mode::CompileFails;
    if (!r.ok) r.fragmentLog = "0:4(7): error: something only Mesa rejects\n";
    return r;
  }
  phongcheck::DrawResult draw(const phongcheck::DrawRequest& request) override {
    phongcheck::DrawResult r;
    r.firstDrawOfProgram = draws++ == 0;
    if (mode_ == Mode::DrawFails) {
      r.error = "context lost";
      return r;
    }
    r.image.width = request.width;
    r.image.height = request.height;
    r.image.rgba.assign(std::size_t(request.width) * request.height * 4, 0.0f);
    if (mode_ == Mode::Correct) {
      const auto& scene = step->scenes[std::size_t(draws - 1)];
      const auto ref = reference::renderReference(scene.scene, reference::makeUvSphere(scene.slices, scene.stacks),
                                                  step->model, scene.edgeBandPixels);
      for (std::size_t i = 0; i < ref.colour.size(); ++i) {
        for (int c = 0; c < 3; ++c) r.image.rgba[i * 4 + std::size_t(c)] = float(ref.colour[i][c]);
        r.image.rgba[i * 4 + 3] = 1.0f;
      }
    }
    return r;
  }

 private:
  Mode mode_;
};

phongcheck::StepSpec stepOne() {
  auto loaded = phongcheck::loadSuite(PHONGCHECK_SHADERS_DIR "/ladder.toml");
  EXPECT_TRUE(loaded.errors.empty());
  return *loaded.suite.find("1-normals");
}

phongcheck::ShaderPair bundledPair(const phongcheck::StepSpec& step) {
  auto read = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return phongcheck::ShaderSource{p.filename().string(), s.str()};
  };
  return {read(step.vertexShader), read(step.fragmentShader)};
}

phongcheck::StepResult runWith(FakeRenderer::Mode mode, int* draws = nullptr, const phongcheck::CheckOptions& options = {}) {
  const auto step = stepOne();
  FakeRenderer renderer(mode);
  renderer.step = &step;
  auto validator = phongcheck::makeGlslangValidator();
  auto result = phongcheck::checkStep(step, bundledPair(step), options, *validator, renderer);
  if (draws) *draws = renderer.draws;
  return result;
}

TEST(CheckStep, CorrectImagesPassEveryScene) {
  int draws = 0;
  const auto result = runWith(FakeRenderer::Mode::Correct, &draws);
  EXPECT_EQ(result.status, Status::Pass);
  EXPECT_EQ(draws, int(stepOne().scenes.size()));
  for (const auto& s : result.scenes) EXPECT_EQ(s.status, Status::Pass) << s.name;
}

TEST(CheckStep, BlackImageFailsWithWhereExpectedAndActual) {
  const auto result = runWith(FakeRenderer::Mode::Black);
  EXPECT_EQ(result.status, Status::Fail);
  ASSERT_FALSE(result.scenes.empty());
  EXPECT_NE(result.scenes[0].reason.find("worst at ("), std::string::npos) << result.scenes[0].reason;
  EXPECT_NE(result.scenes[0].reason.find("expected ("), std::string::npos);
  EXPECT_NE(result.scenes[0].reason.find("got (0.000, 0.000, 0.000)"), std::string::npos);
}

// Init's draws read only the verdict: the first failing scene is the
// step's, so the scenes after it are not drawn; a passing step draws all.
TEST(CheckStep, AVerdictOnlyCheckStopsAtTheFirstFailingScene) {
  phongcheck::CheckOptions verdictOnly;
  verdictOnly.diagnose = false;
  verdictOnly.verdictOnly = true;
  int draws = 0;
  const auto failing = runWith(FakeRenderer::Mode::Black, &draws, verdictOnly);
  EXPECT_EQ(failing.status, Status::Fail);
  EXPECT_EQ(draws, 1);
  EXPECT_EQ(failing.scenes.size(), 1u);
  ASSERT_GT(stepOne().scenes.size(), 1u);
  const auto passing = runWith(FakeRenderer::Mode::Correct, &draws, verdictOnly);
  EXPECT_EQ(passing.status, Status::Pass);
  EXPECT_EQ(draws, int(stepOne().scenes.size()));
}

TEST(CheckStep, MesaOnlyErrorIsInvalidAtTheUsersLine) {
  const auto result = runWith(FakeRenderer::Mode::CompileFails);
  EXPECT_EQ(result.status, Status::Invalid);
  ASSERT_EQ(result.diagnostics.size(), 1u);
  EXPECT_EQ(phongcheck::formatDiagnostic(result.diagnostics[0]),
            "1-normals.frag:3:7: error: something only Mesa rejects [mesa]");
  EXPECT_TRUE(result.scenes.empty());
}

TEST(CheckStep, RendererFailureIsTheHarnessesErrorNotTheStudents) {
  const auto result = runWith(FakeRenderer::Mode::DrawFails);
  EXPECT_EQ(result.status, Status::Error);
  EXPECT_NE(result.scenes[0].reason.find("context lost"), std::string::npos);
}

TEST(CheckStep, ValidationErrorStopsBeforeTheRenderer) {
  const auto step = stepOne();
  FakeRenderer renderer(FakeRenderer::Mode::Correct);
  renderer.step = &step;
  auto pair = bundledPair(step);
  pair.fragment.text = "void main() { gl_FragColor = vec4(1.0); oops }";
  auto validator = phongcheck::makeGlslangValidator();
  const auto result = phongcheck::checkStep(step, pair, {}, *validator, renderer);
  EXPECT_EQ(result.status, Status::Invalid);
  EXPECT_EQ(renderer.draws, 0);
  EXPECT_FALSE(result.diagnostics.empty());
}

TEST(StatusOrder, MostSevereWinsAndExitCodesFollow) {
  EXPECT_EQ(phongcheck::worse(Status::Fail, Status::Invalid), Status::Invalid);
  EXPECT_EQ(phongcheck::worse(Status::Pass, Status::Skipped), Status::Pass);
  EXPECT_EQ(phongcheck::exitCodeFor(Status::Skipped), phongcheck::ExitCode::AllPassed);
  EXPECT_EQ(phongcheck::exitCodeFor(Status::Timeout), phongcheck::ExitCode::SomeDidNotPass);
  EXPECT_EQ(phongcheck::exitCodeFor(Status::Error), phongcheck::ExitCode::InternalError);
}

}  // namespace
