// Two renderers in one process (init's beside a check's, as in a bench or a
// test) share GL's one current context: each must draw in its own. The
// bundled step passes with the first renderer after a second one has been
// made, used and destroyed.
#include "harness/pipeline/check_step.h"
#include "harness/render/renderer.h"
#include "harness/source/read_source.h"
#include "harness/suite/suite.h"
#include "harness/validate/validator.h"

#include <gtest/gtest.h>

namespace {

using namespace phongcheck;

TEST(Renderers, EachDrawsInItsOwnContextWhenAnotherCameAndWent) {
  const auto loaded = loadSuite(PHONGCHECK_SHADERS_DIR "/ladder.toml");
  ASSERT_TRUE(loaded.errors.empty());
  const StepSpec& step = *loaded.suite.find("3-diffuse");
  const ShaderPair pair{readShaderFile(step.vertexShader).source, readShaderFile(step.fragmentShader).source};
  CheckOptions options;
  options.sharedBindings = step.bundledBindings;
  auto validator = makeGlslangValidator();
  auto first = makeRenderer({});
  ASSERT_TRUE(first.renderer) << first.error;
  EXPECT_EQ(checkStep(step, pair, options, *validator, *first.renderer).status, Status::Pass);
  {
    auto second = makeRenderer({});
    ASSERT_TRUE(second.renderer) << second.error;
    EXPECT_EQ(checkStep(step, pair, options, *validator, *second.renderer).status, Status::Pass);
  }  // the second context is destroyed: none is current now
  const StepResult again = checkStep(step, pair, options, *validator, *first.renderer);
  EXPECT_EQ(again.status, Status::Pass) << again.reason;
}

}  // namespace
