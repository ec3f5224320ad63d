// `grade` on a class of 100 (issue 14's budgets, 2 cores): the bundled
// ladder's shaders in every submission with the student's number in a
// comment (so no two programs are alike), the highlight reflected the wrong
// way in every fifth. Each fresh grading has an empty Mesa shader cache: new
// submissions are new programs. Budgets: 100 fresh ≤ 30 s, the same 100
// again (all from OUT/.cache) ≤ 5 s, 100 identical ≤ 20 s.
#include "harness/suite/suite.h"

#include "bench/run_quietly.h"

#include <benchmark/benchmark.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

using bench::runQuietly;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A class of `count` under `root`; all alike (student 1's files) when `identical`.
void writeClass(const fs::path& root, int count, bool identical) {
  const auto suite = phongcheck::loadSuite(PHONGCHECK_SHADERS_DIR "/ladder.toml").suite;
  fs::remove_all(root);
  for (int i = 0; i < count; ++i) {
    const int student = identical ? 1 : i;
    const fs::path folder = root / ("student" + std::to_string(i));
    fs::create_directories(folder);
    std::ofstream manifest(folder / "phongcheck.toml");
    for (const auto& step : suite.steps) {
      const std::string vert = step.vertexShader.filename().string(), frag = step.id + "-" + step.fragmentShader.filename().string();
      std::ofstream(folder / vert) << slurp(step.vertexShader);
      std::string text = slurp(step.fragmentShader) + "\n// student " + std::to_string(student) + "\n";
      if (student % 5 == 0 && step.id == "4-phong-specular") text.replace(text.find("reflect(-lightDirection"), 23, "reflect(lightDirection");
      std::ofstream(folder / frag) << text;
      manifest << "[step.\"" << step.id << "\"]\nvertex = \"" << vert << "\"\nfragment = \"" << frag << "\"\n\n";
    }
  }
}

struct Scratch {
  fs::path root = fs::temp_directory_path() / ("phongcheck-grade-bench-" + std::to_string(::getpid()));
  ~Scratch() { fs::remove_all(root); }
};

int grade(const Scratch& s, const std::string& classFolder, const std::string& out, bool coldMesa) {
  if (coldMesa) {
    fs::remove_all(s.root / "mesa-cache");
    setenv("MESA_SHADER_CACHE_DIR", (s.root / "mesa-cache").c_str(), 1);
  }
  const int rc = runQuietly({PHONGCHECK_BINARY, "grade", (s.root / classFolder).string(), "--out", (s.root / out).string()});
  if (coldMesa) unsetenv("MESA_SHADER_CACHE_DIR");
  return rc;
}

void GradeClassOf100Fresh(benchmark::State& state) {
  Scratch s;
  writeClass(s.root / "class", 100, false);
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(s.root / "out");
    state.ResumeTiming();
    if (grade(s, "class", "out", true) != 0) state.SkipWithError("grade did not finish");
  }
}
BENCHMARK(GradeClassOf100Fresh)->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true)->UseRealTime();

void GradeClassOf100Cached(benchmark::State& state) {
  // Graded once, untimed, for all the repetitions (each one calls this again).
  static Scratch s;
  static const bool ready = (writeClass(s.root / "class", 100, false), grade(s, "class", "out", true) == 0);
  if (!ready) return state.SkipWithError("grade did not finish");
  for (auto _ : state)
    if (grade(s, "class", "out", false) != 0) state.SkipWithError("grade did not finish");
}
BENCHMARK(GradeClassOf100Cached)->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime();

void GradeClassOf100Identical(benchmark::State& state) {
  Scratch s;
  writeClass(s.root / "same", 100, true);
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(s.root / "out");
    state.ResumeTiming();
    if (grade(s, "same", "out", true) != 0) state.SkipWithError("grade did not finish");
  }
}
BENCHMARK(GradeClassOf100Identical)->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime();

}  // namespace
