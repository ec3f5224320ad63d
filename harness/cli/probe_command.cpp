// `phongcheck probe`: an expression's value at a pixel beside the reference's.
#include "harness/cli/command_support.h"
#include "harness/core/json_number.h"
#include "harness/images/artifacts.h"
#include "harness/probe/agreement.h"
#include "harness/probe/probe_run.h"
#include "harness/report/json_text.h"
#include "harness/report/output_file.h"
#include "harness/report/terminal_report.h"
#include "reference/intermediates.h"
#include "reference/mesh.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <cstdio>
#include <iostream>

namespace phongcheck {
namespace {

nlohmann::ordered_json numbers(const std::vector<double>& v) {
  auto a = nlohmann::ordered_json::array();
  for (double x : v) a.push_back(std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr));
  return a;
}

// What the probe's worker sends back: its outcome less the step. The
// values keep NaN and ±Inf apart on the way (core/json_number.h), so a
// probe tells a division by zero from a NaN.
struct ProbeAnswer {
  std::string stage, type, scene;
  int x = 0, y = 0;
  std::vector<double> value;
  std::array<int, 4> region{0, 0, 0, 0};  // x, y, width, height; width 0: one pixel
  int components = 1;
  std::vector<double> regionValues;  // `components` per pixel, row by row
};

std::vector<double> numbersIn(const nlohmann::json& j) {
  std::vector<double> v;
  for (const auto& x : j) v.push_back(numberFrom(x));
  return v;
}

void to_json(nlohmann::json& j, const ProbeAnswer& a) {
  j = {{"stage", a.stage}, {"type", a.type}, {"scene", a.scene}, {"x", a.x}, {"y", a.y}, {"value", a.value},
       {"region", a.region}, {"components", a.components}, {"region_values", a.regionValues}};
}

void from_json(const nlohmann::json& j, ProbeAnswer& a) {
  j.at("stage").get_to(a.stage);
  j.at("type").get_to(a.type);
  j.at("scene").get_to(a.scene);
  j.at("x").get_to(a.x);
  j.at("y").get_to(a.y);
  a.value = numbersIn(j.at("value"));
  j.at("region").get_to(a.region);
  j.at("components").get_to(a.components);
  a.regionValues = numbersIn(j.at("region_values"));
}

struct RegionSummary {
  std::string name, space;  // the reference quantity yours agrees with at the most covered pixels
  int agreeing = 0, covered = 0, nan = 0;
  std::vector<float> reference;  // that quantity at every pixel of the region
  double largestDifference = 0.0;
  int worstX = -1, worstY = -1;
};

// Which reference quantity the expression is, over a region: the one it
// agrees with (within 1e-3) at the most covered pixels.
RegionSummary summariseRegion(const std::vector<float>& values, int components, const std::array<int, 4>& region,
                              const std::vector<reference::PixelIntermediates>& ref) {
  RegionSummary best;
  const auto [x0, y0, w, h] = region;
  std::map<std::pair<std::string, std::string>, int> agreeing;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    bool nan = false;
    std::vector<double> yours;
    for (int c = 0; c < components; ++c) {
      yours.push_back(values[i * std::size_t(components) + std::size_t(c)]);
      nan = nan || !std::isfinite(yours.back());
    }
    best.nan += nan;
    if (!ref[i].covered) continue;
    ++best.covered;
    for (const auto& v : ref[i].values)
      if (agrees(yours, v.value)) ++agreeing[{v.name, v.space}];
  }
  for (const auto& [key, n] : agreeing)
    if (n > best.agreeing) best.agreeing = n, best.name = key.first, best.space = key.second;
  if (best.name.empty()) return best;
  best.reference.assign(values.size(), 0.0f);
  for (std::size_t i = 0; i < ref.size(); ++i) {
    for (const auto& v : ref[i].values) {
      if (v.name != best.name || v.space != best.space) continue;
      for (int c = 0; c < components; ++c) {
        const std::size_t k = i * std::size_t(components) + std::size_t(c);
        best.reference[k] = float(v.value[std::size_t(c)]);
        const double d = std::abs(double(values[k]) - v.value[std::size_t(c)]);
        if (d > best.largestDifference) best.largestDifference = d, best.worstX = x0 + int(i) % w, best.worstY = y0 + int(i) / w;
      }
    }
  }
  (void)h;
  return best;
}

