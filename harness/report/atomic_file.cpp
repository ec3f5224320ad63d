#include "harness/report/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace phongcheck {

std::string writeFileAtomically(const std::filesystem::path& target, const std::string& contents) {
  const std::filesystem::path directory = target.has_parent_path() ? target.parent_path() : ".";
  std::string pattern = (directory / ("." + target.filename().string() + ".XXXXXX")).string();
  const int fd = mkstemp(pattern.data());
  if (fd < 0) return "cannot create a file in " + directory.string() + ": " + std::strerror(errno);
  const char* data = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = std::strerror(errno);
      ::close(fd);
      ::unlink(pattern.c_str());
      return "cannot write " + target.string() + ": " + why;
    }
    data += n;
    left -= std::size_t(n);
  }
  fchmod(fd, 0644);
  if (::fsync(fd) != 0 || ::close(fd) != 0 || std::rename(pattern.c_str(), target.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(pattern.c_str());
    return "cannot write " + target.string() + ": " + why;
  }
  return {};
}

}  // namespace phongcheck
