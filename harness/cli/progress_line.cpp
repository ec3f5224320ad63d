#include "harness/cli/progress_line.h"

#include <fmt/format.h>

#include <unistd.h>

#include <iostream>

namespace phongcheck {
namespace {

void writeRaw(const std::string& text) {
  std::cerr.flush();  // what was printed before comes first
  for (std::size_t at = 0; at < text.size();) {
    const ssize_t n = ::write(STDERR_FILENO, text.data() + at, text.size() - at);
    if (n <= 0) return;
    at += std::size_t(n);
  }
}

}  // namespace

ProgressLine::ProgressLine(std::string what, std::size_t total)
    : what_(std::move(what)), total_(total), onTerminal_(isatty(STDERR_FILENO) == 1), started_(std::chrono::steady_clock::now()) {}

ProgressLine::~ProgressLine() {
  if (shown_) writeRaw("\r\033[K");
}

void ProgressLine::advance(std::size_t done) {
  done_ += done;
  draw(false);
}

void ProgressLine::draw(bool force) {
  if (!onTerminal_ || total_ == 0) return;
  const auto now = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(now - started_).count();
  // Nothing for work that ends within a second; then ten updates a second at most.
  if (!force && (seconds < 1.0 || now - lastDrawn_ < std::chrono::milliseconds(100))) return;
  lastDrawn_ = now;
  const double rate = seconds > 0 ? double(done_) / seconds : 0.0;
  const std::string left = done_ > 0 && done_ < total_ ? fmt::format(", about {:.0f} s left", double(total_ - done_) / rate) : "";
  constexpr int kBar = 20;
  const int filled = int(kBar * double(done_) / double(total_));
  writeRaw(fmt::format("\r\033[K[{}{}] {}: {}/{}, {:.1f}/s{}", std::string(filled, '#'), std::string(kBar - filled, ' '), what_, done_,
                       total_, rate, left));
  shown_ = true;
}

}  // namespace phongcheck