// --region / --all: the summary on screen, the EXR value image and the heat map, and the JSON.
int reportRegion(const ProbeCommand& command, const StepSpec& step, const SceneSpec& scene, const ProbeAnswer& e) {
  const int components = e.components;
  std::array<int, 4> region{};
  region = e.region;
  std::vector<float> values;
  for (const double v : e.regionValues) values.push_back(float(v));
  const auto mesh = meshFor(scene);
  const auto ref = reference::intermediatesIn(scene.scene, mesh, step.model, region[0], region[1], region[2], region[3], scene.edgeBandPixels);
  if (!ref.empty() && !ref.front().error.empty()) return usageError("reference: " + ref.front().error);
  const RegionSummary summary = summariseRegion(values, components, region, ref);
  std::cout << fmt::format("probe {} ({}, {} shader), scene {}, region {}x{} at ({}, {}): {} covered pixels, {} NaN or Inf\n",
                           command.expression, e.type, e.stage, scene.name, region[2],
                           region[3], region[0], region[1], summary.covered, summary.nan);
  if (summary.name.empty()) {
    std::cout << "  matches none of the reference's quantities at any covered pixel\n";
  } else {
    const std::string label = summary.name + (summary.space.empty() ? "" : " (" + summary.space + ")");
    std::cout << fmt::format("  agrees with the reference's {} at {} of {} covered pixels; largest difference {:.5f} at ({}, {})\n", label,
                             summary.agreeing, summary.covered, summary.largestDifference, summary.worstX, summary.worstY);
  }
  const std::string directory = command.check.common.artifactsDirectory.empty() ? "." : command.check.common.artifactsDirectory;
  const std::string stem = (std::filesystem::path(directory) / ("probe-" + step.id + "-" + scene.name)).string();
  const auto written = writeProbeImages(stem, region[2], region[3], components, values, summary.reference, 1e-3);
  for (const auto& f : written.files) std::cout << "  wrote " << f << "\n";
  if (!written.error.empty()) std::cerr << "phongcheck: warning: images: " << written.error << "\n";
  if (!command.check.common.jsonFile.empty()) {
    auto pixels = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < ref.size(); ++i) {
      std::vector<double> yours, theirs;
      for (int c = 0; c < components; ++c) {
        yours.push_back(values[i * std::size_t(components) + std::size_t(c)]);
        if (!summary.reference.empty()) theirs.push_back(summary.reference[i * std::size_t(components) + std::size_t(c)]);
      }
      nlohmann::ordered_json px{{"x", region[0] + int(i) % region[2]}, {"y", region[1] + int(i) / region[2]}, {"covered", ref[i].covered},
                                {"value", numbers(yours)}};
      if (ref[i].covered && !theirs.empty()) px["reference"] = numbers(theirs);
      pixels.push_back(std::move(px));
    }
    nlohmann::ordered_json j{{"tool", "phongcheck"},
                             {"probe", {{"expression", command.expression}, {"type", e.type}, {"stage", e.stage}, {"scene", scene.name},
                                        {"region", {{"x", region[0]}, {"y", region[1]}, {"width", region[2]}, {"height", region[3]}}}}},
                             {"compared_with", {{"name", summary.name}, {"space", summary.space}, {"agreeing_pixels", summary.agreeing},
                                                {"covered_pixels", summary.covered}}},
                             {"images", written.files}, {"pixels", pixels}};
    if (auto error = writeOutputFile(command.check.common.jsonFile, jsonText(j, 1)); !error.empty()) {
      std::cerr << "phongcheck: error: " << error << "\n";
      return int(ExitCode::InternalError);
    }
  }
  return 0;
}

}  // namespace

