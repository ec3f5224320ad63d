#include "harness/core/resident_memory.h"

#include "harness/core/sanitizers.h"

#include <malloc.h>
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#ifndef MADV_COLLAPSE
#define MADV_COLLAPSE 25  // Linux 6.1; older headers lack the name
#endif

namespace phongcheck {
namespace {

constexpr std::uintptr_t kHugePage = std::uintptr_t(2) << 20;

// The whole huge pages inside [start, end), marked for the kernel to back
// with them; its first address and length (0: none fits).
std::pair<void*, std::size_t> markHugePagesWithin(std::uintptr_t start, std::uintptr_t end) {
  const std::uintptr_t first = (start + kHugePage - 1) & ~(kHugePage - 1), last = end & ~(kHugePage - 1);
  if (last <= first) return {nullptr, 0};
  auto* at = reinterpret_cast<void*>(first);
  ::madvise(at, last - first, MADV_HUGEPAGE);
  return {at, last - first};
}

}  // namespace

std::size_t collapseIntoHugePages() {
  struct Region {
    std::uintptr_t start = 0, end = 0;
    bool own = false;  // private, writable, anonymous: the heap and its mappings, not a file's, not the stack
    std::size_t residentBytes = 0;
  };
  std::vector<Region> regions;
  std::ifstream smaps("/proc/self/smaps");
  for (std::string line; std::getline(smaps, line);) {
    if (line.rfind("Rss:", 0) == 0 && !regions.empty()) {
      regions.back().residentBytes = std::size_t(std::stoull(line.substr(4))) << 10;
      continue;
    }
    std::istringstream fields(line);
    std::string range, permissions, offset, device, inode, path;
    if (!(fields >> range >> permissions >> offset >> device >> inode)) continue;
    const auto dash = range.find('-');
    if (dash == std::string::npos || range.find(':') != std::string::npos) continue;  // a field line ("VmFlags: rd wr …"), not a mapping's
    fields >> path;
    Region r;
    r.start = std::stoull(range.substr(0, dash), nullptr, 16);
    r.end = std::stoull(range.substr(dash + 1), nullptr, 16);
    r.own = permissions == "rw-p" && inode == "0" && (path.empty() || path == "[heap]");
    regions.push_back(r);
  }
  std::size_t moved = 0;
  for (const Region& r : regions) {
    // Only what is mostly there: collapsing fills a huge page's missing
    // pages, and a sparse reservation (a sanitizer's shadow, a cached thread
    // stack) would become memory.
    if (!r.own || r.residentBytes * 2 < r.end - r.start) continue;
    const auto [at, length] = markHugePagesWithin(r.start, r.end);
    if (length > 0 && ::madvise(at, length, MADV_COLLAPSE) == 0) moved += length;
  }
  return moved;
}

void keepLargeBlocksInTheHeap() {
  ::mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest
  ::mallopt(M_TRIM_THRESHOLD, 64 << 20);
}

void pretouchHeap() {
  keepLargeBlocksInTheHeap();
  if (kAddressSanitizer) return;  // ASan quarantines what is freed: nothing here would be reused
  const std::size_t bytes = std::size_t(24) << 20;  // under both thresholds: freed, it stays the heap's
  if (char* block = static_cast<char*>(std::malloc(bytes))) {
    (void)markHugePagesWithin(reinterpret_cast<std::uintptr_t>(block), reinterpret_cast<std::uintptr_t>(block) + bytes);
    for (std::size_t i = 0; i < bytes; i += 4096) static_cast<volatile char*>(block)[i] = 0;
    std::free(block);
  }
}

}  // namespace phongcheck
