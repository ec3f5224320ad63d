#include "harness/core/text_diff.h"

#include <algorithm>

namespace phongcheck {
namespace {

enum class Op { Same, Remove, Add };
struct Edit {
  Op op;
  std::size_t before, after;  // indices into each side (the one that applies)
};

// The edit script from the LCS table (suffix lengths), removals before additions.
std::vector<Edit> editScript(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<unsigned> lcs((n + 1) * (m + 1), 0);
  const auto at = [&](std::size_t i, std::size_t j) -> unsigned& { return lcs[i * (m + 1) + j]; };
  for (std::size_t i = n; i-- > 0;)
    for (std::size_t j = m; j-- > 0;) at(i, j) = a[i] == b[j] ? at(i + 1, j + 1) + 1 : std::max(at(i + 1, j), at(i, j + 1));
  std::vector<Edit> edits;
  std::size_t i = 0, j = 0;
  while (i < n || j < m) {
    if (i < n && j < m && a[i] == b[j]) edits.push_back({Op::Same, i++, j++});
    else if (j >= m || (i < n && at(i + 1, j) >= at(i, j + 1))) edits.push_back({Op::Remove, i++, j});
    else edits.push_back({Op::Add, i, j++});
  }
  return edits;
}

std::string range(int start, int count) {
  // As diff writes it: a hunk that is empty on one side names the line before.
  return count == 1 ? std::to_string(start) : std::to_string(count == 0 ? start - 1 : start) + "," + std::to_string(count);
}

}  // namespace

UnifiedDiff unifiedDiff(const DiffSide& before, const DiffSide& after, int context) {
  UnifiedDiff out;
  const auto& a = *before.lines;
  const auto& b = *after.lines;
  constexpr std::size_t kLargestTable = std::size_t(1) << 24;  // cells: 64 MiB of table
  if ((a.size() + 1) * (b.size() + 1) > kLargestTable) {
    out.tooLarge = true;
    return out;
  }
  const std::vector<Edit> edits = editScript(a, b);
  std::string hunks;
  std::size_t k = 0;
  while (k < edits.size()) {
    while (k < edits.size() && edits[k].op == Op::Same) ++k;
    if (k == edits.size()) break;
    // A hunk: from `context` lines before this change to `context` after the
    // last change that is at most 2·context lines from the one before it.
    const std::size_t start = k >= std::size_t(context) ? k - std::size_t(context) : 0;
    std::size_t end = k;
    for (std::size_t scan = k; scan < edits.size(); ++scan) {
      if (edits[scan].op != Op::Same) end = scan;
      else if (scan - end > std::size_t(2 * context)) break;
    }
    const std::size_t stop = std::min(edits.size(), end + 1 + std::size_t(context));
    int removed = 0, added = 0, same = 0;
    std::string body;
    for (std::size_t e = start; e < stop; ++e) {
      const Edit& d = edits[e];
      if (d.op == Op::Same) ++same, body += " " + a[d.before] + "\n";
      else if (d.op == Op::Remove) ++removed, body += "-" + a[d.before] + "\n";
      else ++added, body += "+" + b[d.after] + "\n";
    }
    const int beforeStart = before.firstLine + int(edits[start].before);
    const int afterStart = after.firstLine + int(edits[start].after);
    hunks += "@@ -" + range(beforeStart, same + removed) + " +" + range(afterStart, same + added) + " @@\n" + body;
    out.removed += removed;
    out.added += added;
    k = stop;
  }
  if (!hunks.empty()) out.text = "--- " + before.name + "\n+++ " + after.name + "\n" + hunks;
  return out;
}

}  // namespace phongcheck
