#include "harness/pipeline/step_result_json.h"

#include "harness/core/json_number.h"

namespace phongcheck {
namespace {

using ojson = nlohmann::ordered_json;
using nlohmann::json;

// Kept as it is: the report's dump writes a non-finite number as null, the
// worker's message as its string (harness/core/json_number.h).
ojson number(double v) { return ojson(v); }

ojson numbers(const std::vector<double>& v) {
  auto a = ojson::array();
  for (double x : v) a.push_back(number(x));
  return a;
}
std::vector<double> numbersFrom(const json& j) {
  std::vector<double> v;
  for (const auto& x : j) v.push_back(numberFrom(x));
  return v;
}

ojson rgb(const std::array<double, 3>& c) { return ojson::array({number(c[0]), number(c[1]), number(c[2])}); }
std::array<double, 3> rgbFrom(const json& j) { return {numberFrom(j[0]), numberFrom(j[1]), numberFrom(j[2])}; }

Severity severityFrom(const std::string& name) {
  if (name == "warning") return Severity::Warning;
  if (name == "note") return Severity::Note;
  return Severity::Error;
}

ojson pixelJson(const PixelDifference& p) {
  return {{"x", p.x}, {"y", p.y}, {"expected", rgb(p.expected)}, {"actual", rgb(p.actual)}, {"error", number(p.error)},
          {"allowed", number(p.allowed)}, {"excess", number(p.excess)}};
}
PixelDifference pixelFrom(const json& j) {
  return {j.at("x").get<int>(), j.at("y").get<int>(), rgbFrom(j.at("expected")), rgbFrom(j.at("actual")),
          j.contains("error") ? numberFrom(j.at("error")) : 0.0, j.contains("allowed") ? numberFrom(j.at("allowed")) : 0.0,
          j.contains("excess") ? numberFrom(j.at("excess")) : 0.0};
}

// Pixels with no defined answer, by cause, with the reason in words.
ojson undefinedJson(const Comparison& c) {
  auto a = ojson::array();
  for (int k = 1; k < reference::kUndefinedKinds; ++k) {
    const auto cause = reference::Undefined(k);
    if (const int n = c.undefinedByCause[std::size_t(k)]; n > 0)
      a.push_back({{"cause", reference::undefinedId(cause)}, {"reason", reference::undefinedReason(cause)}, {"pixels", n}});
  }
  return a;
}
void undefinedFrom(const json& a, Comparison& c) {
  for (const auto& u : a) {
    for (int k = 1; k < reference::kUndefinedKinds; ++k) {
      if (u.at("cause").get<std::string>() != reference::undefinedId(reference::Undefined(k))) continue;
      c.undefinedByCause[std::size_t(k)] = u.at("pixels").get<int>();
      c.undefinedPixels += c.undefinedByCause[std::size_t(k)];
    }
  }
}

ojson findingJson(const Finding& f) {
  ojson j{{"kind", f.kind}, {"claim", f.claim}, {"certainty", certaintyName(f.certainty)}, {"scene", f.scene}};
  if (!f.subject.empty()) j["subject"] = f.subject;
  if (!f.file.empty()) j["file"] = f.file;
  if (f.line > 0) j["line"] = f.line;
  j["pixels_explained"] = f.pixelsExplained;
  j["pixels_failing"] = f.pixelsFailing;
  if (!f.values.empty()) {
    ojson values = ojson::object();
    for (const auto& [name, v] : f.values) values[name] = numbers(v);
    j["values"] = std::move(values);
  }
  return j;
}

Finding findingFrom(const json& j) {
  Finding f{j.at("kind").get<std::string>(), j.at("claim").get<std::string>(), j.value("subject", std::string()),
            certaintyFrom(j.at("certainty").get<std::string>()),
            j.value("scene", std::string()), j.value("file", std::string()), j.value("line", 0),
            j.value("pixels_explained", 0), j.value("pixels_failing", 0), {}};
  if (j.contains("values"))
    for (const auto& [name, v] : j.at("values").items()) f.values.emplace_back(name, numbersFrom(v));
  return f;
}

ojson sceneJson(const SceneResult& s) {
  ojson j{{"name", s.name}, {"status", statusName(s.status)}};
  if (!s.reason.empty()) j["reason"] = s.reason;
  if (const auto& c = s.comparison) {
    j["max_error"] = number(c->maxError);
    j["rmse"] = number(c->rmse);
    j["tolerance"] = s.tolerance;
    j["tolerance_range"] = {number(c->minAllowed), number(c->maxAllowed)};
    j["stiff_pixels"] = c->stiffPixels;
    j["largest_share_of_spread"] = number(c->largestShareOfSpread);
    j["failing_pixels"] = c->failingPixels;
    j["compared_pixels"] = c->comparedPixels;
    j["edge_pixels"] = c->edgePixels;
    j["nan_pixels"] = c->nanPixels;
    j["inf_pixels"] = c->infPixels;
    j["out_of_range_pixels"] = c->outOfRangePixels;
    j["implausible_edge_pixels"] = c->implausibleEdgePixels;
    j["alpha_not_one_pixels"] = c->alphaNotOnePixels;
    if (c->undefinedPixels > 0) j["undefined"] = undefinedJson(*c);
    if (c->worst) j["worst"] = pixelJson(*c->worst);
    if (c->firstNan) j["first_nan"] = pixelJson(*c->firstNan);
  }
  if (!s.artifacts.empty()) j["artifacts"] = s.artifacts;
  if (!s.variant.empty()) j["variant"] = s.variant;
  if (!s.diagnosis.empty()) j["diagnosis"] = s.diagnosis;
  if (!s.nanSource.empty()) {
    j["nan_source"] = s.nanSource;
    j["nan_source_pixels"] = s.nanSourcePixels;
  }
  if (s.probes) {
    auto variables = ojson::array();
    for (const auto& v : s.probes->variables) {
      ojson pv{{"name", v.name}, {"file", v.file}, {"line", v.line}, {"value", numbers(v.value)}, {"equals", v.equals}};
      if (!v.sameAs.empty()) pv["same_as"] = v.sameAs;
      if (!v.closest.empty()) pv["nearest"] = {{"name", v.closest}, {"value", numbers(v.closestValue)}};
      if (v.lostToLine > 0) pv["lost_to_line"] = v.lostToLine;
      if (!v.reads.empty()) pv["reads"] = v.reads;
      if (!v.measures.empty()) pv["measures"] = v.measures;
      if (!v.mistakenAs.empty()) pv["mistaken_as"] = v.mistakenAs;
      if (v.suspectLine > 0)
        pv["suspect_varying"] = {{"name", v.suspectVarying}, {"file", v.suspectFile}, {"line", v.suspectLine}, {"value", numbers(v.suspectValue)},
                                 {"equals", v.suspectEquals.empty() ? ojson(nullptr) : ojson(v.suspectEquals)}};
      if (v.helperReturnLine > 0) pv["helper_return"] = {{"name", v.helperCalled}, {"line", v.helperReturnLine}};
      if (v.suspectLine > 0 && !v.suspectPerVertex.empty()) pv["suspect_varying"]["per_vertex"] = v.suspectPerVertex;
      variables.push_back(std::move(pv));
    }
    const auto* first = s.probes->firstDiverging();
    j["probes"] = {{"x", s.probes->x}, {"y", s.probes->y}, {"variables", variables},
                   {"first_diverging", first ? ojson(first->name) : ojson(nullptr)}, {"summary", s.probes->sentence()}};
  }
  j["timings_ms"] = {{"draw", s.drawMs}, {"readback", s.readbackMs}, {"reference", s.referenceMs}, {"compare", s.compareMs}};
  return j;
}

SceneResult sceneFrom(const json& j) {
  SceneResult s;
  s.name = j.at("name").get<std::string>();
  s.status = statusFrom(j.at("status").get<std::string>());
  s.reason = j.value("reason", std::string());
  if (j.contains("failing_pixels")) {
    Comparison c;
    c.maxError = numberFrom(j.at("max_error"));
    c.rmse = numberFrom(j.at("rmse"));
    c.failingPixels = j.at("failing_pixels").get<int>();
    c.comparedPixels = j.at("compared_pixels").get<int>();
    c.edgePixels = j.value("edge_pixels", 0);
    c.nanPixels = j.value("nan_pixels", 0);
    c.infPixels = j.value("inf_pixels", 0);
    c.outOfRangePixels = j.value("out_of_range_pixels", 0);
    c.implausibleEdgePixels = j.value("implausible_edge_pixels", 0);
    c.alphaNotOnePixels = j.value("alpha_not_one_pixels", 0);
    if (j.contains("tolerance_range")) {
      c.minAllowed = numberFrom(j.at("tolerance_range").at(0));
      c.maxAllowed = numberFrom(j.at("tolerance_range").at(1));
    }
    c.stiffPixels = j.value("stiff_pixels", 0);
    if (j.contains("largest_share_of_spread")) c.largestShareOfSpread = numberFrom(j.at("largest_share_of_spread"));
    if (j.contains("undefined")) undefinedFrom(j.at("undefined"), c);
    if (j.contains("worst")) c.worst = pixelFrom(j.at("worst"));
    if (j.contains("first_nan")) c.firstNan = pixelFrom(j.at("first_nan"));
    s.tolerance = j.value("tolerance", 0.0);
    s.comparison = std::move(c);
  }
  if (j.contains("artifacts")) s.artifacts = j.at("artifacts").get<std::vector<std::string>>();
  s.variant = j.value("variant", std::string());
  s.diagnosis = j.value("diagnosis", std::string());
  s.nanSource = j.value("nan_source", std::string());
  s.nanSourcePixels = j.value("nan_source_pixels", 0);
  if (j.contains("probes")) {
    const auto& p = j.at("probes");
    Divergence d{p.at("x").get<int>(), p.at("y").get<int>(), {}};
    for (const auto& v : p.at("variables")) {
      ProbedVariable pv{v.at("name"), v.at("file"), v.at("line"), numbersFrom(v.at("value")), v.at("equals"), v.value("same_as", ""), {}, {}};
      if (v.contains("nearest")) pv.closest = v["nearest"]["name"], pv.closestValue = numbersFrom(v["nearest"]["value"]);
      pv.lostToLine = v.value("lost_to_line", 0);
      if (v.contains("reads")) pv.reads = v.at("reads").get<std::vector<std::string>>();
      if (v.contains("measures")) pv.measures = v.at("measures").get<std::vector<std::string>>();
      if (v.contains("mistaken_as")) pv.mistakenAs = v.at("mistaken_as").get<std::string>();
      if (v.contains("helper_return")) pv.helperCalled = v["helper_return"].at("name"), pv.helperReturnLine = v["helper_return"].at("line");
      if (v.contains("suspect_varying")) {
        const auto& suspect = v.at("suspect_varying");
        pv.suspectVarying = suspect.at("name"), pv.suspectFile = suspect.at("file"), pv.suspectLine = suspect.at("line");
        pv.suspectValue = numbersFrom(suspect.at("value"));
        if (suspect.contains("equals") && suspect.at("equals").is_string()) pv.suspectEquals = suspect.at("equals").get<std::string>();
        pv.suspectPerVertex = suspect.value("per_vertex", "");
      }
      d.variables.push_back(std::move(pv));
    }
    s.probes = std::move(d);
  }
  const auto& t = j.at("timings_ms");
  s.drawMs = t.value("draw", 0.0);
  s.readbackMs = t.value("readback", 0.0);
  s.referenceMs = t.value("reference", 0.0);
  s.compareMs = t.value("compare", 0.0);
  return s;
}

}  // namespace

ojson stepToJson(const StepResult& step) {
  ojson j{{"id", step.id}, {"status", statusName(step.status)}};
  if (!step.reason.empty()) j["reason"] = step.reason;
  j["diagnostics"] = ojson::array();
  for (const auto& d : step.diagnostics) {
    j["diagnostics"].push_back({{"file", d.file}, {"line", d.line}, {"column", d.column},
                                {"severity", severityName(d.severity)}, {"message", d.message}, {"origin", d.origin}});
  }
  j["warnings"] = step.warnings;
  if (!step.vertexSource.empty()) j["sources"] = {{"vertex", step.vertexSource}, {"fragment", step.fragmentSource}};
  if (!step.checkedSources.empty()) {  // the worker's answer only: the JSON report leaves them out
    auto texts = ojson::array();
    for (const auto& c : step.checkedSources)
      texts.push_back({{"stage", c.stage}, {"file", c.file}, {"first_line", c.firstLine}, {"lines", c.lines}, {"cut", c.cut}});
    j["checked_sources"] = std::move(texts);
  }
  if (!step.inputsDeclared.empty()) j["inputs_declared"] = step.inputsDeclared;  // the worker's answer only, as above
  j["timings_ms"] = {{"validate", step.timings.validateMs}, {"compile", step.timings.compileMs},
                     {"first_draw", step.timings.firstDrawMs}};
  j["scenes"] = ojson::array();
  for (const auto& s : step.scenes) j["scenes"].push_back(sceneJson(s));
  if (!step.diagnosis.empty()) j["diagnosis"] = step.diagnosis;
  if (!step.findings.empty()) {
    j["findings"] = ojson::array();
    for (const auto& f : step.findings) j["findings"].push_back(findingJson(f));
  }
  int nanPixels = 0;  // over every scene, for a CI that wants one number
  for (const auto& s : step.scenes) nanPixels += s.comparison ? s.comparison->nanPixels : 0;
  j["nan_pixels"] = nanPixels;
  return j;
}

StepResult stepFromJson(const json& j) {
  StepResult step;
  step.id = j.at("id").get<std::string>();
  step.status = statusFrom(j.at("status").get<std::string>());
  step.reason = j.value("reason", std::string());
  for (const auto& d : j.at("diagnostics")) {
    step.diagnostics.push_back({d.at("file").get<std::string>(), d.at("line").get<int>(), d.at("column").get<int>(),
                                severityFrom(d.at("severity").get<std::string>()), d.at("message").get<std::string>(),
                                d.value("origin", std::string())});
  }
  step.warnings = j.at("warnings").get<std::vector<std::string>>();
  if (const auto s = j.find("sources"); s != j.end()) {
    step.vertexSource = s->value("vertex", std::string());
    step.fragmentSource = s->value("fragment", std::string());
  }
  if (const auto c = j.find("checked_sources"); c != j.end())
    for (const auto& text : *c)
      step.checkedSources.push_back({text.at("stage").get<std::string>(), text.at("file").get<std::string>(),
                                     text.at("first_line").get<int>(), text.at("lines").get<std::vector<std::string>>(),
                                     text.value("cut", false)});
  if (const auto d = j.find("inputs_declared"); d != j.end()) step.inputsDeclared = d->get<std::vector<std::string>>();
  const auto& t = j.at("timings_ms");
  step.timings = {t.value("validate", 0.0), t.value("compile", 0.0), t.value("first_draw", 0.0)};
  for (const auto& s : j.at("scenes")) step.scenes.push_back(sceneFrom(s));
  step.diagnosis = j.value("diagnosis", std::string());
  if (j.contains("findings"))
    for (const auto& f : j.at("findings")) step.findings.push_back(findingFrom(f));
  return step;
}

}  // namespace phongcheck
