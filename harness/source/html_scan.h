// The <script> elements of an HTML page, found the way a browser's HTML
// tokenizer finds them: nothing inside a comment (<!-- … -->) or another
// raw-text element counts, tag and attribute names are read in any case,
// attribute values quoted or not, and a script's text runs to the first
// </script in any case — so a "<script id=fs>" inside a JavaScript string
// is script text, not an element. One linear pass, no regular expressions.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace phongcheck {

struct HtmlScript {
  std::map<std::string, std::string> attributes;  // names lower-cased, values as written
  int tagLine = 1;                                // where <script starts
  std::size_t textBegin = 0, textEnd = 0;         // the element's text
  int textLine = 1, textColumn = 1;               // where that text starts
  bool closed = true;                             // false: no </script before the end of the page
  [[nodiscard]] std::string attribute(const std::string& name) const {
    const auto it = attributes.find(name);
    return it == attributes.end() ? std::string() : it->second;
  }
};

[[nodiscard]] std::vector<HtmlScript> scriptsOf(std::string_view html);

}  // namespace phongcheck
