// `phongcheck init` on a project of nine programs: the three-program
// starter (VBObox0..2), the deep .glsl folders and the freely pairing ES 3.00
// files of tests/init/projects (p01, p02, p03) in one folder, as
// initProject does it in init's worker: discovery, each (program, setting,
// step) drawn, the manifest. The renderer is made once, as the worker makes
// it; the worker's own start (~0.1 s) is not included. Issue 12's budget:
// ≤ 10 s on 2 cores.
#include "harness/init/init_project.h"
#include "harness/render/renderer.h"
#include "harness/suite/suite.h"
#include "harness/validate/validator.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <unistd.h>

namespace {

using namespace phongcheck;
namespace fs = std::filesystem;

void InitNinePrograms(benchmark::State& state) {
  const auto suite = loadSuite(PHONGCHECK_SHADERS_DIR "/ladder.toml").suite;
  const fs::path project = fs::temp_directory_path() / ("phongcheck-init-bench-" + std::to_string(::getpid()));
  fs::remove_all(project);
  fs::create_directories(project);
  for (const char* name : {"p01-vbobox-starter", "p02-deep-glsl-folders", "p03-es300-free-pairing"})
    fs::copy(fs::path(PHONGCHECK_TESTS_DIR "/init/projects") / name, project / name, fs::copy_options::recursive);
  auto made = makeRenderer({});
  std::size_t programs = 0, steps = 0;
  for (auto _ : state) {
    auto validator = makeGlslangValidator();  // nothing remembered from the last round
    const auto init = initProject(project, project, suite, *validator, [&] { return made.renderer.get(); });
    programs = init.found.programs.size();
    steps = init.mapping.steps.size();
    benchmark::DoNotOptimize(init.manifest.data());
  }
  state.counters["programs"] = double(programs);
  state.counters["steps_mapped"] = double(steps);
  fs::remove_all(project);
}
BENCHMARK(InitNinePrograms)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
