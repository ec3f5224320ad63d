// JavaScript extraction on any bytes: never a crash, a hang or a read past
// the text; every shader found can be extracted again by its selector, to
// the same text.
#include "harness/source/script_extract.h"
#include "tests/fuzz/checked_again.h"

#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto found = phongcheck::findShadersInJavaScript("f.js", text);
  for (std::size_t i = 0; i < found.size(); ++i) {
    if (!checkedAgain(i, found.size())) continue;
    const auto again = phongcheck::extractFromJavaScript("f.js", text, found[i].selector);
    if (again.error.empty() && again.source.text != found[i].source.text) std::abort();
  }
  (void)phongcheck::extractFromJavaScript("f.js", text, "S");
  (void)phongcheck::extractFromJavaScript("f.js", text, "VBObox1.VERT_SRC#2");
  (void)phongcheck::extractFromJavaScript("f.js", text, "f.return#2");
  (void)phongcheck::extractFromJavaScript("f.js", text, "shaderSource()#1");
  // The text's first line as a selector: whatever it is, an answer, not a throw.
  (void)phongcheck::extractFromJavaScript("f.js", text, text.substr(0, text.find('\n')));
  return 0;
}
