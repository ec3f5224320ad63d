// Discovery's cost on a page of many shaders: the same two texts are
// validated once however many script tags hold them (3,000 tags took 44 s,
// one validation per vertex × fragment pair).
#include "harness/init/discover.h"
#include "harness/validate/validator.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

using namespace phongcheck;

class CountingValidator final : public Validator {
 public:
  explicit CountingValidator(Validator& inner) : inner_(inner) {}
  ValidationResult validate(const ShaderPair& pair) override {
    ++calls;
    return inner_.validate(pair);
  }
  int calls = 0;

 private:
  Validator& inner_;
};

TEST(Discover, APageOfCopiesIsValidatedOnce) {
  const auto folder = std::filesystem::temp_directory_path() / ("phongcheck-discover-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  std::ofstream page(folder / "page.html");
  page << "<html><body>\n";
  for (int i = 0; i < 200; ++i) {
    page << "<script id=\"vs" << i << "\" type=\"x-shader/x-vertex\">attribute vec4 a_Position; varying vec4 v_Color; "
         << "void main() { gl_Position = a_Position; v_Color = a_Position; }</script>\n"
         << "<script id=\"fs" << i << "\" type=\"x-shader/x-fragment\">precision mediump float; varying vec4 v_Color; "
         << "void main() { gl_FragColor = v_Color; }</script>\n";
  }
  page << "</body></html>\n";
  page.close();
  auto glslang = makeGlslangValidator();
  CountingValidator counting(*glslang);
  const Discovery found = discoverPrograms(folder / "page.html", folder, counting, {"1", "test"});
  std::filesystem::remove_all(folder);
  EXPECT_EQ(found.stages, 400);
  ASSERT_EQ(found.programs.size(), 1u);            // one program, the other 199 pairs its copies
  EXPECT_EQ(found.programs[0].copies.size(), 199u);
  EXPECT_EQ(counting.calls, 1);                    // was 40,000 (200 × 200)
}

}  // namespace
