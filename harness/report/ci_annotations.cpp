#include "harness/report/ci_annotations.h"

#include "harness/core/clean_text.h"
#include "harness/core/sha256.h"
#include "harness/report/terminal_report.h"

#include <algorithm>
#include <filesystem>

namespace phongcheck {
namespace {

std::string located(const std::string& root, const std::string& file) {
  if (file.empty() || root.empty() || std::filesystem::path(file).is_absolute()) return file;
  return (std::filesystem::path(root) / file).lexically_normal().string();
}

// GitHub's escaping: in a message % CR LF; in a property also : and , (so a
// claim can neither end its command nor start another).
std::string escaped(const std::string& raw, bool property) {
  std::string out;
  for (char c : cleanText(raw)) {
    switch (c) {
      case '%': out += "%25"; break;
      case '\r': out += "%0D"; break;
      case '\n': out += "%0A"; break;
      case ':': out += property ? "%3A" : ":"; break;
      case ',': out += property ? "%2C" : ","; break;
      default: out += c;
    }
  }
  return out;
}

// A Markdown table cell: one line, no column break, no markup of its own.
std::string cell(const std::string& raw) {
  std::string out;
  for (char c : cleanText(raw)) {
    if (c == '\n' || c == '\r') out += ' ';
    else if (c == '|' || c == '\\' || c == '`' || c == '*' || c == '_' || c == '<' || c == '>' || c == '[' || c == ']') out += '\\', out += c;
    else out += c;
  }
  return out;
}

// Why a step did not pass, in one line: its reason, else its best finding, else its first failing scene's reason.
std::string whyNotPassed(const StepResult& step) {
  if (!step.reason.empty()) return step.reason;
  if (!step.findings.empty()) return findingLine(step.findings.front());
  for (const auto& s : step.scenes)
    if (!passed(s.status) && !s.reason.empty()) return "scene " + s.name + ": " + s.reason;
  return {};
}

}  // namespace

std::vector<LocatedClaim> locatedClaims(const RunResult& run, const std::string& root) {
  using Level = LocatedClaim::Level;
  std::vector<LocatedClaim> claims;
  for (const auto& step : run.steps) {
    const std::string title = "phongcheck " + step.id;
    const std::size_t before = claims.size();
    for (const auto& d : step.diagnostics) {
      if (d.file.empty() || d.line <= 0) continue;
      const Level level = d.severity == Severity::Error ? Level::Error : d.severity == Severity::Warning ? Level::Warning : Level::Notice;
      claims.push_back({level, located(root, d.file), d.line, d.column, title, d.message});
    }
    if (!passed(step.status))
      for (const auto& f : step.findings) {
        if (f.file.empty() || f.line <= 0) continue;
        // A proven claim is an error at its line; a likely one only a warning there.
        claims.push_back({f.certainty == Certainty::Proven ? Level::Error : Level::Warning, located(root, f.file), f.line, 0, title,
                          findingLine(f)});
      }
    const bool locatedAnError = std::any_of(claims.begin() + std::ptrdiff_t(before), claims.end(), [](const LocatedClaim& c) { return c.level == Level::Error; });
    if (!passed(step.status) && !locatedAnError) {
      const std::string why = whyNotPassed(step);
      claims.push_back({Level::Error, "", 0, 0, title, std::string(statusName(step.status)) + (why.empty() ? "" : ": " + why)});
    }
  }
  return claims;
}

std::string githubAnnotations(const std::vector<LocatedClaim>& claims) {
  std::string out;
  for (const auto& c : claims) {
    out += c.level == LocatedClaim::Level::Error ? "::error " : c.level == LocatedClaim::Level::Warning ? "::warning " : "::notice ";
    if (!c.file.empty()) {
      out += "file=" + escaped(c.file, true) + ",line=" + std::to_string(c.line);
      if (c.column > 0) out += ",col=" + std::to_string(c.column);
      out += ",";
    }
    out += "title=" + escaped(c.title, true) + "::" + escaped(c.message, false) + "\n";
  }
  return out;
}

std::string githubStepSummary(const RunResult& run) {
  std::string out = "### phongcheck: " + std::string(statusName(run.status)) + "\n\n" + cell(summaryLine(run)) + "\n\n| step | status | why |\n|---|---|---|\n";
  for (const auto& step : run.steps) {
    out += "| " + cell(step.id) + " | " + std::string(statusName(step.status)) + " | " + cell(passed(step.status) ? "" : whyNotPassed(step)) + " |\n";
  }
  return out + "\n";
}

nlohmann::ordered_json toCodeQuality(const std::vector<LocatedClaim>& claims, const std::string& wholeStepPath) {
  auto issues = nlohmann::ordered_json::array();
  for (const auto& c : claims) {
    const std::string path = c.file.empty() ? wholeStepPath : c.file;
    const int line = c.file.empty() ? 1 : c.line;
    const char* severity = c.level == LocatedClaim::Level::Error ? "major" : c.level == LocatedClaim::Level::Warning ? "minor" : "info";
    issues.push_back({{"description", c.title + ": " + c.message},
                      {"check_name", c.title},
                      {"fingerprint", Sha256().field(c.title).field(path).field(std::to_string(line)).field(c.message).hex()},
                      {"severity", severity},
                      {"location", {{"path", path}, {"lines", {{"begin", line}}}}}});
  }
  return issues;
}

}  // namespace phongcheck
