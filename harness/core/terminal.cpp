#include "harness/core/terminal.h"

#include <unistd.h>

#include <array>
#include <cstdlib>
#include <cstring>

namespace phongcheck {
namespace {

struct Coloured {
  const std::ostream* stream = nullptr;
  const std::streambuf* buffer = nullptr;  // colour stops if the stream is pointed elsewhere (a report to stdout)
  int fd = -1;
};
std::array<Coloured, 2> coloured;

const Coloured* colourFor(const std::ostream& out) {
  for (const auto& c : coloured)
    if (c.stream == &out && c.buffer == out.rdbuf()) return &c;
  return nullptr;
}

}  // namespace

bool wantsColour(int fd) {
  const char* noColour = std::getenv("NO_COLOR");
  const char* term = std::getenv("TERM");
  return isatty(fd) == 1 && (!noColour || !*noColour) && !(term && std::strcmp(term, "dumb") == 0);
}

void enableColour(std::ostream& stream, int fd) {
  for (auto& c : coloured)
    if (!c.stream || c.stream == &stream) {
      c = {&stream, stream.rdbuf(), fd};
      return;
    }
}

void writeRaw(std::ostream& stream, int fd, std::string_view bytes) {
  stream.flush();
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n <= 0) return;
    bytes.remove_prefix(std::size_t(n));
  }
}

void writeColoured(std::ostream& out, Colour colour, std::string_view text) {
  const Coloured* c = colourFor(out);
  if (!c) {
    out << text;
    return;
  }
  static constexpr const char* kCodes[] = {"\033[31m", "\033[32m", "\033[33m", "\033[35m", "\033[2m"};
  writeRaw(out, c->fd, kCodes[int(colour)]);
  out << text;
  writeRaw(out, c->fd, "\033[0m");
}

}  // namespace phongcheck
