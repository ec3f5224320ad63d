#include "harness/core/clean_text.h"

#include <gtest/gtest.h>

#include <sstream>

namespace {

using phongcheck::cleanText;

TEST(CleanText, PlainTextNewlinesAndTabsPassUnchanged) {
  EXPECT_EQ(cleanText("a_Normal: N·L = 0.5\n\tdone — é ∑ 😀"), "a_Normal: N·L = 0.5\n\tdone — é ∑ 😀");
}

TEST(CleanText, ControlCharactersBecomeVisibleEscapes) {
  EXPECT_EQ(cleanText("\x1b[31mred\x1b[0m"), "\\x1B[31mred\\x1B[0m");
  EXPECT_EQ(cleanText(std::string("a\0b\r\x7f", 5)), "a\\x00b\\x0D\\x7F");
  EXPECT_EQ(cleanText("\xc2\x85"), "\\u0085");  // C1 NEL
}

TEST(CleanText, BytesThatAreNotUtf8BecomeReplacementCharacters) {
  EXPECT_EQ(cleanText("a\xff" "b"), "a\xEF\xBF\xBD" "b");
  EXPECT_EQ(cleanText("\xe9t\xe9"), "\xEF\xBF\xBDt\xEF\xBF\xBD");      // Latin-1 "été"
  EXPECT_EQ(cleanText("\xc0\xaf"), "\xEF\xBF\xBD\xEF\xBF\xBD");         // overlong '/'
  EXPECT_EQ(cleanText("\xed\xa0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // a surrogate
  EXPECT_EQ(cleanText("\xf4\x90\x80\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // past U+10FFFF
  EXPECT_EQ(cleanText("ab\xe2\x88"), "ab\xEF\xBF\xBD");  // cut off at the end
}

TEST(CleanText, IsIdempotent) {
  const std::string dirty = "x\x1b\xff\xe2\x88\n\xc2\x9f";
  EXPECT_EQ(cleanText(cleanText(dirty)), cleanText(dirty));
}

TEST(CleaningStreambuf, ASequenceSplitBetweenWritesIsKeptWhole) {
  std::ostringstream target;
  {
    phongcheck::CleaningStreambuf buffer(target.rdbuf());
    std::ostream out(&buffer);
    out << "N\xc2" << "\xb7L \x1b" << "end\n" << "\xe2\x88";
  }
  EXPECT_EQ(target.str(), "N·L \\x1Bend\n\xEF\xBF\xBD");
}

}  // namespace
