// Every string that leaves the process (terminal, JSON, JUnit, HTML) is made
// of the student's bytes somewhere: a folder name, a shader comment, a byte
// glslang quotes. It passes through one cleaner: bytes that are not UTF-8
// become U+FFFD, and control characters other than newline and tab become a
// visible \xHH (C1 controls \u00HH), so no input can break a report's format
// or drive the terminal. Cleaning is idempotent: clean text comes out as it
// went in.
#pragma once

#include <streambuf>
#include <string>
#include <string_view>

namespace phongcheck {

// Cleans text that arrives in pieces: a UTF-8 sequence split between two
// pieces is kept until its end arrives.
class TextCleaner {
 public:
  void feed(std::string_view bytes, std::string& out);
  // A sequence still incomplete at the end becomes U+FFFD.
  void finish(std::string& out);

 private:
  void completeSequence(std::string& out);
  unsigned char pending_[4] = {};
  int have_ = 0;  // bytes of the sequence seen
  int need_ = 0;  // continuation bytes it still needs
};

[[nodiscard]] std::string cleanText(std::string_view text);

// A stream buffer that cleans everything written through it before passing
// it on: main() puts one in front of std::cout and std::cerr.
class CleaningStreambuf : public std::streambuf {
 public:
  explicit CleaningStreambuf(std::streambuf* target) : target_(target) {}
  ~CleaningStreambuf() override;

 protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* s, std::streamsize n) override;
  int sync() override;

 private:
  std::streambuf* target_;
  TextCleaner cleaner_;
  std::string buffer_;
};

}  // namespace phongcheck
