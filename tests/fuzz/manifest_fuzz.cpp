// The manifest reader on any bytes, as a phongcheck.toml in a folder beside
// a few shader files: an error list or a manifest, never a crash, a throw
// or a hang.
#include "harness/submission/manifest.h"

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Fixture {
  fs::path folder = fs::temp_directory_path() / ("phongcheck-fuzz-manifest-" + std::to_string(::getpid()));
  phongcheck::Suite suite;
  Fixture() {
    fs::create_directories(folder / "sub");
    std::ofstream(folder / "a.vert") << "void main() {}\n";
    std::ofstream(folder / "sub" / "p.js") << "var VS = 'void main() {}';\n";
    auto loaded = phongcheck::loadSuite(fs::path(PHONGCHECK_SHADERS_DIR) / "ladder.toml");
    if (!loaded.errors.empty()) std::abort();
    suite = std::move(loaded.suite);
  }
  ~Fixture() {
    std::error_code ec;
    fs::remove_all(folder, ec);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Fixture fixture;
  {
    std::ofstream out(fixture.folder / "phongcheck.toml", std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  (void)phongcheck::loadManifest(fixture.folder, fixture.suite);
  return 0;
}
