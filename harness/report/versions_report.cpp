#include "harness/report/versions_report.h"

#include "harness/report/html_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

namespace phongcheck {
namespace {

const StepResult* stepIn(const RunResult& run, const std::string& id) {
  for (const auto& s : run.steps)
    if (s.id == id) return &s;
  return nullptr;
}

const CheckedSource* stageIn(const StepResult& step, const std::string& stage) {
  for (const auto& c : step.checkedSources)
    if (c.stage == stage) return &c;
  return nullptr;
}

// The latest pass → not-pass change in the statuses, skipping versions that
// do not map the step; and the first pass after it.
void findBreak(StepHistory& h) {
  std::optional<std::size_t> previous;
  for (std::size_t v = 0; v < h.statuses.size(); ++v) {
    if (!h.statuses[v] || *h.statuses[v] == Status::Skipped) continue;
    if (previous && *h.statuses[*previous] == Status::Pass && *h.statuses[v] != Status::Pass) h.lastPass = previous, h.firstFail = v;
    previous = v;
  }
  if (!h.firstFail) return;
  for (std::size_t v = *h.firstFail + 1; v < h.statuses.size(); ++v)
    if (h.statuses[v] == Status::Pass) {
      h.fixedIn = v;
      break;
    }
}

// "its shaders from ver1 to ver2BAD: 1 line removed, 1 added"
std::string changedLines(const StepHistory& h, const std::vector<std::string>& names) {
  int removed = 0, added = 0;
  for (const auto& c : h.changes) removed += c.diff.removed, added += c.diff.added;
  return fmt::format("its shaders from {} to {}: {} line{} removed, {} added", names[*h.lastPass], names[*h.firstFail], removed,
                     removed == 1 ? "" : "s", added);
}

// "4-phong-specular broke in ver2BAD (passed in ver1); fixed in ver10"
std::string breakSentence(const StepHistory& h, const std::vector<std::string>& names) {
  std::string s = fmt::format("{} broke in {} (passed in {})", h.id, names[*h.firstFail], names[*h.lastPass]);
  if (h.fixedIn) s += "; fixed in " + names[*h.fixedIn];
  return s;
}

// What the failing version's result says first: its reason, else its best finding.
std::string whyItFailed(const VersionRun& version, const std::string& id) {
  const StepResult* step = stepIn(version.run, id);
  if (!step) return "";
  if (!step->reason.empty()) return step->reason;
  return step->findings.empty() ? "" : step->findings.front().claim;
}

// What the diff part says when there is nothing to show.
std::string noDiffSentence(const StepHistory& h) {
  if (!h.sourcesKnown)
    return "no diff: its shader lines did not come back from both checks (a check that times out, crashes or cannot read "
           "its sources sends none)";
  bool tooLarge = false;
  for (const auto& c : h.changes) tooLarge = tooLarge || c.diff.tooLarge;
  if (tooLarge) return "its shaders are too long to compare here";
  // Same lines, yet checked again: something else in its key differed. Only
  // a verdict (fail, invalid) is sure to come from that; a timeout, crash or
  // error can come from the machine.
  const Status after = *h.statuses[*h.firstFail];
  if (after == Status::Timeout || after == Status::Crash || after == Status::Error)
    return "no line of its shaders changed, and a " + std::string(statusName(after)) +
           " can come from the machine rather than the code: check that version again";
  return "no line of its shaders changed: what changed is outside them (other lines of their files, the manifest's [bind], "
         "[set] or defines, or which files it names)";
}

}  // namespace

VersionHistory historyOf(const std::vector<VersionRun>& versions) {
  VersionHistory history;
  for (const auto& v : versions) history.versions.push_back(v.name);
  std::vector<std::string> ids;  // every step any version has, in the order they come
  for (const auto& v : versions)
    for (const auto& s : v.run.steps)
      if (std::find(ids.begin(), ids.end(), s.id) == ids.end()) ids.push_back(s.id);
  for (const auto& id : ids) {
    StepHistory h;
    h.id = id;
    for (const auto& v : versions) {
      const StepResult* s = stepIn(v.run, id);
      h.statuses.push_back(s ? std::optional<Status>(s->status) : std::nullopt);
    }
    findBreak(h);
    if (h.firstFail) {
      const StepResult& before = *stepIn(versions[*h.lastPass].run, id);
      const StepResult& after = *stepIn(versions[*h.firstFail].run, id);
      h.sourcesKnown = !before.checkedSources.empty() && !after.checkedSources.empty();
      for (const char* stage : {"vertex", "fragment"}) {
        const CheckedSource* a = stageIn(before, stage);
        const CheckedSource* b = stageIn(after, stage);
        if (!a || !b) continue;
        auto diff = unifiedDiff({versions[*h.lastPass].name + "/" + a->file, a->firstLine, &a->lines},
                                {versions[*h.firstFail].name + "/" + b->file, b->firstLine, &b->lines});
        if (!diff.text.empty() || diff.tooLarge) h.changes.push_back({stage, std::move(diff)});
      }
    }
    history.steps.push_back(std::move(h));
  }
  return history;
}

void printVersions(std::ostream& out, const VersionHistory& history, const std::vector<VersionRun>& versions) {
  std::size_t idWidth = 4;
  for (const auto& h : history.steps) idWidth = std::max(idWidth, h.id.size());
  std::vector<std::size_t> widths;
  for (const auto& name : history.versions) widths.push_back(std::max<std::size_t>(name.size(), 8));
  const auto row = [&](const std::string& first, const std::vector<std::string>& cells) {
    std::string line = fmt::format("{:<{}}", first, idWidth);
    for (std::size_t v = 0; v < cells.size(); ++v) line += "  " + fmt::format("{:<{}}", cells[v], widths[v]);
    line.erase(line.find_last_not_of(' ') + 1);
    out << line << "\n";
  };
  row("STEP", history.versions);
  bool unmapped = false;
  for (const auto& h : history.steps) {
    std::vector<std::string> cells;
    for (const auto& s : h.statuses) cells.push_back(s ? std::string(statusName(*s)) : "-");
    unmapped = unmapped || std::count(cells.begin(), cells.end(), "-") > 0;
    row(h.id, cells);
  }
  if (unmapped) out << "(-: that version's manifest maps no shaders to the step)\n";
  for (const auto& h : history.steps) {
    if (!h.firstFail) continue;
    out << "\n" << breakSentence(h, history.versions);
    if (const std::string why = whyItFailed(versions[*h.firstFail], h.id); !why.empty())
      out << "\n  in " << history.versions[*h.firstFail] << ": " << why;
    if (h.changes.empty() || std::all_of(h.changes.begin(), h.changes.end(), [](const StageChange& c) { return c.diff.tooLarge; })) {
      out << "\n  " << noDiffSentence(h) << "\n";
      continue;
    }
    out << "\n  " << changedLines(h, history.versions) << ":\n";
    for (const auto& c : h.changes) out << c.diff.text;
  }
}

nlohmann::ordered_json versionsJson(const VersionHistory& history, const std::vector<VersionRun>& versions) {
  using ojson = nlohmann::ordered_json;
  const auto name = [&](const std::optional<std::size_t>& v) { return v ? ojson(history.versions[*v]) : ojson(nullptr); };
  auto steps = ojson::array();
  for (const auto& h : history.steps) {
    auto statuses = ojson::object();
    for (std::size_t v = 0; v < h.statuses.size(); ++v)
      statuses[history.versions[v]] = h.statuses[v] ? ojson(std::string(statusName(*h.statuses[v]))) : ojson(nullptr);
    ojson step{{"id", h.id}, {"statuses", statuses}, {"last_pass", name(h.lastPass)}, {"first_fail", name(h.firstFail)},
               {"fixed_in", name(h.fixedIn)}};
    if (h.firstFail) {
      auto changes = ojson::array();
      for (const auto& c : h.changes)
        changes.push_back({{"stage", c.stage}, {"removed", c.diff.removed}, {"added", c.diff.added}, {"too_large", c.diff.tooLarge},
                           {"diff", c.diff.text}});
      step["changes"] = std::move(changes);
      step["why"] = whyItFailed(versions[*h.firstFail], h.id);
    }
    steps.push_back(std::move(step));
  }
  auto runs = ojson::array();
  for (const auto& v : versions) {
    std::map<std::string, int> counts;
    for (const auto& s : v.run.steps) ++counts[std::string(statusName(s.status))];
    runs.push_back({{"version", v.name}, {"status", statusName(v.run.status)}, {"counts", counts}});
  }
  return {{"versions", history.versions}, {"programs_checked", history.programsChecked}, {"programs_reused", history.programsReused},
          {"runs", runs}, {"steps", steps}};
}

std::string versionsHtml(const VersionHistory& history, const std::vector<VersionRun>& versions) {
  std::string out = htmlPageStart("phongcheck versions");
  out += "<h1>phongcheck versions</h1>\n";
  out += fmt::format("<p class=\"meta\">{} versions; {} distinct programs checked, {} reused</p>\n", history.versions.size(),
                     history.programsChecked, history.programsReused);
  out += "<table class=\"versions\"><tr><th>step</th>";
  for (const auto& v : history.versions) out += "<th>" + htmlEscaped(v) + "</th>";
  out += "</tr>\n";
  for (const auto& h : history.steps) {
    out += "<tr><td>" + htmlEscaped(h.id) + "</td>";
    for (const auto& s : h.statuses) out += s ? "<td>" + htmlStatusBadge(*s) + "</td>" : "<td class=\"none\">-</td>";
    out += "</tr>\n";
  }
  out += "</table>\n";
  for (const auto& h : history.steps) {
    if (!h.firstFail) continue;
    out += "<h3>" + htmlEscaped(breakSentence(h, history.versions)) + "</h3>\n";
    if (const std::string why = whyItFailed(versions[*h.firstFail], h.id); !why.empty())
      out += "<p>in " + htmlEscaped(history.versions[*h.firstFail]) + ": " + htmlEscaped(why) + "</p>\n";
    if (h.changes.empty()) out += "<p class=\"note\">" + htmlEscaped(noDiffSentence(h)) + "</p>\n";
    else out += "<p>" + htmlEscaped(changedLines(h, history.versions)) + "</p>\n";
    for (const auto& c : h.changes) {
      if (c.diff.tooLarge) {
        out += "<p class=\"note\">" + htmlEscaped(c.stage) + " shader: too long to compare here</p>\n";
        continue;
      }
      out += "<pre class=\"diff\">";
      std::size_t start = 0;
      while (start < c.diff.text.size()) {
        const std::size_t end = c.diff.text.find('\n', start);
        const std::string line = c.diff.text.substr(start, end - start);
        const char* kind = line.rfind("@@", 0) == 0 ? "hunk" : line.rfind("---", 0) == 0 || line.rfind("+++", 0) == 0 ? "file"
                           : line[0] == '-' ? "removed" : line[0] == '+' ? "added" : "same";
        out += std::string("<span class=\"") + kind + "\">" + htmlEscaped(line) + "</span>";
        start = end == std::string::npos ? c.diff.text.size() : end + 1;
      }
      out += "</pre>\n";
    }
  }
  out += kHtmlPageEnd;
  return out;
}

}  // namespace phongcheck
