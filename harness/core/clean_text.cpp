#include "harness/core/clean_text.h"

#include <algorithm>
#include <cstdio>

namespace phongcheck {
namespace {

constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD

void appendEscaped(std::string& out, const char* form, unsigned value) {
  char text[8];
  std::snprintf(text, sizeof text, form, value);
  out += text;
}

// The first continuation byte of a sequence has a narrower range after
// some lead bytes: no overlong forms, no surrogates, nothing past U+10FFFF.
bool validSecondByte(unsigned char lead, unsigned char b) {
  if ((b & 0xC0) != 0x80) return false;
  if (lead == 0xE0) return b >= 0xA0;
  if (lead == 0xED) return b <= 0x9F;
  if (lead == 0xF0) return b >= 0x90;
  if (lead == 0xF4) return b <= 0x8F;
  return true;
}

}  // namespace

void TextCleaner::completeSequence(std::string& out) {
  // Two-byte sequences C2 80 … C2 9F are the C1 control characters.
  if (have_ == 2 && pending_[0] == 0xC2 && pending_[1] < 0xA0) {
    appendEscaped(out, "\\u%04X", pending_[1]);
  } else {
    out.append(reinterpret_cast<const char*>(pending_), std::size_t(have_));
  }
  have_ = need_ = 0;
}

void TextCleaner::feed(std::string_view bytes, std::string& out) {
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    const auto b = static_cast<unsigned char>(bytes[i]);
    if (need_ > 0) {
      const bool ok = have_ == 1 ? validSecondByte(pending_[0], b) : (b & 0xC0) == 0x80;
      if (ok) {
        pending_[have_++] = b;
        if (--need_ == 0) completeSequence(out);
        continue;
      }
      out += kReplacement;  // the sequence broke off: this byte starts afresh
      have_ = need_ = 0;
    }
    if (b < 0x80) {
      if ((b < 0x20 && b != '\n' && b != '\t') || b == 0x7F) appendEscaped(out, "\\x%02X", b);
      else out += char(b);
      continue;
    }
    need_ = b >= 0xC2 && b <= 0xDF ? 1 : b >= 0xE0 && b <= 0xEF ? 2 : b >= 0xF0 && b <= 0xF4 ? 3 : 0;
    if (need_ == 0) {
      out += kReplacement;
      continue;
    }
    pending_[0] = b;
    have_ = 1;
  }
}

void TextCleaner::finish(std::string& out) {
  if (need_ > 0) out += kReplacement;
  have_ = need_ = 0;
}

std::string cleanText(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  TextCleaner cleaner;
  cleaner.feed(text, out);
  cleaner.finish(out);
  return out;
}

CleaningStreambuf::~CleaningStreambuf() {
  cleaner_.finish(buffer_);
  sync();
}

CleaningStreambuf::int_type CleaningStreambuf::overflow(int_type c) {
  if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
  const char ch = traits_type::to_char_type(c);
  cleaner_.feed(std::string_view(&ch, 1), buffer_);
  if (ch == '\n' || buffer_.size() > 4096) sync();
  return c;
}

std::streamsize CleaningStreambuf::xsputn(const char* s, std::streamsize n) {
  cleaner_.feed(std::string_view(s, std::size_t(n)), buffer_);
  if (buffer_.size() > 4096 || std::string_view(s, std::size_t(n)).find('\n') != std::string_view::npos) sync();
  return n;
}

int CleaningStreambuf::sync() {
  if (!buffer_.empty()) {
    const auto written = target_->sputn(buffer_.data(), std::streamsize(buffer_.size()));
    buffer_.erase(0, std::size_t(std::max<std::streamsize>(written, 0)));
    if (!buffer_.empty()) return -1;
  }
  return target_->pubsync();
}

}  // namespace phongcheck
