#include "harness/report/class_report.h"

#include "harness/core/clean_text.h"
#include "harness/core/version.h"
#include "harness/report/html_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

namespace phongcheck {
namespace {

std::string pointsText(double p) { return fmt::format("{:g}", p); }

std::string percent(std::size_t part, std::size_t whole) {
  return whole == 0 ? "-" : fmt::format("{:.0f} %", 100.0 * double(part) / double(whole));
}

// A CSV field: quoted when it holds a separator, a quote or a line break,
// and a leading = + - @ made inert, so no spreadsheet runs it as a formula.
std::string csvField(const std::string& raw) {
  std::string text = cleanText(raw);
  if (!text.empty() && std::string_view("=+-@\t\r").find(text.front()) != std::string_view::npos) text.insert(0, "'");
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// Bytes of a folder name as a relative URL path segment.
std::string urlSegment(const std::string& name) {
  std::string out;
  for (unsigned char c : name) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~') out += char(c);
    else out += fmt::format("%{:02X}", c);
  }
  return out;
}

std::string causeOf(const GradedStep& s, std::string& key) {
  if (!s.findings.empty()) {
    key = "finding\x1f" + s.findings.front().kind + "\x1f" + s.findings.front().subject;
    return s.findings.front().claim;
  }
  const std::string text = std::string(statusName(s.status)) + (s.reason.empty() ? ", no finding named a cause" : ": " + s.reason);
  key = "status\x1f" + text;
  return text;
}

}  // namespace

std::string submissionFolder(const std::string& name) { return "submissions/" + name; }

std::vector<ClassStepSummary> summariseClass(const ClassGrade& grade) {
  std::vector<ClassStepSummary> out;
  for (std::size_t k = 0; k < grade.stepIds.size(); ++k) {
    ClassStepSummary summary{grade.stepIds[k], 0, 0, {}};
    std::map<std::string, std::size_t> byKey;
    for (std::size_t i = 0; i < grade.submissions.size(); ++i) {
      const auto& steps = grade.submissions[i].steps;
      const auto it = std::find_if(steps.begin(), steps.end(), [&](const GradedStep& s) { return s.id == summary.id; });
      if (it == steps.end()) continue;
      if (passed(it->status)) {
        ++summary.passed;
        continue;
      }
      ++summary.notPassed;
      std::string key;
      std::string text = causeOf(*it, key);
      const auto [at, added] = byKey.try_emplace(key, summary.causes.size());
      if (added) summary.causes.push_back({std::move(text), 0, 0, {}});
      ClassCause& cause = summary.causes[at->second];
      ++cause.count;
      if (!it->findings.empty() && it->findings.front().certainty == Certainty::Proven) ++cause.proven;
      cause.submissions.push_back(i);
    }
    std::stable_sort(summary.causes.begin(), summary.causes.end(), [](const ClassCause& a, const ClassCause& b) { return a.count > b.count; });
    out.push_back(std::move(summary));
  }
  return out;
}

std::string classCsv(const ClassGrade& grade) {
  std::string out = "submission,manifest";
  for (const auto& id : grade.stepIds) out += "," + csvField(id) + "," + csvField(id + " points");
  out += ",total,out of\n";
  for (const auto& sub : grade.submissions) {
    out += csvField(sub.name) + "," + manifestOriginName(sub.manifest);
    for (const auto& id : grade.stepIds) {
      const auto it = std::find_if(sub.steps.begin(), sub.steps.end(), [&](const GradedStep& s) { return s.id == id; });
      out += it == sub.steps.end() ? ",," : "," + std::string(statusName(it->status)) + "," + pointsText(it->points);
    }
    out += "," + pointsText(sub.total()) + "," + pointsText(sub.outOf()) + "\n";
  }
  return out;
}

nlohmann::ordered_json classJson(const ClassGrade& grade) {
  using json = nlohmann::ordered_json;
  json submissions = json::array();
  for (const auto& sub : grade.submissions) {
    json steps = json::array();
    for (const auto& s : sub.steps) {
      json findings = json::array();
      for (const auto& f : s.findings)
        findings.push_back({{"kind", f.kind}, {"subject", f.subject}, {"claim", f.claim}, {"certainty", certaintyName(f.certainty)},
                            {"scene", f.scene}, {"file", f.file}, {"line", f.line}});
      steps.push_back({{"id", s.id}, {"status", statusName(s.status)}, {"reason", s.reason}, {"points", s.points}, {"out_of", s.outOf},
                       {"findings", findings}});
    }
    submissions.push_back({{"name", sub.name}, {"manifest", manifestOriginName(sub.manifest)}, {"note", sub.note},
                           {"report", submissionFolder(sub.name) + "/report.json"}, {"total", sub.total()}, {"out_of", sub.outOf()},
                           {"steps", steps}});
  }
  return {{"tool", "phongcheck"}, {"version", kVersion}, {"steps", grade.stepIds}, {"submissions", submissions}};
}

ClassGrade classFromJson(const nlohmann::json& j) {
  ClassGrade grade;
  grade.stepIds = j.at("steps").get<std::vector<std::string>>();
  for (const auto& sub : j.at("submissions")) {
    GradedSubmission g{sub.at("name").get<std::string>(), manifestOriginFrom(sub.at("manifest").get<std::string>()),
                       sub.at("note").get<std::string>(), {}};
    for (const auto& s : sub.at("steps")) {
      GradedStep step{s.at("id").get<std::string>(), statusFrom(s.at("status").get<std::string>()), s.at("reason").get<std::string>(), {},
                      s.at("points").get<double>(), s.at("out_of").get<double>()};
      for (const auto& f : s.at("findings"))
        step.findings.push_back({f.at("kind").get<std::string>(), f.at("claim").get<std::string>(), f.at("subject").get<std::string>(),
                                 certaintyFrom(f.at("certainty").get<std::string>()), f.at("scene").get<std::string>(),
                                 f.at("file").get<std::string>(), f.at("line").get<int>(), 0, 0, {}});
      g.steps.push_back(std::move(step));
    }
    grade.submissions.push_back(std::move(g));
  }
  return grade;
}

std::string classHtml(const ClassGrade& grade) {
  const auto summaries = summariseClass(grade);
  std::string out = htmlPageStart("phongcheck grade: the class");
  double total = 0.0, outOf = 0.0;
  for (const auto& sub : grade.submissions) total += sub.total(), outOf += sub.outOf();
  const std::size_t n = grade.submissions.size();
  out += "<h1>phongcheck grade: the class</h1>\n";
  out += fmt::format("<p class=\"meta\">{} submission{} · mean {} of {} points · phongcheck {}</p>\n", n, n == 1 ? "" : "s",
                     n ? fmt::format("{:.2f}", total / double(n)) : "-", n ? pointsText(outOf / double(n)) : "-", htmlEscaped(kVersion));
  auto reportLink = [&](std::size_t i, const std::string& anchor) {
    return urlSegment("submissions") + "/" + urlSegment(grade.submissions[i].name) + "/report.html" + anchor;
  };
  out += "<h2>Per step</h2>\n<table class=\"index\"><tr><th>step</th><th>passed</th><th>did not pass</th><th>most frequent causes</th></tr>\n";
  constexpr std::size_t kCausesShown = 5, kLinksShown = 8;
  for (std::size_t k = 0; k < summaries.size(); ++k) {
    const auto& s = summaries[k];
    const std::size_t graded = s.passed + s.notPassed;
    out += "<tr><td><code>" + htmlEscaped(s.id) + "</code></td><td>" + percent(s.passed, graded) + "</td><td>" +
           fmt::format("{} ({} of {})", percent(s.notPassed, graded), s.notPassed, graded) + "</td><td>";
    if (!s.causes.empty()) out += "<ul>";
    for (std::size_t c = 0; c < s.causes.size() && c < kCausesShown; ++c) {
      const auto& cause = s.causes[c];
      out += fmt::format("<li>{} of {}{}: {} —", cause.count, s.notPassed, cause.proven ? fmt::format(" ({} proven)", cause.proven) : "",
                         htmlEscaped(cause.text));
      for (std::size_t l = 0; l < cause.submissions.size() && l < kLinksShown; ++l) {
        const std::size_t i = cause.submissions[l];
        out += " <a href=\"" + htmlEscaped(reportLink(i, "#step-" + std::to_string(k))) + "\">" + htmlEscaped(grade.submissions[i].name) + "</a>";
      }
      if (cause.submissions.size() > kLinksShown) out += fmt::format(" and {} more", cause.submissions.size() - kLinksShown);
      out += "</li>";
    }
    if (s.causes.size() > kCausesShown) out += fmt::format("<li>{} other causes</li>", s.causes.size() - kCausesShown);
    if (!s.causes.empty()) out += "</ul>";
    out += "</td></tr>\n";
  }
  out += "</table>\n<h2>Per submission</h2>\n<table class=\"grid\"><tr><th>submission</th><th>manifest</th>";
  for (const auto& id : grade.stepIds) out += "<th><code>" + htmlEscaped(id) + "</code></th>";
  out += "<th>points</th></tr>\n";
  for (std::size_t i = 0; i < n; ++i) {
    const auto& sub = grade.submissions[i];
    out += "<tr><td><a href=\"" + htmlEscaped(reportLink(i, "")) + "\">" + htmlEscaped(sub.name) + "</a></td><td" +
           (sub.note.empty() ? "" : " title=\"" + htmlEscaped(sub.note) + "\"") + ">" + manifestOriginName(sub.manifest) + "</td>";
    for (std::size_t k = 0; k < grade.stepIds.size(); ++k) {
      const auto it = std::find_if(sub.steps.begin(), sub.steps.end(), [&](const GradedStep& s) { return s.id == grade.stepIds[k]; });
      if (it == sub.steps.end()) {
        out += "<td>-</td>";
        continue;
      }
      const std::string why = it->findings.empty() ? it->reason : it->findings.front().claim;
      out += "<td" + (why.empty() ? std::string() : " title=\"" + htmlEscaped(why) + "\"") + "><a href=\"" +
             htmlEscaped(reportLink(i, "#step-" + std::to_string(std::distance(sub.steps.begin(), it)))) + "\">" +
             htmlStatusBadge(it->status) + "</a> " + pointsText(it->points) + "</td>";
    }
    out += "<td>" + pointsText(sub.total()) + " / " + pointsText(sub.outOf()) + "</td></tr>\n";
  }
  out += "</table>\n";
  return out + kHtmlPageEnd;
}

void printClassSummary(std::ostream& out, const ClassGrade& grade) {
  for (const auto& s : summariseClass(grade)) {
    const std::size_t graded = s.passed + s.notPassed;
    out << fmt::format("{}: {} did not pass ({} of {})", s.id, percent(s.notPassed, graded), s.notPassed, graded);
    if (!s.causes.empty()) out << fmt::format("; {} of them: {}", s.causes.front().count, s.causes.front().text);
    out << "\n";
  }
}

}  // namespace phongcheck
