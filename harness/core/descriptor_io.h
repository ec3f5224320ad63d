// Whole reads and writes on a pipe or a socket: retried on EINTR and short
// counts. A write to a peer that is gone fails (no SIGPIPE on a socket).
#pragma once

#include <cstddef>

namespace phongcheck {

[[nodiscard]] bool writeAll(int fd, const void* data, std::size_t size);
[[nodiscard]] bool readAll(int fd, void* data, std::size_t size);  // false at EOF before `size` bytes

}  // namespace phongcheck
