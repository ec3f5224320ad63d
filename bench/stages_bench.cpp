// The cost of each stage of checking one step (1-normals, scene "front",
// 256², 32×16 sphere): glslang validation, Mesa compile+link, the first draw
// of a new program (LLVM JIT), later draws, float read-back, the CPU
// reference, the comparison, a whole step, and the whole ladder with and
// without the undefined-operation watch. Run:
//   build/bench/phongcheck_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Mesa's disk shader cache is disabled here (MESA_SHADER_CACHE_DISABLE) so
// "first draw" is the cold JIT a new student's shader pays; set
// PHONGCHECK_BENCH_WARM_CACHE=1 to measure with the cache on.
#include "harness/bind/delivery.h"
#include "harness/compare/compare.h"
#include "harness/core/resident_memory.h"
#include "harness/pipeline/check_step.h"
#include "harness/render/renderer.h"
#include "harness/source/read_source.h"
#include "harness/suite/suite.h"
#include "harness/validate/validator.h"
#include "reference/reference_image.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>

namespace {

using namespace phongcheck;

struct Fixture {
  StepSpec step;
  SceneSpec scene;
  ShaderPair pair;
  std::unique_ptr<Validator> validator = makeGlslangValidator();
  std::unique_ptr<Renderer> renderer;
  ValidationResult validated;
  BindingPlan plan;
  reference::Mesh mesh;
  Delivery inputs;
  DrawRequest request;

