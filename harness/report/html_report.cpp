#include "harness/report/html_report.h"

#include "harness/core/clean_text.h"
#include "harness/core/version.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

namespace phongcheck {
namespace {

std::string base64(const std::string& bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    unsigned v = 0;
    for (std::size_t k = 0; k < 3; ++k) v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? kDigits[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

// No script, no fetch: the policy says so to the browser too, so that even
// a mistake in escaping could not run anything.
constexpr const char* kHead = R"(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta http-equiv="Content-Security-Policy" content="default-src 'none'; img-src data:; style-src 'unsafe-inline'">
<meta name="viewport" content="width=device-width, initial-scale=1">
)";

constexpr const char* kStyle = R"(<style>
body { font: 14px/1.45 system-ui, sans-serif; margin: 1.5em auto; max-width: 88em; padding: 0 1em; color: #1b1b1b; }
h1 { font-size: 1.4em; margin-bottom: .2em; }
.meta { color: #555; margin: 0 0 1em; }
table { border-collapse: collapse; }
td, th { padding: .15em .6em; text-align: left; vertical-align: top; border-bottom: 1px solid #e4e4e4; }
.status { display: inline-block; min-width: 4.5em; padding: 0 .4em; border-radius: 3px; font-weight: 600; text-align: center; color: #fff; }
.status.pass { background: #2e7d32; } .status.fail { background: #c62828; } .status.invalid { background: #ad1457; }
.status.timeout, .status.crash { background: #6a1b9a; } .status.error { background: #37474f; } .status.skipped { background: #9e9e9e; }
details.step { border: 1px solid #ddd; border-radius: 4px; margin: .6em 0; padding: .3em .8em; }
details.step > summary { cursor: pointer; font-size: 1.05em; }
.reason { color: #333; }
h3 { font-size: 1em; margin: 1em 0 .3em; }
.pictures { display: flex; flex-wrap: wrap; gap: .6em; margin: .4em 0; }
figure { margin: 0; }
figcaption { font-size: .9em; color: #444; }
.frame { position: relative; display: inline-block; line-height: 0; border: 1px solid #bbb; }
.frame img { image-rendering: pixelated; image-rendering: crisp-edges; }
.mark { position: absolute; box-sizing: border-box; border: 2px solid #00e5ff; outline: 1px solid #000; }
.finding .certainty { font-weight: 600; }
.evidence { color: #444; font-size: .92em; }
pre.source { background: #fafafa; border: 1px solid #e0e0e0; padding: .4em 0; overflow-x: auto; font: 12.5px/1.4 ui-monospace, monospace; }
pre.source span.line { display: block; padding: 0 .6em; white-space: pre; }
pre.source span.line.named { background: #fff3c4; }
pre.source span.line:target { background: #ffd54f; }
pre.source span.number { display: inline-block; min-width: 3.5em; color: #888; user-select: none; }
.note { color: #8a4b00; font-style: italic; }
ul.diagnostics, ul.warnings { font-family: ui-monospace, monospace; font-size: .9em; }
pre.diff { background: #fafafa; border: 1px solid #e0e0e0; padding: .4em .6em; font: 12.5px/1.4 ui-monospace, monospace; overflow-x: auto; }
pre.diff span { display: block; white-space: pre; }
pre.diff .removed { background: #ffebe9; } pre.diff .added { background: #e6ffec; } pre.diff .hunk { color: #6639ba; }
td.none { color: #999; }
</style>
)";

// Where each line of the step's shown sources is anchored, and what names it.
class SourceLines {
 public:
  SourceLines(const StepResult& step, std::size_t stepIndex) {
    for (std::size_t i = 0; i < step.checkedSources.size(); ++i) {
      const auto& c = step.checkedSources[i];
      for (std::size_t k = 0; k < c.lines.size(); ++k) {
        const int line = c.firstLine + int(k);
        anchors_.try_emplace({c.file, line}, fmt::format("s{}-{}-{}", stepIndex, i, line));
      }
    }
  }
  // "s2-0-14" when that line is shown; "" otherwise.
  [[nodiscard]] std::string anchor(const std::string& file, int line) const {
    const auto it = anchors_.find({file, line});
    return it == anchors_.end() ? std::string() : it->second;
  }
  [[nodiscard]] std::string link(const std::string& file, int line) const {
    const std::string id = anchor(file, line);
    return id.empty() ? id : "#" + id;
  }
  void name(const std::string& file, int line, const std::string& why) {
    if (line > 0 && anchors_.count({file, line})) notes_[{file, line}].push_back(why);
  }
  [[nodiscard]] const std::vector<std::string>* notes(const std::string& file, int line) const {
    const auto it = notes_.find({file, line});
    return it == notes_.end() ? nullptr : &it->second;
  }

 private:
  std::map<std::pair<std::string, int>, std::string> anchors_;
  std::map<std::pair<std::string, int>, std::vector<std::string>> notes_;
};

// "ProjC.js:42" as a link to that line when the page shows it.
std::string placeText(const SourceLines& lines, const std::string& file, int line) {
  if (file.empty() || line <= 0) return "";
  const std::string text = htmlEscaped(fmt::format("{}:{}", file, line));
  const std::string link = lines.link(file, line);
  return link.empty() ? text : "<a href=\"" + link + "\">" + text + "</a>";
}

void writeDiagnostics(std::string& out, const StepResult& step, const SourceLines& lines) {
  if (step.diagnostics.empty()) return;
  out += "<h3>Diagnostics</h3>\n<ul class=\"diagnostics\">\n";
  for (const auto& d : step.diagnostics) {
    const std::string link = lines.link(d.file, d.line);
    const std::string text = htmlEscaped(formatDiagnostic(d));
    out += "<li>" + (link.empty() ? text : "<a href=\"" + link + "\">" + text + "</a>") + "</li>\n";
  }
  out += "</ul>\n";
}

void writeFindings(std::string& out, const StepResult& step, const SourceLines& lines) {
  if (step.findings.empty()) return;
  out += "<h3>Findings</h3>\n<ol class=\"findings\">\n";
  for (const auto& f : step.findings) {
    out += "<li class=\"finding\"><span class=\"certainty\">" + std::string(certaintyName(f.certainty)) + "</span>";
    if (!f.scene.empty()) out += " (scene " + htmlEscaped(f.scene) + ")";
    out += ": " + htmlEscaped(f.claim);
    std::string evidence;
    if (f.pixelsFailing > 0) evidence += fmt::format("explains {} of {} failing pixels", f.pixelsExplained, f.pixelsFailing);
    for (const auto& [name, v] : f.values) evidence += (evidence.empty() ? "" : "; ") + htmlEscaped(name) + " = " + formatValues(v);
    if (const std::string at = placeText(lines, f.file, f.line); !at.empty()) evidence += (evidence.empty() ? "at " : "; at ") + at;
    if (!evidence.empty()) out += "<div class=\"evidence\">" + evidence + "</div>";
    out += "</li>\n";
  }
  out += "</ol>\n";
}

std::string rgbText(const std::array<double, 3>& c) { return formatValues({c[0], c[1], c[2]}); }

// The three images at one scale, each with the worst pixel framed.
void writePictures(std::string& out, const SceneResult& scene) {
  const ScenePictures& p = *scene.pictures;
  if (p.width <= 0 || p.height <= 0) return;
  const int scale = std::max(2, 256 / std::max(p.width, p.height));
  const PixelDifference* worst = scene.comparison && scene.comparison->worst ? &*scene.comparison->worst : nullptr;
  std::string mark;
  if (worst && worst->x >= 0 && worst->y >= 0) {
    const int box = 3 * scale;  // three pixels wide, centred on the pixel
    mark = fmt::format("<span class=\"mark\" style=\"left:{}px;top:{}px;width:{}px;height:{}px\"></span>",
                       worst->x * scale + scale / 2 - box / 2, worst->y * scale + scale / 2 - box / 2, box, box);
  }
  out += "<div class=\"pictures\">\n";
  const std::pair<const std::string*, const char*> images[] = {
      {&p.actualPng, "rendered"}, {&p.expectedPng, "expected"}, {&p.errorPng, "error (in tolerances; magenta NaN, cyan edge)"}};
  for (const auto& [png, caption] : images) {
    if (png->empty()) continue;
    out += fmt::format("<figure><div class=\"frame\"><img alt=\"{}\" width=\"{}\" height=\"{}\" src=\"data:image/png;base64,{}\">{}</div>"
                       "<figcaption>{} ({}×)</figcaption></figure>\n",
                       caption, p.width * scale, p.height * scale, base64(*png), mark, caption, scale);
  }
  out += "</div>\n";
  if (worst)
    out += fmt::format("<p class=\"evidence\">framed: the worst pixel, ({}, {}): expected {}, got {}</p>\n", worst->x, worst->y,
                       rgbText(worst->expected), rgbText(worst->actual));
}

void writeProbes(std::string& out, const Divergence& d, const SourceLines& lines) {
  out += fmt::format("<h3>Probed at pixel ({}, {})</h3>\n<table class=\"probes\"><tr><th>variable</th><th>declared</th><th>value</th>"
                     "<th>equals</th></tr>\n",
                     d.x, d.y);
  for (const auto& v : d.variables) {
    std::string equals = htmlEscaped(v.equals);
    if (!v.sameAs.empty()) equals += " — which " + htmlEscaped(v.sameAs) + " already holds: a mix-up?";
    if (v.equals.empty()) {
      equals = "none of the reference's quantities";
      if (!v.closest.empty()) equals += " (nearest: " + htmlEscaped(v.closest) + " = " + formatValues(v.closestValue) + ")";
      if (v.lostToLine > 0) equals += "; what " + placeText(lines, v.file, v.lostToLine) + " gives another <code>" + htmlEscaped(v.name) +
                                      "</code> inside a block never reaches this one";
    }
    out += "<tr><td><code>" + htmlEscaped(v.name) + "</code></td><td>" + placeText(lines, v.file, v.line) + "</td><td>" +
           formatValues(v.value) + "</td><td>" + equals + "</td></tr>\n";
  }
  out += "</table>\n";
}

void writeScenes(std::string& out, const StepResult& step, const SourceLines& lines) {
  if (step.scenes.empty()) return;
  out += "<h3>Scenes</h3>\n<table class=\"scenes\"><tr><th>scene</th><th>status</th><th>max error</th><th>failing pixels</th>"
         "<th>why</th></tr>\n";
  for (const auto& s : step.scenes) {
    const auto& c = s.comparison;
    std::string why = htmlEscaped(s.reason);
    if (!s.variant.empty()) why += (why.empty() ? "" : "<br>") + std::string("matched the accepted variant ") + htmlEscaped(s.variant);
    out += "<tr><td>" + htmlEscaped(s.name) + "</td><td>" + htmlStatusBadge(s.status) + "</td><td>" +
           (c ? fmt::format("{:.5f}", c->maxError) : "-") + "</td><td>" +
           (c ? fmt::format("{} of {}", c->failingPixels, c->comparedPixels + c->edgePixels) : "-") + "</td><td>" + why +
           "</td></tr>\n";
  }
  out += "</table>\n";
  for (const auto& s : step.scenes) {
    if (!s.pictures && !s.probes) continue;
    out += "<h3>Scene " + htmlEscaped(s.name) + "</h3>\n";
    if (s.pictures) writePictures(out, s);
    if (s.probes) writeProbes(out, *s.probes, lines);
  }
}

void writeSources(std::string& out, const StepResult& step, const SourceLines& lines) {
  std::set<std::string> anchored;  // a line two stages of one file both show gets its anchor once
  for (const auto& c : step.checkedSources) {
    out += fmt::format("<h3>{} shader: {} (lines {}–{})</h3>\n<pre class=\"source\">", htmlEscaped(c.stage), htmlEscaped(c.file),
                       c.firstLine, c.firstLine + int(c.lines.size()) - 1);
    for (std::size_t k = 0; k < c.lines.size(); ++k) {
      const int line = c.firstLine + int(k);
      const std::string id = lines.anchor(c.file, line);
      const auto* notes = lines.notes(c.file, line);
      out += "<span class=\"line";
      if (notes) out += " named";
      out += "\"";
      if (!id.empty() && anchored.insert(id).second) out += " id=\"" + id + "\"";
      if (notes) {
        std::string title;
        for (const auto& n : *notes) title += (title.empty() ? "" : "\n") + n;
        out += " title=\"" + htmlEscaped(title) + "\"";
      }
      out += fmt::format("><span class=\"number\">{}</span>{}</span>", line, htmlEscaped(c.lines[k]));
    }
    out += "</pre>\n";
    if (c.cut)
      out += fmt::format("<p class=\"note\">(cut: the page shows at most {} lines of a source, {} characters each)</p>\n",
                         CheckedSource::kMostLines, CheckedSource::kLongestLine);
  }
}

void writeStep(std::string& out, const StepResult& step, std::size_t index) {
  SourceLines lines(step, index);
  for (const auto& d : step.diagnostics) lines.name(d.file, d.line, formatDiagnostic(d));
  for (const auto& f : step.findings) lines.name(f.file, f.line, findingLine(f));
  // Probed lines are linked from the probe table; only the one that diverges is named.
  for (const auto& s : step.scenes)
    if (const ProbedVariable* v = s.probes ? s.probes->firstDiverging() : nullptr)
      lines.name(v->file, v->line, "probed: " + v->name + " is the first value that diverges");

  const bool passing = passed(step.status);
  out += fmt::format("<details class=\"step\" id=\"step-{}\"{}>\n<summary>{} <b>{}</b>", index, passing ? "" : " open",
                     htmlStatusBadge(step.status), htmlEscaped(step.id));
  if (!step.reason.empty()) out += " <span class=\"reason\">" + htmlEscaped(step.reason) + "</span>";
  else if (!step.findings.empty()) out += " <span class=\"reason\">" + htmlEscaped(step.findings.front().claim) + "</span>";
  out += "</summary>\n";
  if (!step.vertexSource.empty())
    out += "<p>checked <code>" + htmlEscaped(step.vertexSource) + "</code> + <code>" + htmlEscaped(step.fragmentSource) + "</code></p>\n";
  writeFindings(out, step, lines);
  writeDiagnostics(out, step, lines);
  if (!step.warnings.empty()) {
    out += "<h3>Warnings</h3>\n<ul class=\"warnings\">\n";
    for (const auto& w : step.warnings) out += "<li>" + htmlEscaped(w) + "</li>\n";
    out += "</ul>\n";
  }
  writeScenes(out, step, lines);
  writeSources(out, step, lines);
  out += "</details>\n";
}

}  // namespace

std::string htmlEscaped(std::string_view text) {
  const std::string clean = cleanText(text);
  std::string out;
  out.reserve(clean.size());
  for (char c : clean) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string htmlStatusBadge(Status s) {
  const std::string name(statusName(s));
  return "<span class=\"status " + name + "\">" + name + "</span>";
}

std::string htmlPageStart(const std::string& title) {
  return std::string(kHead) + "<title>" + htmlEscaped(title) + "</title>\n" + kStyle + "</head>\n<body>\n";
}

std::string toHtml(const RunResult& run, const HtmlPage& page) {
  std::string out = htmlPageStart(page.title + (page.subject.empty() ? "" : ": " + page.subject));
  out += "<h1>" + htmlEscaped(page.title) + (page.subject.empty() ? "" : ": <code>" + htmlEscaped(page.subject) + "</code>") + "</h1>\n";
  std::map<Status, int> counts;
  for (const auto& s : run.steps) ++counts[s.status];
  std::string tally;
  for (Status s : kAllStatuses)
    if (counts[s] > 0) tally += fmt::format("{}{} {}", tally.empty() ? "" : ", ", counts[s], statusName(s));
  out += "<p class=\"meta\">" + htmlStatusBadge(run.status) + " " +
         fmt::format("{} step{}", run.steps.size(), run.steps.size() == 1 ? "" : "s") + (tally.empty() ? "" : ": " + tally) +
         " · phongcheck " + htmlEscaped(kVersion) + (run.renderer.empty() ? "" : " · " + htmlEscaped(run.renderer)) + "</p>\n";
  out += "<table class=\"index\"><tr><th>step</th><th>status</th><th>why</th></tr>\n";
  for (std::size_t i = 0; i < run.steps.size(); ++i) {
    const auto& step = run.steps[i];
    const std::string why = !step.reason.empty() ? step.reason : step.findings.empty() ? "" : step.findings.front().claim;
    out += fmt::format("<tr><td><a href=\"#step-{}\">{}</a></td><td>{}</td><td>{}</td></tr>\n", i, htmlEscaped(step.id),
                       htmlStatusBadge(step.status), htmlEscaped(why));
  }
  out += "</table>\n";
  for (std::size_t i = 0; i < run.steps.size(); ++i) writeStep(out, run.steps[i], i);
  out += kHtmlPageEnd;
  return out;
}

}  // namespace phongcheck
