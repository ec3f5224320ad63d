// Naming a string value in a script, and finding every one. A selector is
//   NAME, OWNER.NAME        an assignment NAME = … or property NAME: …
//   OWNER.return            what function OWNER returns
//   CALLEE()                a string argument of a call CALLEE(…) (of
//                           several, one with a `void main`, the longest)
// each with #N for the N-th (1-based). Assignments and returns count from
// where OWNER is first defined (or the file's start), whatever they hold;
// calls count from the file's start, only those with a string argument.
// Extraction and discovery count the same way, so a selector discovery
// writes names the value it found.
#pragma once

#include "harness/source/js_strings.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace phongcheck {

inline constexpr int kMaxOccurrence = 100000;
// "N" in a selector's #N (or an HTML [N]) → N in [1, kMaxOccurrence], read without a conversion that can throw.
[[nodiscard]] std::optional<int> occurrenceOf(std::string_view digits);

struct JsSelector {
  enum class Kind { Assignment, Return, Call };
  Kind kind = Kind::Assignment;
  std::string owner, name;  // name: the variable or the callee
  int occurrence = 1;
};

[[nodiscard]] std::optional<JsSelector> parseJsSelector(std::string_view text);
// How discovery writes it: "#N" only past the first, except for calls.
[[nodiscard]] std::string selectorText(const JsSelector& selector);

struct JsValue {
  JsSelector selector;
  std::string owner;  // the function or class holding it, for pairing; empty: the file's top level
  int line = 0;
  JsStrings strings;  // the text, or why it is not string literals
};

// Every assignment, return and string call argument in `text`, in order.
[[nodiscard]] std::vector<JsValue> scanJsValues(std::string_view text, const std::string& file);

// The value `selector` names; when there is none, the error says what was looked for.
[[nodiscard]] JsStrings jsValueOf(std::string_view text, const std::string& file, const JsSelector& selector);

}  // namespace phongcheck
