// The HTML report: every string from a submission stays text (no tag, no
// attribute of its own), lines named by a diagnostic or a finding are
// anchored and linked, images are embedded, and passing steps fold.
#include "harness/report/html_report.h"
#include "harness/report/scene_pictures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <set>

namespace phongcheck {
namespace {

const std::string kHostile = "</script><script>window.pwned=1</script><img src=x onerror=alert(1)>\" onclick=\"alert(2)";

// Every tag in the page is one the report writes, and none has an event
// handler or a script URL: what a submission holds cannot have become markup.
void expectOnlyOwnMarkup(const std::string& page) {
  static const std::set<std::string> kOwnTags = {"!DOCTYPE", "html", "head", "meta", "title", "style", "body", "h1", "h3", "p",
                                                 "table", "tr", "th", "td", "a", "span", "b", "code", "details", "summary", "ul",
                                                 "ol", "li", "div", "figure", "figcaption", "img", "pre", "br"};
  for (std::size_t at = page.find('<'); at != std::string::npos; at = page.find('<', at + 1)) {
    std::size_t nameStart = at + 1 + (page[at + 1] == '/');
    std::size_t nameEnd = nameStart;
    while (nameEnd < page.size() && (std::isalnum(static_cast<unsigned char>(page[nameEnd])) || page[nameEnd] == '!')) ++nameEnd;
    const std::string name = page.substr(nameStart, nameEnd - nameStart);
    EXPECT_TRUE(kOwnTags.count(name)) << "a tag the report does not write: <" << name << " at " << page.substr(at, 60);
    // Its attributes, read as a browser reads them: names outside quotes.
    std::size_t i = nameEnd;
    const std::size_t end = page.find('>', at);
    while (i < end) {
      while (i < end && std::isspace(static_cast<unsigned char>(page[i]))) ++i;
      std::size_t attrEnd = i;
      while (attrEnd < end && !std::isspace(static_cast<unsigned char>(page[attrEnd])) && page[attrEnd] != '=') ++attrEnd;
      std::string attribute = page.substr(i, attrEnd - i);
      std::transform(attribute.begin(), attribute.end(), attribute.begin(), [](unsigned char c) { return char(std::tolower(c)); });
      EXPECT_NE(attribute.rfind("on", 0), 0u) << "an event handler: " << page.substr(at, 80);
      i = attrEnd;
      if (i < end && page[i] == '=') {
        ++i;
        std::size_t valueEnd = page[i] == '"' ? page.find('"', i + 1) + 1 : page.find_first_of(" >", i);
        const std::string value = page.substr(i, valueEnd - i);
        EXPECT_EQ(value.find("javascript:"), std::string::npos) << page.substr(at, 80);
        at = std::max(at, valueEnd);  // a '>' inside a quoted value does not end the tag
        i = valueEnd;
      }
    }
  }
}

RunResult hostileRun() {
  RunResult run;
  run.status = Status::Fail;
  run.renderer = "llvmpipe " + kHostile;

  StepResult passing;
  passing.id = "1-normals";
  passing.status = Status::Pass;
  run.steps.push_back(passing);

  StepResult failing;
  failing.id = "3-specular" + kHostile;
  failing.status = Status::Fail;
  failing.vertexSource = "a.js:" + kHostile;
  failing.fragmentSource = "b.frag";
  failing.diagnostics.push_back({"b.frag", 3, 7, Severity::Warning, "unused " + kHostile, "glslang"});
  failing.warnings.push_back("warning " + kHostile);
  Finding f;
  f.kind = "term-fit";
  f.claim = "the highlight is missing " + kHostile;
  f.scene = "front";
  f.file = "b.frag";
  f.line = 4;
  f.pixelsExplained = 90;
  f.pixelsFailing = 100;
  f.values.emplace_back("Ks " + kHostile, std::vector<double>{0.5, 0.25, 0.125});
  failing.findings.push_back(f);
  failing.checkedSources.push_back({"fragment", "b.frag", 1, {"precision mediump float;", "// " + kHostile, "uniform vec3 u_Ks;",
                                                              "void main() { gl_FragColor = vec4(u_Ks, 1.0); }"}});
  SceneResult scene;
  scene.name = "front";
  scene.status = Status::Fail;
  scene.reason = "3 of 9 pixels wrong " + kHostile;
  Comparison c;
  c.failingPixels = 3;
  c.comparedPixels = 9;
  c.worst = PixelDifference{1, 2, {0.1, 0.2, 0.3}, {0.4, 0.5, 0.6}, 0.3, 0.004, 0.296};
  scene.comparison = c;
  scene.pictures = ScenePictures{"Man", "Ma", "M", 4, 4};
  scene.probes = Divergence{1, 2, {{"N" + kHostile, "b.frag", 3, {0.0, 1.0, 0.0}, "N (world)", "", "", {}}}};
  failing.scenes.push_back(scene);
  run.steps.push_back(failing);
  return run;
}

TEST(HtmlReport, NothingFromASubmissionBecomesMarkup) {
  const std::string page = toHtml(hostileRun(), {"phongcheck run", "class/" + kHostile});
  expectOnlyOwnMarkup(page);
  EXPECT_EQ(page.find("<script"), std::string::npos);
  EXPECT_NE(page.find("&lt;/script&gt;&lt;script&gt;window.pwned=1"), std::string::npos);
  // The policy forbids script and any fetch, in case escaping ever slipped.
  EXPECT_NE(page.find("content=\"default-src 'none'; img-src data:; style-src 'unsafe-inline'\""), std::string::npos);
}

TEST(HtmlReport, NamedLinesAreHighlightedAnchoredAndLinked) {
  const std::string page = toHtml(hostileRun(), {"phongcheck run", ""});
  // The diagnostic names b.frag:3, the finding b.frag:4: both lines shown, anchored, linked.
  for (const char* anchor : {"s1-0-3", "s1-0-4"}) {
    EXPECT_NE(page.find(std::string("id=\"") + anchor + "\""), std::string::npos) << anchor;
    EXPECT_NE(page.find(std::string("href=\"#") + anchor + "\""), std::string::npos) << anchor;
  }
  EXPECT_NE(page.find("<span class=\"line named\" id=\"s1-0-3\""), std::string::npos);
  EXPECT_NE(page.find("<span class=\"line\" id=\"s1-0-1\""), std::string::npos);  // named by nothing: plain
}

TEST(HtmlReport, FailingScenesShowTheirImagesAndPassingStepsFold) {
  const std::string page = toHtml(hostileRun(), {"phongcheck run", ""});
  EXPECT_NE(page.find("src=\"data:image/png;base64,TWFu\""), std::string::npos);  // "Man"
  EXPECT_NE(page.find("src=\"data:image/png;base64,TWE=\""), std::string::npos);  // "Ma"
  EXPECT_NE(page.find("src=\"data:image/png;base64,TQ==\""), std::string::npos);  // "M"
  // 4×4 px shown at 64×: the worst pixel (1, 2) framed three pixels wide around its centre.
  EXPECT_NE(page.find("width=\"256\" height=\"256\""), std::string::npos);
  EXPECT_NE(page.find("left:0px;top:64px;width:192px;height:192px"), std::string::npos);
  EXPECT_NE(page.find("<details class=\"step\" id=\"step-0\">"), std::string::npos);
  EXPECT_NE(page.find("<details class=\"step\" id=\"step-1\" open>"), std::string::npos);
}

// Two stages taken from one file that both show a line: its anchor once.
TEST(HtmlReport, ALineTwoStagesShareIsAnchoredOnce) {
  RunResult run;
  StepResult step;
  step.id = "3-diffuse";
  step.status = Status::Fail;
  step.checkedSources.push_back({"vertex", "lab.js", 10, {"'void main() {}' +", "'' ;"}});
  step.checkedSources.push_back({"fragment", "lab.js", 11, {"'' ;", "'void main() {}';"}});
  run.steps.push_back(step);
  const std::string page = toHtml(run, {"phongcheck run", ""});
  std::size_t ids = 0;
  for (std::size_t at = page.find("id=\"s0-0-11\""); at != std::string::npos; at = page.find("id=\"s0-0-11\"", at + 1)) ++ids;
  EXPECT_EQ(ids, 1u);
}

TEST(ScenePictures, SizeComesFromThePngHeader) {
  std::string png = "\x89PNG\r\n\x1a\n";
  png += std::string("\0\0\0\x0d", 4) + "IHDR" + std::string("\0\0\0\xc0\0\0\0\x60", 8);
  EXPECT_EQ(pngSize(png), std::make_pair(192, 96));
  EXPECT_EQ(pngSize("GIF89a not a png at all, no"), std::make_pair(0, 0));
  EXPECT_EQ(pngSize(png.substr(0, 20)), std::make_pair(0, 0));
}

}  // namespace
}  // namespace phongcheck
