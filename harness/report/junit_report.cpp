#include "harness/report/junit_report.h"

#include "harness/core/clean_text.h"

#include <pugixml.hpp>

#include <sstream>

namespace phongcheck {
namespace {

// Every string goes in cleaned: pugixml writes a control character as a
// character reference (&#27;), which XML 1.0 does not allow either.
std::string details(const StepResult& step) {
  std::ostringstream out;
  if (!step.reason.empty()) out << step.reason << "\n";
  for (const auto& d : step.diagnostics) out << formatDiagnostic(d) << "\n";
  for (const auto& s : step.scenes) {
    if (s.status == Status::Pass) continue;
    out << "scene " << s.name << ": " << statusName(s.status) << (s.reason.empty() ? "" : ": " + s.reason) << "\n";
  }
  for (const auto& f : step.findings) out << findingLine(f) << "\n";  // as the terminal says it, all of them
  return cleanText(out.str());
}

double seconds(const StepResult& step) {
  double ms = step.timings.validateMs + step.timings.compileMs;
  for (const auto& s : step.scenes) ms += s.drawMs + s.readbackMs + s.referenceMs + s.compareMs;
  return ms / 1000.0;
}

}  // namespace

std::string toJunitXml(const RunResult& run, const std::string& suiteName) {
  int failures = 0, errors = 0, skipped = 0;
  double total = 0.0;
  for (const auto& step : run.steps) {
    total += seconds(step);
    if (step.status == Status::Error) ++errors;
    else if (step.status == Status::Skipped) ++skipped;
    else if (step.status != Status::Pass) ++failures;
  }
  pugi::xml_document doc;
  auto decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  auto suites = doc.append_child("testsuites");
  auto suite = suites.append_child("testsuite");
  suite.append_attribute("name") = cleanText(suiteName).c_str();
  suite.append_attribute("tests") = int(run.steps.size());
  suite.append_attribute("failures") = failures;
  suite.append_attribute("errors") = errors;
  suite.append_attribute("skipped") = skipped;
  suite.append_attribute("time") = total;
  for (const auto& step : run.steps) {
    auto test = suite.append_child("testcase");
    test.append_attribute("classname") = cleanText(suiteName).c_str();
    test.append_attribute("name") = cleanText(step.id).c_str();
    test.append_attribute("time") = seconds(step);
    const std::string text = details(step);
    const std::string headline = step.reason.empty() ? text.substr(0, text.find('\n')) : cleanText(step.reason);
    if (step.status == Status::Pass) continue;
    const char* element = step.status == Status::Error ? "error" : step.status == Status::Skipped ? "skipped" : "failure";
    auto node = test.append_child(element);
    node.append_attribute("message") = (std::string(statusName(step.status)) + ": " + headline).c_str();
    node.append_attribute("type") = std::string(statusName(step.status)).c_str();
    node.append_child(pugi::node_pcdata).set_value(text.c_str());
  }
  std::ostringstream out;
  doc.save(out, "  ");
  return out.str();
}

}  // namespace phongcheck
