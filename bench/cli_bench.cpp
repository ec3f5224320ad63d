// The `phongcheck` command as a student runs it, whole processes timed from
// start to exit (median of the repetitions): `check` of one step and `run`
// of the whole bundled ladder, with Mesa's shader cache warm (one run first,
// not timed). Issue 13's budgets on 2 cores: check ≤ 120 ms, ladder ≤ 0.2 s.
// And `watch`: a save of the fragment shader to the verdict line, p50 ≤ 100 ms.
// The *Served ones time the same commands sent to `phongcheck serve`.
#include "bench/run_quietly.h"

#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <optional>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

extern char** environ;

namespace {

using bench::runQuietly;

// `phongcheck serve` for the benchmarks named *Served: in a runtime folder
// of its own, so no server of the person running the bench answers.
class Server {
 public:
  Server() : folder_(std::filesystem::temp_directory_path() / ("phongcheck-bench-serve-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(folder_);
    std::filesystem::permissions(folder_, std::filesystem::perms::owner_all);
    setenv("XDG_RUNTIME_DIR", folder_.c_str(), 1);
    pid_ = fork();
    if (pid_ == 0) {
      const int null = open("/dev/null", O_WRONLY);
      dup2(null, 2);
      execl(PHONGCHECK_BINARY, PHONGCHECK_BINARY, "serve", "--idle", "600", static_cast<char*>(nullptr));
      _exit(127);
    }
    for (int i = 0; i < 200 && !listening(); ++i) ::usleep(10000);
  }
  ~Server() {
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
    unsetenv("XDG_RUNTIME_DIR");
    std::filesystem::remove_all(folder_);
  }
  [[nodiscard]] bool listening() const {
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(folder_ / "phongcheck", ec))
      if (e.path().extension() == ".sock") return true;
    return false;
  }

