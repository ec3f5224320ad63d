// A unified diff of two texts given as lines (what `versions` shows between
// the last version that passed a step and the first that failed it). Line
// numbers are the user's: each side says where its first line sits in its
// file. Longest common subsequence, so the changed lines are the fewest.
#pragma once

#include <string>
#include <vector>

namespace phongcheck {

struct DiffSide {
  std::string name;                // "ver027/ProjC.js"
  int firstLine = 1;               // the file line of lines[0]
  const std::vector<std::string>* lines = nullptr;
};

struct UnifiedDiff {
  std::string text;   // "--- a\n+++ b\n@@ -3,4 +3,4 @@\n…"; empty when the two are the same
  int removed = 0, added = 0;
  bool tooLarge = false;  // not compared: the two together are past what is diffed
};

[[nodiscard]] UnifiedDiff unifiedDiff(const DiffSide& before, const DiffSide& after, int context = 2);

}  // namespace phongcheck