int runProbe(const ProbeCommand& command) {
  const CheckCommand& c = command.check;
  PairCommand prepared = preparePairCommand(c);
  if (prepared.exitCode) return *prepared.exitCode;
  const StepSpec* step = prepared.step;
  const auto& assignments = prepared.assignments;
  const PairSource& sources = prepared.sources;
  ProbeRequest request;
  request.expression = command.expression;
  if (command.afterLine > 0) request.afterLine = command.afterLine;
  if (command.stage == "vertex") request.stage = Stage::Vertex;
  else if (command.stage == "fragment") request.stage = Stage::Fragment;
  else if (!command.stage.empty()) return usageError("--stage is vertex or fragment");
  request.scene = command.scene;
  request.all = command.all;
  if (!command.region.empty()) {
    std::array<int, 4> r{};
    if (std::sscanf(command.region.c_str(), "%d,%d,%d,%d", &r[0], &r[1], &r[2], &r[3]) != 4 || r[2] < 1 || r[3] < 1)
      return usageError("--region X,Y,W,H with W, H ≥ 1, like --region 80,80,16,16");
    request.region = r;
  }
  if (request.all && request.region) return usageError("--all and --region: choose one");
  if (!command.pixel.empty()) {
    int x = 0, y = 0;
    if (std::sscanf(command.pixel.c_str(), "%d,%d", &x, &y) != 2) return usageError("--pixel X,Y, like --pixel 96,80");
    request.pixel = std::pair{x, y};
  }
  const CheckOptions options = optionsFor(c.common, *step, assignments.bindings, {}, assignments.constants);

  auto state = std::make_shared<WorkerState>();
  const WorkerJob job = [&, state](std::size_t, const SendProvisional&) -> JobResult {
    if (!state->renderer) state->renderer = makeRenderer({});
    if (!state->renderer->renderer) return {decidedStep(step->id, Status::Error, "no GL renderer: " + state->renderer->error), "", {}};
    ShaderPair pair;
    if (auto unreadable = readPair(*step, sources, pair)) return {std::move(*unreadable), "", {}};
    if (!state->validator) state->validator = makeGlslangValidator();
    ProbeOutcome p = runProbe(*step, pair, options, request, *state->validator, *state->renderer->renderer);
    return {p.step, state->renderer->renderer->describe(),
            ProbeAnswer{p.stage, p.type, p.scene, p.x, p.y, p.value, p.region, p.components,
                        std::vector<double>(p.regionValues.begin(), p.regionValues.end())}};
  };
  JobResult result = runJobs(1, job, [&](std::size_t) { return step->id; }, poolOptions(c.common, 1)).front();
  if (result.step.status != Status::Pass) {
    RunResult run;
    run.steps.push_back(result.step);
    run.status = result.step.status;
    printTerminalReport(std::cout, run);
    return int(exitCodeFor(run.status));
  }
  const auto e = answerAs<ProbeAnswer>(result);
  const std::vector<double>& value = e.value;
  const int x = e.x, y = e.y;
  const SceneSpec* scene = &step->scenes.front();
  for (const auto& s : step->scenes)
    if (s.name == e.scene) scene = &s;
  if (e.region[2] > 0) return reportRegion(command, *step, *scene, e);
  const auto mesh = meshFor(*scene);
  const auto ref = reference::intermediatesAt(scene->scene, mesh, step->model, x, y, scene->edgeBandPixels);

  const std::string where = command.afterLine > 0 ? "after line " + std::to_string(command.afterLine) : "at the end of main()";
  std::cout << "probe " << command.expression << " (" << e.type << ", " << e.stage
            << " shader, " << where << "), scene " << scene->name << ", pixel (" << x << ", " << y << ")\n";
  std::cout << "  yours:     " << formatValues(value, 5) << "\n";
  if (!ref.covered) std::cout << "  the reference has no surface at this pixel (background); try --pixel\n";
  std::cout << "  reference at this pixel:\n";
  std::vector<std::string> matches;
  auto report = nlohmann::ordered_json::array();
  // The known wrong forms (normalize(L − V)) are listed apart: equal to one is no match.
  for (const bool wrongForms : {false, true}) {
    const auto& listed = wrongForms ? ref.wrongForms : ref.values;
    if (wrongForms && !listed.empty()) std::cout << "  known wrong forms at this pixel:\n";
    for (const auto& v : listed) {
      const bool match = agrees(value, v.value);
      const std::string label = v.name + (v.space.empty() ? "" : " (" + v.space + ")");
      if (match && !wrongForms) matches.push_back(label);
      std::cout << fmt::format("    {:<18} {}{}\n", label, formatValues(v.value, 5),
                               !match ? "" : wrongForms ? "   = yours: " + v.mistake : "   = yours");
      auto entry = nlohmann::ordered_json{{"name", v.name}, {"space", v.space}, {"value", numbers(v.value)}};
      if (wrongForms) entry["mistake"] = v.mistake;
      report.push_back(std::move(entry));
    }
  }
  std::cout << (matches.empty() ? "  matches none of the reference's quantities here\n" : "");
  if (!c.common.jsonFile.empty()) {
    nlohmann::ordered_json j{{"tool", "phongcheck"}, {"probe", {{"expression", command.expression}, {"type", e.type},
                             {"stage", e.stage}, {"scene", scene->name}, {"pixel", {{"x", x}, {"y", y}}}, {"value", numbers(value)}}},
                             {"reference", report}, {"matches", matches}};
    if (auto error = writeOutputFile(c.common.jsonFile, jsonText(j, 2)); !error.empty()) {
      std::cerr << "phongcheck: error: " << error << "\n";
      return int(ExitCode::InternalError);
    }
  }
  return 0;
}

}  // namespace phongcheck
