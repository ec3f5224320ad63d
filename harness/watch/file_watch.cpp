#include "harness/watch/file_watch.h"

#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace phongcheck {
namespace {

constexpr std::uint32_t kEvents = IN_CLOSE_WRITE | IN_MODIFY | IN_CREATE | IN_MOVED_TO | IN_MOVED_FROM | IN_DELETE | IN_ATTRIB;

std::filesystem::path normal(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::absolute(p, ec).lexically_normal();
}

}  // namespace

FileWatch::FileWatch() {
  fd_ = inotify_init1(IN_CLOEXEC | IN_NONBLOCK);
  if (fd_ < 0) error_ = std::string("cannot watch files: ") + std::strerror(errno);
}

FileWatch::~FileWatch() {
  if (fd_ >= 0) close(fd_);
}

std::filesystem::path FileWatch::add(const std::filesystem::path& file) {
  const auto path = normal(file);
  if (fd_ < 0) return path;
  files_.insert(path);
  const auto folder = path.parent_path();
  for (const auto& [wd, watched] : folders_)
    if (watched == folder) return path;
  const int wd = inotify_add_watch(fd_, folder.c_str(), kEvents);
  if (wd < 0) error_ = folder.string() + ": cannot be watched: " + std::strerror(errno);
  else folders_[wd] = folder;
  return path;
}

void FileWatch::drain(std::set<std::filesystem::path>& touched) {
  alignas(inotify_event) char buffer[64 * 1024];
  for (;;) {
    const ssize_t n = read(fd_, buffer, sizeof buffer);
    if (n <= 0) return;  // EAGAIN: nothing more for now
    for (ssize_t at = 0; at < n;) {
      const auto* e = reinterpret_cast<const inotify_event*>(buffer + at);
      at += ssize_t(sizeof(inotify_event) + e->len);
      const auto folder = folders_.find(e->wd);
      if (folder == folders_.end() || e->len == 0) continue;
      const auto path = folder->second / std::string(e->name);
      if (files_.count(path)) touched.insert(path);
    }
  }
}

std::set<std::filesystem::path> FileWatch::next(std::chrono::milliseconds quiet, const volatile std::sig_atomic_t* interrupted) {
  std::set<std::filesystem::path> touched;
  if (fd_ < 0) return touched;
  pollfd p{fd_, POLLIN, 0};
  while (!(interrupted && *interrupted)) {
    // Until the first touch, wake now and then to see the flag (poll also returns on the signal).
    const int ready = poll(&p, 1, touched.empty() ? 1000 : int(quiet.count()));
    if (ready < 0 && errno != EINTR) break;
    if (ready > 0) {
      drain(touched);
      continue;
    }
    if (ready == 0 && !touched.empty()) return touched;  // left alone for `quiet`
  }
  return {};
}

}  // namespace phongcheck