 private:
  std::filesystem::path folder_;
  pid_t pid_ = -1;
};

void timeCommand(benchmark::State& state, const std::vector<std::string>& args, bool served = false) {
  std::optional<Server> server;
  if (served) {
    unsetenv("PHONGCHECK_NO_SERVER");
    server.emplace();
    if (!server->listening()) return state.SkipWithError("the server did not start");
  } else {
    setenv("PHONGCHECK_NO_SERVER", "1", 1);  // whatever server the person running the bench has
  }
  if (runQuietly(args) != 0) state.SkipWithError("the command did not pass");  // also warms the shader cache
  for (auto _ : state) benchmark::DoNotOptimize(runQuietly(args));
  unsetenv("PHONGCHECK_NO_SERVER");
}

const std::vector<std::string> kCheckOneStep = {PHONGCHECK_BINARY, "check", "--step", "4-phong-specular",
                                                PHONGCHECK_SHADERS_DIR "/phong.vert", PHONGCHECK_SHADERS_DIR "/4-phong-specular.frag"};

void CliCheckOneStep(benchmark::State& state) { timeCommand(state, kCheckOneStep); }
BENCHMARK(CliCheckOneStep)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(9)->ReportAggregatesOnly(true)->UseRealTime();

void CliWholeLadder(benchmark::State& state) { timeCommand(state, {PHONGCHECK_BINARY, "run"}); }
BENCHMARK(CliWholeLadder)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(7)->ReportAggregatesOnly(true)->UseRealTime();

// The same two with `phongcheck serve` running: the renderer is loaded once.
void CliCheckOneStepServed(benchmark::State& state) { timeCommand(state, kCheckOneStep, true); }
BENCHMARK(CliCheckOneStepServed)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(9)->ReportAggregatesOnly(true)->UseRealTime();

void CliWholeLadderServed(benchmark::State& state) { timeCommand(state, {PHONGCHECK_BINARY, "run"}, true); }
BENCHMARK(CliWholeLadderServed)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(7)->ReportAggregatesOnly(true)->UseRealTime();

void CliVersion(benchmark::State& state) { timeCommand(state, {PHONGCHECK_BINARY, "--version"}); }
BENCHMARK(CliVersion)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(9)->ReportAggregatesOnly(true)->UseRealTime();

// `watch --step 4-phong-specular`: each round saves the fragment shader with
// one comment changed (a passing edit) and times until the verdict's summary
// line (p50_ms: the median); with failing:1 every other save fails (the
// light reflected the wrong way) and those saves alone are measured:
// p50_ms to the verdict, diagnosed_p50_ms to the diagnosis after it. The
// passing saves between them are waited for untimed.
void CliWatchSaveToVerdict(benchmark::State& state) {
  const bool failing = state.range(0) != 0;
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / ("phongcheck-watch-bench-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const std::filesystem::path frag = folder / "lit.frag";
  std::ifstream in(PHONGCHECK_SHADERS_DIR "/4-phong-specular.frag");
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string wrong = good;
  wrong.replace(wrong.find("reflect(-lightDirection"), 23, "reflect(lightDirection");
  std::ofstream(frag) << good;
  int out[2];
  if (pipe(out) != 0) return state.SkipWithError("no pipe");
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(out[1], 1);
    close(out[0]);
    execl(PHONGCHECK_BINARY, PHONGCHECK_BINARY, "watch", "--step", "4-phong-specular", PHONGCHECK_SHADERS_DIR "/phong.vert",
          frag.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(out[1]);
  std::string seen;
  // Reads until one more summary line ("pass: 1 step…", "fail: 1 step…") has
  // come; true for a first verdict whose diagnosis is still to come.
  const auto nextSummary = [&]() -> std::optional<bool> {
    char chunk[4096];
    for (;;) {
      const std::size_t line = seen.find(": 1 step: ");
      if (line != std::string::npos) {
        const std::size_t end = seen.find('\n', line);
        if (end != std::string::npos) {
          const bool diagnosing = seen.substr(line, end - line).find("(diagnosing") != std::string::npos;
          seen.erase(0, end + 1);
          return diagnosing;
        }
      }
      const ssize_t n = read(out[0], chunk, sizeof chunk);
      if (n <= 0) return std::nullopt;
      seen.append(chunk, std::size_t(n));
    }
  };
  if (!nextSummary()) state.SkipWithError("watch did not start");
  std::vector<double> verdicts, diagnoses;
  const auto since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
  };
  const auto save = [&](const std::string& text) -> std::optional<bool> {  // whether a diagnosis follows
    std::ofstream(frag) << text;
    return nextSummary();
  };
  int round = 0;
  for (auto _ : state) {
    // Every save changes the text, so each is a new program.
    const std::string tag = "// save " + std::to_string(round++) + "\n";
    const auto start = std::chrono::steady_clock::now();
    std::optional<bool> diagnosing = save((failing ? wrong : good) + tag);
    verdicts.push_back(since(start));
    state.PauseTiming();
    while (diagnosing && *diagnosing) diagnosing = nextSummary();
    if (failing) {
      diagnoses.push_back(since(start));
      if (diagnosing) diagnosing = save(good + tag);  // back to passing, so the next save fails anew
    }
    state.ResumeTiming();
    if (!diagnosing) {
      state.SkipWithError("watch stopped");
      break;
    }
  }
  const auto median = [](std::vector<double> v) { std::sort(v.begin(), v.end()); return v.empty() ? 0.0 : v[v.size() / 2]; };
  state.counters["p50_ms"] = median(verdicts);
  if (failing) state.counters["diagnosed_p50_ms"] = median(diagnoses);
  kill(pid, SIGINT);
  waitpid(pid, nullptr, 0);
  close(out[0]);
  std::filesystem::remove_all(folder);
}
BENCHMARK(CliWatchSaveToVerdict)->Arg(0)->Arg(1)->ArgName("failing")->Unit(benchmark::kMillisecond)->Iterations(20)->UseRealTime();

}  // namespace
