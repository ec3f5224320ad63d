#include "harness/core/resident_memory.h"

#include "harness/core/sanitizers.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

namespace phongcheck {
namespace {

// What `body` returns, run in a child: the settings it changes stay there.
int inChild(const std::function<int()>& body) {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(body());
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

long pageFaultsSoFar() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

// Faults taken to write every page of a fresh block of `bytes`, which is then freed.
long faultsToFill(std::size_t bytes) {
  const long before = pageFaultsSoFar();
  char* block = static_cast<char*>(std::malloc(bytes));
  std::memset(block, 1, bytes);
  asm volatile("" : : "r"(block) : "memory");  // the compiler may not drop the block unused
  const long faults = pageFaultsSoFar() - before;
  std::free(block);
  return faults;
}

TEST(ResidentMemory, AWorkersImagesReusePagesItTouchedOnce) {
  if (kAddressSanitizer) GTEST_SKIP() << "ASan's allocator takes no mallopt";
  constexpr std::size_t kImage = std::size_t(4) << 20;  // a 256² float RGBA readback is 1 MiB; a step holds several
  // Unchanged, glibc gives a block this large fresh pages each time: the measure can tell.
  EXPECT_EQ(inChild([] { return faultsToFill(kImage) > 512 && faultsToFill(kImage) > 512 ? 0 : 1; }), 0);
  EXPECT_EQ(inChild([] {
              pretouchHeap();
              const long first = faultsToFill(kImage), again = faultsToFill(kImage);
              return first < 64 && again < 64 ? 0 : 1;
            }),
            0);
}

// Kilobytes of the mapping holding `address` that lie in huge pages; -1 when not found.
long hugeKilobytesAround(const void* address) {
  std::ifstream smaps("/proc/self/smaps");
  const auto at = reinterpret_cast<std::uintptr_t>(address);
  bool inside = false;
  for (std::string line; std::getline(smaps, line);) {
    std::uintptr_t start = 0, end = 0;
    char dash = 0;
    std::istringstream range(line);
    if (range >> std::hex >> start >> dash >> end && dash == '-') inside = start <= at && at < end;
    if (inside && line.rfind("AnonHugePages:", 0) == 0) return std::stol(line.substr(14));
  }
  return -1;
}

TEST(ResidentMemory, WhatAServerMadeLiesInHugePagesWhereTheKernelCan) {
  const int outcome = inChild([] {
    constexpr std::size_t kBytes = std::size_t(16) << 20;
    char* block = static_cast<char*>(std::malloc(kBytes));
    std::memset(block, 1, kBytes);
    if (hugeKilobytesAround(block + kBytes / 2) != 0) return 3;  // already huge, or not found: the test would prove nothing
    if (collapseIntoHugePages() == 0) return 2;                   // the kernel has no MADV_COLLAPSE, or no THP
    const bool kept = block[kBytes / 2] == 1 && block[kBytes - 1] == 1;
    return kept && hugeKilobytesAround(block + kBytes / 2) >= 2048 ? 0 : 1;
  });
  if (outcome == 2) GTEST_SKIP() << "this kernel moves nothing into huge pages";
  if (outcome == 3) GTEST_SKIP() << "the block was in huge pages before the call, or smaps did not show its mapping";
  EXPECT_EQ(outcome, 0);
}

}  // namespace
}  // namespace phongcheck
