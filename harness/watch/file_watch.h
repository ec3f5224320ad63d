// Which of a set of files were saved, for `watch` (Linux inotify). Each
// file's folder is watched, not the file: editors save by writing a new file
// and renaming it over the old one, and a file deleted and made again is
// still the same path. A burst of events (an editor writing in pieces) is
// one change once the files have been left alone for a moment.
#pragma once

#include <chrono>
#include <csignal>
#include <filesystem>
#include <map>
#include <set>
#include <string>

namespace phongcheck {

class FileWatch {
 public:
  FileWatch();
  ~FileWatch();
  FileWatch(const FileWatch&) = delete;
  FileWatch& operator=(const FileWatch&) = delete;

  // Empty when watching works; else why not (no inotify, a folder that cannot be watched).
  [[nodiscard]] const std::string& error() const { return error_; }
  // Watches `file`; returns it as next() will name it (absolute, normalised).
  std::filesystem::path add(const std::filesystem::path& file);

  // Waits until a watched file is written, made, moved in or removed, then
  // until none has been touched for `quiet`; the files touched. Empty when
  // *interrupted became set (a signal) first.
  [[nodiscard]] std::set<std::filesystem::path> next(std::chrono::milliseconds quiet, const volatile std::sig_atomic_t* interrupted);

 private:
  // Reads what is there to read; the watched files it touched go into `touched`.
  void drain(std::set<std::filesystem::path>& touched);
  int fd_ = -1;
  std::string error_;
  std::map<int, std::filesystem::path> folders_;  // watch descriptor → folder
  std::set<std::filesystem::path> files_;
};

}  // namespace phongcheck
