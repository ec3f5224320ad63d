#include "harness/source/html_scan.h"

#include <array>
#include <cctype>

namespace phongcheck {
namespace {

// Elements whose content is text up to their end tag (HTML5 §13.2.5).
constexpr std::array<std::string_view, 8> kRawText = {"script", "style", "textarea", "title", "xmp", "iframe", "noembed", "noframes"};

char lower(char c) { return char(std::tolower(static_cast<unsigned char>(c))); }
bool space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }
bool letter(char c) { return std::isalpha(static_cast<unsigned char>(c)); }

class Scanner {
 public:
  explicit Scanner(std::string_view html) : s_(html) {}

  std::vector<HtmlScript> scripts() {
    std::vector<HtmlScript> out;
    while (!done()) {
      if (peek() != '<') {
        advance();
        continue;
      }
      if (startsWith("<!--")) comment();
      else if (startsWith("<!") || startsWith("<?")) skipPast('>');  // doctype, bogus comment
      else if (peek(1) == '/' && letter(peek(2))) skipPast('>');       // an end tag out of place
      else if (letter(peek(1))) startTag(out);
      else advance();
    }
    return out;
  }

 private:
  [[nodiscard]] bool done() const { return i_ >= s_.size(); }
  [[nodiscard]] char peek(std::size_t ahead = 0) const { return i_ + ahead < s_.size() ? s_[i_ + ahead] : '\0'; }
  [[nodiscard]] bool startsWith(std::string_view w) const { return s_.compare(i_, w.size(), w) == 0; }
  void advance() {
    if (s_[i_++] == '\n') ++line_, column_ = 1;
    else ++column_;
  }
  void skipPast(char c) {
    while (!done() && peek() != c) advance();
    if (!done()) advance();
  }

  // <!-- … -->, where <!--> and <!---> close at once; unclosed runs to the end.
  void comment() {
    for (int k = 0; k < 4; ++k) advance();
    if (peek() == '>') return advance();
    if (peek() == '-' && peek(1) == '>') return advance(), advance();
    while (!done() && !startsWith("-->")) advance();
    for (int k = 0; k < 3 && !done(); ++k) advance();
  }

  std::string name() {
    std::string n;
    while (!done() && !space(peek()) && peek() != '/' && peek() != '>' && peek() != '=') {
      n += lower(peek());
      advance();
    }
    return n;
  }

  void startTag(std::vector<HtmlScript>& out) {
    HtmlScript script;
    script.tagLine = line_;
    advance();  // <
    const std::string tag = name();
    while (!done() && peek() != '>') {
      if (space(peek()) || peek() == '/') {
        advance();
        continue;
      }
      const std::string attribute = name();
      if (attribute.empty()) {  // a stray '=': skip it
        advance();
        continue;
      }
      while (!done() && space(peek())) advance();
      std::string value;
      if (peek() == '=') {
        advance();
        while (!done() && space(peek())) advance();
        if (peek() == '"' || peek() == '\'') {
          const char quote = peek();
          advance();
          while (!done() && peek() != quote) value += peek(), advance();
          if (!done()) advance();
        } else {
          while (!done() && !space(peek()) && peek() != '>') value += peek(), advance();
        }
      }
      script.attributes.try_emplace(attribute, value);  // the first of a repeated attribute wins
    }
    if (!done()) advance();  // >
    bool raw = false;
    for (const auto r : kRawText) raw = raw || tag == r;
    if (!raw) return;
    script.textBegin = i_, script.textLine = line_, script.textColumn = column_;
    script.closed = skipToEndTag(tag);
    script.textEnd = script.closed ? endTagAt_ : s_.size();
    if (tag == "script") out.push_back(std::move(script));
  }

  // To </tag (any case) followed by white space, / or >; past its >.
  bool skipToEndTag(const std::string& tag) {
    while (!done()) {
      if (peek() == '<' && peek(1) == '/') {
        bool match = true;
        for (std::size_t k = 0; k < tag.size() && match; ++k) match = lower(peek(2 + k)) == tag[k];
        const char after = peek(2 + tag.size());
        if (match && (space(after) || after == '/' || after == '>' || i_ + 2 + tag.size() >= s_.size())) {
          endTagAt_ = i_;
          skipPast('>');
          return true;
        }
      }
      advance();
    }
    return false;
  }

  std::string_view s_;
  std::size_t i_ = 0, endTagAt_ = 0;
  int line_ = 1, column_ = 1;
};

}  // namespace

std::vector<HtmlScript> scriptsOf(std::string_view html) { return Scanner(html).scripts(); }

}  // namespace phongcheck
