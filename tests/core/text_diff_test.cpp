// The unified diff `versions` prints: hunks with the user's line numbers,
// the fewest changed lines, and nothing for equal texts.
#include "harness/core/text_diff.h"

#include <gtest/gtest.h>

namespace phongcheck {
namespace {

TEST(TextDiff, OneChangedLineWithContextAtTheFilesLines) {
  const std::vector<std::string> a = {"void main() {", "  vec3 N = normalize(v_N);", "  vec3 R = reflect(-L, N);",
                                      "  float s = max(dot(R, V), 0.0);", "  gl_FragColor = vec4(s);", "}"};
  std::vector<std::string> b = a;
  b[2] = "  vec3 R = reflect(L, N);";
  const auto d = unifiedDiff({"ver1/p.frag", 10, &a}, {"ver2BAD/p.frag", 12, &b});
  EXPECT_EQ(d.text,
            "--- ver1/p.frag\n+++ ver2BAD/p.frag\n"
            "@@ -10,5 +12,5 @@\n"
            " void main() {\n"
            "   vec3 N = normalize(v_N);\n"
            "-  vec3 R = reflect(-L, N);\n"
            "+  vec3 R = reflect(L, N);\n"
            "   float s = max(dot(R, V), 0.0);\n"
            "   gl_FragColor = vec4(s);\n");
  EXPECT_EQ(d.removed, 1);
  EXPECT_EQ(d.added, 1);
}

TEST(TextDiff, FarApartChangesAreTwoHunksAndAnInsertionNamesTheLineBefore) {
  std::vector<std::string> a;
  for (int i = 1; i <= 12; ++i) a.push_back("line " + std::to_string(i));
  std::vector<std::string> b = a;
  b.erase(b.begin());                        // line 1 gone
  b.insert(b.begin() + 10, "a new line");    // after line 11 of a
  const auto d = unifiedDiff({"a", 1, &a}, {"b", 1, &b}, 1);
  EXPECT_EQ(d.text,
            "--- a\n+++ b\n"
            "@@ -1,2 +1 @@\n-line 1\n line 2\n"
            "@@ -11,2 +10,3 @@\n line 11\n+a new line\n line 12\n");
  EXPECT_EQ(d.removed, 1);
  EXPECT_EQ(d.added, 1);
}

TEST(TextDiff, EqualTextsHaveNoDiff) {
  const std::vector<std::string> a = {"x", "y"};
  EXPECT_EQ(unifiedDiff({"a", 1, &a}, {"b", 1, &a}).text, "");
  const std::vector<std::string> none;
  const auto added = unifiedDiff({"a", 1, &none}, {"b", 1, &a});
  EXPECT_EQ(added.text, "--- a\n+++ b\n@@ -0,0 +1,2 @@\n+x\n+y\n");
}

}  // namespace
}  // namespace phongcheck
