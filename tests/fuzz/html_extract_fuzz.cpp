// HTML extraction on any bytes: never a crash or a hang; every script found
// is extracted again by the selector discovery gave it, to the same text.
#include "harness/source/script_extract.h"
#include "tests/fuzz/checked_again.h"

#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto found = phongcheck::findShadersInHtml("f.html", text);
  for (std::size_t i = 0; i < found.size(); ++i) {
    if (!checkedAgain(i, found.size())) continue;
    const auto again = phongcheck::extractFromHtml("f.html", text, found[i].selector);
    if (!again.error.empty() || again.source.text != found[i].source.text) std::abort();
  }
  (void)phongcheck::extractFromHtml("f.html", text, "fs");
  (void)phongcheck::extractFromHtml("f.html", text, "vertex[2]");
  (void)phongcheck::extractFromHtml("f.html", text, text.substr(0, text.find('\n')));
  return 0;
}
