// Which found shaders a fuzz target extracts again: the first 16 and the
// last. Each extraction scans the whole text, so checking all of a page with
// 500 tags costs 500 scans, and the fuzzer would crawl at tens of inputs a
// second (the product extracts once per step).
#pragma once

#include <cstddef>

inline bool checkedAgain(std::size_t index, std::size_t count) { return index < 16 || index + 1 == count; }
