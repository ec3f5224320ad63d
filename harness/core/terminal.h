// Our own escape sequences on a terminal: colour for status words and the
// progress line's carriage return. Every byte phongcheck prints goes
// through the cleaner (clean_text.h), which escapes ESC and CR so that no
// submission can drive the terminal; these few sequences, made here and
// never from submission text, go to the terminal's file descriptor
// directly, after what the stream holds is flushed, so the order stays.
#pragma once

#include <ostream>
#include <string_view>

namespace phongcheck {

// Whether `fd` is a terminal that wants colour: a TTY, NO_COLOR unset (or
// empty, as no-color.org says), TERM not "dumb".
[[nodiscard]] bool wantsColour(int fd);

// From now on, `stream` (while its buffer is the one it has now) is `fd`
// and takes colour. main() says so for standard output and error.
void enableColour(std::ostream& stream, int fd);

// Writes `bytes` to `fd` after flushing `stream`, all of them (retrying a short write).
void writeRaw(std::ostream& stream, int fd, std::string_view bytes);

enum class Colour { Red, Green, Yellow, Magenta, Dim };

// `text` in `colour` where `out` takes colour; as it is otherwise.
void writeColoured(std::ostream& out, Colour colour, std::string_view text);

}  // namespace phongcheck
