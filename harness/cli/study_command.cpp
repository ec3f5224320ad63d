// `phongcheck study`: error against run time for Gouraud, Phong and
// Blinn-Phong over tessellation and image size; writes study.csv,
// study.json and study.svg (error against median warm draw, one curve per
// model, log scales where the data spans decades).
#include "harness/cli/command_support.h"
#include "harness/report/json_text.h"
#include "harness/report/output_file.h"
#include "harness/report/svg_chart.h"
#include "harness/study/study.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <thread>
#include <unistd.h>

namespace phongcheck {
namespace {

// What the run time depends on, pinned before any worker makes a context.
nlohmann::ordered_json pinConditions() {
  setenv("LP_NUM_THREADS", "1", 1);  // one rasteriser thread: draws do not compete with each other
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  const std::string cache = (std::filesystem::temp_directory_path() / ("phongcheck-study-cache-" + std::to_string(::getpid()))).string();
  setenv("MESA_SHADER_CACHE_DIR", cache.c_str(), 1);  // never a user's warm cache
  return {{"LP_NUM_THREADS", "1"}, {"MESA_SHADER_CACHE_DISABLE", "true"}, {"MESA_SHADER_CACHE_DIR", cache},
          {"GALLIVM_PERF", std::getenv("GALLIVM_PERF") ? std::getenv("GALLIVM_PERF") : "nopt"},
          {"cores", std::thread::hardware_concurrency()}, {"workers", 1}};
}

nlohmann::ordered_json pointJson(const StudyPoint& p) {
  return {{"model", p.model}, {"slices", p.slices}, {"stacks", p.stacks}, {"triangles", p.triangles}, {"image", p.size},
          {"compile_ms", p.compileMs}, {"first_draw_ms", p.firstDrawMs}, {"draw_ms_median", p.drawMsMedian},
          {"rmse", p.rmse}, {"max_error", p.maxError}, {"pixels", p.pixels}};
}

StudyPoint pointFrom(const nlohmann::json& j) {
  StudyPoint p;
  p.model = j.value("model", "");
  p.error = j.value("error", "");
  if (!p.error.empty()) return p;
  p.slices = j["slices"], p.stacks = j["stacks"], p.triangles = j["triangles"], p.size = j["image"];
  p.compileMs = j["compile_ms"], p.firstDrawMs = j["first_draw_ms"], p.drawMsMedian = j["draw_ms_median"];
  p.rmse = j["rmse"], p.maxError = j["max_error"], p.pixels = j["pixels"];
  return p;
}

std::string csvOf(const std::vector<StudyPoint>& points) {
  std::string csv = "model,slices,stacks,triangles,image_px,compile_ms,first_draw_ms,draw_ms_median,rmse,max_error,pixels\n";
  for (const auto& p : points) {
    csv += fmt::format("{},{},{},{},{},{:.4f},{:.4f},{:.4f},{:.6g},{:.6g},{}\n", p.model, p.slices, p.stacks, p.triangles, p.size,
                       p.compileMs, p.firstDrawMs, p.drawMsMedian, p.rmse, p.maxError, p.pixels);
  }
  return csv;
}

Chart chartOf(const std::vector<StudyModelSpec>& models, const std::vector<StudyPoint>& points, int size, const std::string& renderer) {
  Chart chart;
  chart.title = fmt::format("Error against run time, {}×{} px, one point per sphere tessellation", size, size);
  chart.subtitle = renderer + "; LP_NUM_THREADS=1, shader cache off";
  chart.xLabel = "median warm draw time (ms)";
  chart.yLabel = "RMSE against the exact sphere (canvas units, 0–1)";
  for (const auto& m : models) {
    ChartSeries s{m.name, m.colour, {}, {}};
    for (const auto& p : points) {
      if (p.model != m.name || p.size != size || !p.error.empty()) continue;
      s.points.emplace_back(p.drawMsMedian, p.rmse);
      s.labels.push_back(fmt::format("{}×{}", p.slices, p.stacks));
    }
    chart.series.push_back(std::move(s));
  }
  return chart;
}

}  // namespace

int runStudy(const StudyCommand& command) {
  const auto suite = loadSuiteOrReport(command.common.suiteFile);
  if (!suite) return int(ExitCode::BadUsage);
  // Which models, drawn as which steps, over which scene: the suite's [study] (the ladder's knowledge stays in the ladder).
  if (suite->studyModels.empty() || suite->studySceneStep.empty())
    return usageError(suite->file.string() + " has no [study] (scene_step and models); the study draws what it names");
  std::vector<StudyModel> models;
  for (const auto& m : suite->studyModels) {
    const StepSpec* step = suite->find(m.step);
    models.push_back({m.name, step, optionsFor(command.common, *step, {}, {}, {})});
  }
  StudySweep sweep = defaultSweep(suite->find(suite->studySceneStep)->scenes.front());
  if (command.quick) {
    sweep.tessellations = {{8, 4}, {16, 8}, {32, 16}, {64, 32}};
    sweep.imageSizes = {96};
    sweep.warmDraws = 3;
  }
  std::error_code ec;
  std::filesystem::create_directories(command.outDirectory, ec);
  if (ec) return usageError("cannot create " + command.outDirectory + ": " + ec.message());

  const nlohmann::ordered_json conditions = pinConditions();
  auto state = std::make_shared<WorkerState>();
  const WorkerJob job = [&, state](std::size_t i, const SendProvisional&) -> JobResult {
    if (!state->renderer) state->renderer = makeRenderer({});
    (void)i;
    if (!state->renderer->renderer) return {decidedStep("study", Status::Error, "no GL renderer: " + state->renderer->error), "", {}};
    if (!state->validator) state->validator = makeGlslangValidator();
    auto rows = nlohmann::ordered_json::array();
    for (const auto& p : measureSweep(models, sweep, *state->validator, *state->renderer->renderer))
      rows.push_back(p.error.empty() ? pointJson(p) : nlohmann::ordered_json{{"model", p.model}, {"error", p.error}});
    return {decidedStep("study", Status::Pass, ""), state->renderer->renderer->describe(), {{"points", rows}}};
  };
  PoolOptions pool = poolOptions(command.common, 1);  // one worker: timings never share the CPU with another draw
  pool.timeoutSeconds = std::max(command.common.timeoutSeconds, 600.0);
  const auto results = runJobs(1, job, [](std::size_t) { return std::string("study"); }, pool);

  std::vector<StudyPoint> points;
  std::string renderer;
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (results[i].step.status != Status::Pass) {
      std::cerr << "phongcheck: error: the study: " << statusName(results[i].step.status) << ": " << results[i].step.reason << "\n";
      return int(ExitCode::InternalError);
    }
    if (renderer.empty()) renderer = results[i].renderer;
    for (const auto& p : results[i].answer["points"]) points.push_back(pointFrom(p));
  }
  for (const auto& p : points) {
    if (p.error.empty()) continue;
    std::cerr << "phongcheck: error: " << p.model << ": " << p.error << "\n";
    return int(ExitCode::InternalError);
  }

