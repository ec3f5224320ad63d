// The HTML report (--html): one self-contained page to look at. Per step its
// status and the sources it checked; per failing scene the rendered,
// expected and error images side by side (PNG data URIs, pixelated, the
// worst pixel marked); the findings with their evidence; the probe table;
// the shader source with every line a diagnostic, finding or probe names
// highlighted and linked; warnings. Passing steps fold to one line.
//
// The page runs no script and loads nothing: its Content-Security-Policy
// allows only inline style and data: images, and every string from a
// submission is escaped, so a shader comment holding `</script>` stays text.
#pragma once

#include "harness/pipeline/step_result.h"

#include <string>

namespace phongcheck {

struct HtmlPage {
  std::string title;    // "phongcheck run", "phongcheck stress"
  std::string subject;  // what was checked: the submission, or the two files
};

[[nodiscard]] std::string toHtml(const RunResult& run, const HtmlPage& page);

// Text made safe as HTML content or an attribute value (cleaned first).
[[nodiscard]] std::string htmlEscaped(std::string_view text);

// What every page phongcheck writes shares: its head (the policy, the
// style, `title` escaped) up to the open <body>, its close, a status badge.
[[nodiscard]] std::string htmlPageStart(const std::string& title);
inline constexpr const char* kHtmlPageEnd = "</body>\n</html>\n";
[[nodiscard]] std::string htmlStatusBadge(Status s);

}  // namespace phongcheck
