#include "harness/cli/progress_line.h"

#include "harness/core/terminal.h"

#include <fmt/format.h>

#include <unistd.h>

#include <iostream>

namespace phongcheck {

ProgressLine::ProgressLine(std::string what, std::size_t total)
    : what_(std::move(what)), total_(total), onTerminal_(isatty(STDERR_FILENO) == 1), started_(std::chrono::steady_clock::now()) {}

ProgressLine::~ProgressLine() {
  // Blanks over the line, not an erase sequence: a dumb terminal knows only the carriage return.
  if (shown_) writeRaw(std::cerr, STDERR_FILENO, "\r" + std::string(width_, ' ') + "\r");
}

void ProgressLine::advance(std::size_t done) {
  done_ += done;
  draw();
}

void ProgressLine::draw() {
  if (!onTerminal_ || total_ == 0) return;
  const auto now = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(now - started_).count();
  // Nothing for work that ends within a second; then ten updates a second at most.
  if (seconds < 1.0 || now - lastDrawn_ < std::chrono::milliseconds(100)) return;
  lastDrawn_ = now;
  const double rate = double(done_) / seconds;
  const std::string left = done_ > 0 && done_ < total_ ? fmt::format(", about {:.0f} s left", double(total_ - done_) / rate) : "";
  constexpr int kBar = 20;
  const int filled = int(kBar * double(done_) / double(total_));
  std::string line = fmt::format("[{}{}] {}: {}/{}, {:.1f}/s{}", std::string(filled, '#'), std::string(kBar - filled, ' '), what_, done_,
                                 total_, rate, left);
  const std::size_t shownWidth = line.size();
  if (line.size() < width_) line += std::string(width_ - line.size(), ' ');  // over a longer line before it
  width_ = std::max(width_, shownWidth);
  writeRaw(std::cerr, STDERR_FILENO, "\r" + line);
  shown_ = true;
}

}  // namespace phongcheck