  std::cout << "renderer: " << renderer << "; LP_NUM_THREADS=1, Mesa shader cache off, one worker\n";
  std::cout << fmt::format("{:<12} {:>9} {:>7} {:>6} {:>9} {:>11} {:>10} {:>10} {:>10}\n", "MODEL", "TESS", "TRIS", "IMAGE",
                           "COMPILE", "FIRST DRAW", "WARM DRAW", "RMSE", "MAX ERR");
  for (const auto& p : points) {
    std::cout << fmt::format("{:<12} {:>9} {:>7} {:>6} {:>6.2f} ms {:>8.2f} ms {:>7.3f} ms {:>10.6f} {:>10.6f}\n", p.model,
                             fmt::format("{}×{}", p.slices, p.stacks), p.triangles, p.size, p.compileMs, p.firstDrawMs,
                             p.drawMsMedian, p.rmse, p.maxError);
  }
  const int plotted = sweep.imageSizes.size() > 1 ? sweep.imageSizes[1] : sweep.imageSizes.front();
  nlohmann::ordered_json json{{"tool", "phongcheck"}, {"study", "error against run time"}, {"renderer", renderer},
                              {"conditions", conditions}, {"scene", sweep.scene.name + " of 4-phong-specular: " + sweep.scene.purpose},
                              {"warm_draws", sweep.warmDraws}, {"plotted_image", plotted}, {"points", nlohmann::ordered_json::array()}};
  for (const auto& p : points) json["points"].push_back(pointJson(p));
  const std::filesystem::path out(command.outDirectory);
  const std::pair<std::filesystem::path, std::string> files[] = {
      {out / "study.csv", csvOf(points)}, {out / "study.json", jsonText(json, 2)}, {out / "study.svg", chartSvg(chartOf(suite->studyModels, points, plotted, renderer))}};
  for (const auto& [file, contents] : files) {
    if (auto error = writeOutputFile(file.string(), contents); !error.empty()) {
      std::cerr << "phongcheck: error: " << error << "\n";
      return int(ExitCode::InternalError);
    }
    std::cout << "wrote " << file.string() << "\n";
  }
  std::filesystem::remove_all(conditions["MESA_SHADER_CACHE_DIR"].get<std::string>(), ec);
  return 0;
}

}  // namespace phongcheck