  Fixture() {
    if (!std::getenv("PHONGCHECK_BENCH_WARM_CACHE")) setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
    keepLargeBlocksInTheHeap();  // as the CLI does
    auto suite = loadSuite(PHONGCHECK_SHADERS_DIR "/ladder.toml");
    step = *suite.suite.find("1-normals");
    scene = step.scenes.front();
    pair = {readShaderFile(step.vertexShader).source, readShaderFile(step.fragmentShader).source};
    renderer = makeRenderer({}).renderer;
    validated = validator->validate(pair);
    plan = planBindings(validated.interface, {{}, {}, step.required, pair.vertex.file, step.bundledBindings});
    mesh = reference::makeUvSphere(scene.slices, scene.stacks);
    inputs = deliver(plan, scene.scene, mesh);
    request = {scene.scene.width, scene.scene.height, {0.0f, 0.2f, 0.1f}, &inputs, &mesh.indices};
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// A program Mesa has not seen: a different constant defeats its caches.
std::string freshFragment(const std::string& text, long n) {
  return text + "\n// " + std::to_string(n) + "\nfloat unused_" + std::to_string(n) + "() { return " + std::to_string(n) + ".0; }\n";
}

void Validate(benchmark::State& state) {
  auto& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(f.validator->validate(f.pair));
}
BENCHMARK(Validate)->Unit(benchmark::kMillisecond);

void MesaCompileLink(benchmark::State& state) {
  auto& f = fixture();
  long n = 0;
  for (auto _ : state) {
    const auto r = f.renderer->compile(f.validated.vertex.text, freshFragment(f.validated.fragment.text, ++n));
    if (!r.ok) state.SkipWithError("compile failed");
  }
}
BENCHMARK(MesaCompileLink)->Unit(benchmark::kMillisecond);

void FirstDrawOfNewProgram(benchmark::State& state) {
  auto& f = fixture();
  long n = 1000;
  for (auto _ : state) {
    state.PauseTiming();
    (void)f.renderer->compile(f.validated.vertex.text, freshFragment(f.validated.fragment.text, ++n));
    state.ResumeTiming();
    benchmark::DoNotOptimize(f.renderer->draw(f.request));
  }
}
BENCHMARK(FirstDrawOfNewProgram)->Unit(benchmark::kMillisecond)->Iterations(20);

void LaterDrawAndReadback(benchmark::State& state) {
  auto& f = fixture();
  (void)f.renderer->compile(f.validated.vertex.text, f.validated.fragment.text);
  (void)f.renderer->draw(f.request);
  double draw = 0, readback = 0;
  for (auto _ : state) {
    const auto r = f.renderer->draw(f.request);
    draw += r.drawMs;
    readback += r.readbackMs;
  }
  state.counters["draw_ms"] = benchmark::Counter(draw / double(state.iterations()));
  state.counters["readback_ms"] = benchmark::Counter(readback / double(state.iterations()));
}
BENCHMARK(LaterDrawAndReadback)->Unit(benchmark::kMillisecond);

void Reference(benchmark::State& state) {
  auto& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(reference::renderReference(f.scene.scene, f.mesh, f.step.model, f.scene.edgeBandPixels));
}
BENCHMARK(Reference)->Unit(benchmark::kMillisecond);

void Compare(benchmark::State& state) {
  auto& f = fixture();
  (void)f.renderer->compile(f.validated.vertex.text, f.validated.fragment.text);
  const auto image = f.renderer->draw(f.request).image;
  const auto expected = reference::renderReference(f.scene.scene, f.mesh, f.step.model, f.scene.edgeBandPixels);
  for (auto _ : state) benchmark::DoNotOptimize(compareImages(image, expected, f.scene.compare));
}
BENCHMARK(Compare)->Unit(benchmark::kMillisecond);

// Leaving out unused terms: one per-pixel scene (4-phong-diffuse "front",
// 192², 12×6 sphere) referenced with the diffuse-only model its step asks
// for, and with the full model (Phong specular on) that a step-5 shader needs.
void ReferenceTerms(benchmark::State& state, reference::Specular specular) {
  static const auto suite = loadSuite(PHONGCHECK_SHADERS_DIR "/ladder.toml").suite;
  const SceneSpec& scene = suite.find("4-phong-diffuse")->scenes.front();
  reference::ShadingModel model = suite.find("4-phong-diffuse")->model;
  model.lighting.specular = specular;
  const auto mesh = reference::makeUvSphere(scene.slices, scene.stacks);
  for (auto _ : state) benchmark::DoNotOptimize(reference::renderReference(scene.scene, mesh, model, scene.edgeBandPixels));
}
BENCHMARK_CAPTURE(ReferenceTerms, diffuse_only, reference::Specular::None)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(ReferenceTerms, with_phong_specular, reference::Specular::Phong)->Unit(benchmark::kMillisecond);

// One whole step with its bundled pair (all scenes), with a program Mesa has
// not seen each time: what a student's `check` costs after start-up.
void WholeStep(benchmark::State& state, const std::string& id) {
  auto& f = fixture();
  static const auto suite = loadSuite(PHONGCHECK_SHADERS_DIR "/ladder.toml").suite;
  const StepSpec& step = *suite.find(id);
  ShaderPair pair{readShaderFile(step.vertexShader).source, readShaderFile(step.fragmentShader).source};
  CheckOptions options;
  options.sharedBindings = step.bundledBindings;
  long n = 5000;
  for (auto _ : state) {
    ShaderPair fresh = pair;
    fresh.fragment.text = freshFragment(pair.fragment.text, ++n);
    const auto r = checkStep(step, fresh, options, *f.validator, *f.renderer);
    if (r.status != Status::Pass) state.SkipWithError("step did not pass");
  }
}

// The whole bundled ladder, every step a program Mesa has not seen, with
// the undefined-operation watch on and off: its cost is the difference
// (the watch adds no program and no draw, only wrappers in the one drawn).
void WholeLadder(benchmark::State& state, bool watch) {
  auto& f = fixture();
  static const auto suite = loadSuite(PHONGCHECK_SHADERS_DIR "/ladder.toml").suite;
  long n = 9000 + (watch ? 0 : 500000);
  for (auto _ : state) {
    for (const auto& step : suite.steps) {
      ShaderPair pair{readShaderFile(step.vertexShader).source, readShaderFile(step.fragmentShader).source};
      pair.fragment.text = freshFragment(pair.fragment.text, ++n);
      CheckOptions options;
      options.sharedBindings = step.bundledBindings;
      options.watchUndefined = watch;
      if (checkStep(step, pair, options, *f.validator, *f.renderer).status != Status::Pass) state.SkipWithError("step did not pass");
    }
  }
}
BENCHMARK_CAPTURE(WholeLadder, watched, true)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(WholeLadder, unwatched, false)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

int main(int argc, char** argv) {
  for (const auto& step : loadSuite(PHONGCHECK_SHADERS_DIR "/ladder.toml").suite.steps) {
    benchmark::RegisterBenchmark(("WholeStep/" + step.id).c_str(), WholeStep, step.id)->Unit(benchmark::kMillisecond)->Iterations(5);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
