#include "harness/source/js_scan.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <utility>

namespace phongcheck {
namespace {

bool isPunctuator(const JsLexer& lex, const JsToken& t, std::string_view p) {
  return t.kind == JsTokenKind::Punctuator && lex.text(t) == p;
}

bool isWord(const JsLexer& lex, const JsToken& t, std::string_view w) {
  return t.kind == JsTokenKind::Identifier && lex.text(t) == w;
}

bool identifier(std::string_view s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (const char c : s)
    if (!isJsIdentifierChar(c)) return false;
  return true;
}

// The owner the identifier `t` introduces — "function OWNER", "class
// OWNER", "OWNER = function" — and where its definition starts.
struct OwnerNamed {
  std::string name;
  std::size_t start = 0;
};
std::optional<OwnerNamed> ownerIntroduced(const JsLexer& lex, const JsToken& before, const JsToken& previous, const JsToken& t) {
  if (t.kind != JsTokenKind::Identifier) return std::nullopt;
  if (isWord(lex, previous, "function") || isWord(lex, previous, "class")) return OwnerNamed{std::string(lex.text(t)), previous.begin};
  if (lex.text(t) == "function" && isPunctuator(lex, previous, "=") && before.kind == JsTokenKind::Identifier)
    return OwnerNamed{std::string(lex.text(before)), before.begin};
  return std::nullopt;
}

// Where each owner's body begins: its first definition. Occurrences count from there.
std::map<std::string, std::size_t, std::less<>> ownerStarts(std::string_view text) {
  std::map<std::string, std::size_t, std::less<>> starts;
  JsLexer lex(text);
  JsToken before, previous;
  for (JsToken t = lex.next(); t.kind != JsTokenKind::End; before = previous, previous = t, t = lex.next())
    if (const auto owner = ownerIntroduced(lex, before, previous, t)) starts.try_emplace(owner->name, owner->start);
  return starts;
}

std::size_t startOf(const std::map<std::string, std::size_t, std::less<>>& starts, const std::string& owner) {
  const auto it = owner.empty() ? starts.end() : starts.find(owner);
  return it == starts.end() ? 0 : it->second;
}

bool assigns(const JsLexer& lex) {
  const JsToken t = lex.peek();
  return isPunctuator(lex, t, "=") || isPunctuator(lex, t, ":");
}

// Words before "(" that open no call.
bool keyword(std::string_view w) {
  static const std::set<std::string_view> words{"if", "for", "while", "switch", "catch", "with", "return", "typeof", "void", "function", "in", "of"};
  return words.count(w) > 0;
}

// Leaves `lex` after the `occurrence`-th "NAME =" or "NAME:" at or after `from`.
bool findAssignment(JsLexer& lex, const JsSelector& sel, std::size_t from) {
  int seen = 0;
  for (JsToken t = lex.next(); t.kind != JsTokenKind::End; t = lex.next()) {
    if (t.kind != JsTokenKind::Identifier || t.begin < from || lex.text(t) != sel.name || !assigns(lex)) continue;
    if (++seen == sel.occurrence) {
      lex.next();  // = or :
      return true;
    }
  }
  return false;
}

// Which of a call's string arguments is its shader: one holding a `void main`, the longest of those.
bool ranksAbove(const std::string& a, const std::string& b) {
  const bool aMain = a.find("void main") != std::string::npos, bMain = b.find("void main") != std::string::npos;
  return aMain != bMain ? aMain : a.size() > b.size();
}

// How many of the sorted positions `at` lie at or after `from`.
int countFrom(const std::vector<std::size_t>& at, std::size_t from) {
  return int(at.end() - std::lower_bound(at.begin(), at.end(), from));
}

}  // namespace

std::optional<int> occurrenceOf(std::string_view digits) {
  if (digits.empty() || digits.size() > 6) return std::nullopt;
  int n = 0;
  for (const char c : digits) {
    if (c < '0' || c > '9') return std::nullopt;
    n = n * 10 + (c - '0');
  }
  if (n < 1 || n > kMaxOccurrence) return std::nullopt;
  return n;
}

std::optional<JsSelector> parseJsSelector(std::string_view text) {
  JsSelector s;
  if (const auto hash = text.find('#'); hash != std::string_view::npos) {
    const auto n = occurrenceOf(text.substr(hash + 1));
    if (!n) return std::nullopt;
    s.occurrence = *n;
    text = text.substr(0, hash);
  }
  if (text.size() > 2 && text.substr(text.size() - 2) == "()") {
    s.kind = JsSelector::Kind::Call;
    s.name = std::string(text.substr(0, text.size() - 2));
    if (!identifier(s.name)) return std::nullopt;
    return s;
  }
  if (const auto dot = text.find('.'); dot != std::string_view::npos) {
    s.owner = std::string(text.substr(0, dot));
    text = text.substr(dot + 1);
    if (!identifier(s.owner)) return std::nullopt;
  }
  if (!identifier(text)) return std::nullopt;
  s.name = std::string(text);
  if (s.name == "return") {
    if (s.owner.empty()) return std::nullopt;
    s.kind = JsSelector::Kind::Return;
  }
  return s;
}

std::string selectorText(const JsSelector& s) {
  const std::string n = "#" + std::to_string(s.occurrence);
  if (s.kind == JsSelector::Kind::Call) return s.name + "()" + n;
  return (s.owner.empty() ? "" : s.owner + ".") + s.name + (s.occurrence > 1 ? n : "");
}

std::vector<JsValue> scanJsValues(std::string_view text, const std::string& file) {
  std::vector<JsValue> out;
  const auto starts = ownerStarts(text);
  std::map<std::string, std::vector<std::size_t>> assignmentsAt;  // where each name is assigned, in order
  std::vector<std::size_t> returnsAt;
  std::map<std::string, int> callsWithStrings;
  // Open brackets: a { that opens an owner's body carries its name; a ( that opens a call, its callee.
  struct Open {
    char bracket;
    std::string owner, callee;
    std::optional<JsValue> longest;  // a call's string argument that ranks first (ranksAbove)
  };
  std::vector<Open> open;
  std::string pendingOwner;  // named by function NAME / class NAME, until its body's {
  auto ownerAt = [&] {
    for (auto it = open.rbegin(); it != open.rend(); ++it)
      if (!it->owner.empty()) return it->owner;
    return std::string();
  };
  JsLexer lex(text);
  JsToken before, previous;
  while (true) {
    const JsLexer beforeToken = lex;
    const JsToken t = lex.next();
    if (t.kind == JsTokenKind::End) break;
    const std::string_view word = t.kind == JsTokenKind::Identifier ? lex.text(t) : std::string_view();
    const bool argumentStart = (isPunctuator(lex, previous, "(") || isPunctuator(lex, previous, ",")) && !open.empty() &&
                               open.back().bracket == '(' && !open.back().callee.empty();
    if (argumentStart && (t.kind == JsTokenKind::String || t.kind == JsTokenKind::Template || isPunctuator(lex, t, "["))) {
      JsLexer probe = beforeToken;
      JsValue v{{JsSelector::Kind::Call, "", open.back().callee, 0}, "", t.line, readJsStrings(probe, text, file)};
      if (!v.strings.failed()) {
        auto& longest = open.back().longest;
        if (!longest || ranksAbove(v.strings.text, longest->strings.text)) longest = std::move(v);
        lex = probe;
        before = previous = JsToken{};
        continue;
      }
    }
    if (t.kind == JsTokenKind::Punctuator) {
      const std::string_view p = lex.text(t);
      if (p == "{") {
        open.push_back({'{', std::exchange(pendingOwner, {}), {}, {}});
      } else if (p == "(" ) {
        const bool call = previous.kind == JsTokenKind::Identifier && !keyword(lex.text(previous)) && !isWord(lex, before, "function");
        open.push_back({'(', {}, call ? std::string(lex.text(previous)) : std::string(), {}});
      } else if (p == "[") {
        open.push_back({'[', {}, {}, {}});
      } else if (p == "}" || p == ")" || p == "]") {
        const char opener = p == "}" ? '{' : p == ")" ? '(' : '[';
        // An unbalanced closer (broken script) closes nothing.
        if (!open.empty() && open.back().bracket == opener) {
          if (open.back().longest) {
            JsValue v = std::move(*open.back().longest);
            v.selector.occurrence = ++callsWithStrings[v.selector.name];
            out.push_back(std::move(v));
          }
          open.pop_back();
        }
      }
    } else if (!word.empty()) {
      if (const auto owner = ownerIntroduced(lex, before, previous, t)) pendingOwner = owner->name;
      const bool isReturn = word == "return", isAssignment = !isReturn && assigns(lex);
      if (isReturn || isAssignment) {
        const std::string owner = ownerAt();
        JsLexer probe = lex;
        if (isAssignment) probe.next();  // = or :
        const int line = probe.peek().line;
        auto strings = readJsStrings(probe, text, file);
        const std::size_t from = startOf(starts, owner);
        JsSelector sel{isReturn ? JsSelector::Kind::Return : JsSelector::Kind::Assignment, owner, std::string(word), 0};
        auto& at = isReturn ? returnsAt : assignmentsAt[sel.name];
        at.push_back(t.begin);
        sel.occurrence = countFrom(at, from);
        const bool nameable = !isReturn || !owner.empty();  // a return is named by its function
        const bool read = !strings.failed();
        if (nameable) out.push_back({sel, isReturn ? std::string() : owner, line, std::move(strings)});
        if (read) {
          lex = probe;
          before = previous = JsToken{};  // the value's last token names no owner and opens no call
          continue;
        }
      }
    }
    before = previous;
    previous = t;
  }
  return out;
}

JsStrings jsValueOf(std::string_view text, const std::string& file, const JsSelector& sel) {
  auto missing = [](std::string why, int line = 0) {
    JsStrings none;
    none.error = std::move(why);
    none.errorLine = line;
    return none;
  };
  if (sel.kind == JsSelector::Kind::Assignment) {
    // Read directly: an assignment needs no scan of the whole script.
    std::size_t from = 0;
    if (!sel.owner.empty()) {
      const auto starts = ownerStarts(text);
      const auto start = starts.find(sel.owner);
      if (start == starts.end()) return missing("no function or class named '" + sel.owner + "'");
      from = start->second;
    }
    JsLexer lex(text);
    if (!findAssignment(lex, sel, from)) {
      if (!lex.error().empty()) return missing(lex.error() + "; the script cannot be read past it", lex.errorLine());
      return missing("no assignment to '" + selectorText(sel) + "' (looked for " + sel.name + " = … or " + sel.name + ": …" +
                     (sel.owner.empty() ? "" : " after " + sel.owner) + ")");
    }
    return readJsStrings(lex, text, file);
  }
  const std::string wanted = selectorText(sel);
  for (auto& v : scanJsValues(text, file))
    if (selectorText(v.selector) == wanted) return std::move(v.strings);
  return missing(sel.kind == JsSelector::Kind::Call
                     ? "no call number " + std::to_string(sel.occurrence) + " to " + sel.name + "(…) with a string argument"
                     : "no return number " + std::to_string(sel.occurrence) + " of string literals in function " + sel.owner);
}

}  // namespace phongcheck
