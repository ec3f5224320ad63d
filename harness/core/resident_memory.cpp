#include "harness/core/resident_memory.h"

#include <malloc.h>
#include <sys/mman.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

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
  std::size_t moved = 0;
  std::ifstream maps("/proc/self/maps");
  for (std::string line; std::getline(maps, line);) {
    std::istringstream fields(line);
    std::string range, permissions, offset, device, inode, path;
    fields >> range >> permissions >> offset >> device >> inode >> path;
    // Private writable memory of the process's own: the heap and its anonymous mappings, not a file's, not the stack.
    if (permissions != "rw-p" || inode != "0" || !(path.empty() || path == "[heap]")) continue;
    const auto dash = range.find('-');
    if (dash == std::string::npos) continue;
    const std::uintptr_t start = std::stoull(range.substr(0, dash), nullptr, 16);
    const std::uintptr_t end = std::stoull(range.substr(dash + 1), nullptr, 16);
    const auto [at, length] = markHugePagesWithin(start, end);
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
  const std::size_t bytes = std::size_t(24) << 20;  // under both thresholds: freed, it stays the heap's
  if (char* block = static_cast<char*>(std::malloc(bytes))) {
    (void)markHugePagesWithin(reinterpret_cast<std::uintptr_t>(block), reinterpret_cast<std::uintptr_t>(block) + bytes);
    for (std::size_t i = 0; i < bytes; i += 4096) static_cast<volatile char*>(block)[i] = 0;
    std::free(block);
  }
}

}  // namespace phongcheck
