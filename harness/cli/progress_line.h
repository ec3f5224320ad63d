// A progress line on a terminal: "grading: 37/120 programs, 4.1/s, about
// 20 s left", rewritten in place at most ten times a second, gone when the
// work ends; nothing for work done within a second. Only when standard
// error is a terminal: in a pipe or a CI log nothing is written. Its text
// is our own (counts and times, never a submission's bytes), so it goes to
// the terminal directly (core/terminal.h), past the cleaner that would
// escape its carriage return.
#pragma once

#include <chrono>
#include <string>

namespace phongcheck {

class ProgressLine {
 public:
  explicit ProgressLine(std::string what, std::size_t total);
  ~ProgressLine();  // clears the line
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  void advance(std::size_t done = 1);

 private:
  void draw();
  std::string what_;
  std::size_t total_ = 0, done_ = 0, width_ = 0;
  bool shown_ = false, onTerminal_ = false;
  std::chrono::steady_clock::time_point started_, lastDrawn_;
};

}  // namespace phongcheck
