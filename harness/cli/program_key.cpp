#include "harness/cli/program_key.h"

#include <fstream>
#include <sstream>

namespace phongcheck {

const std::string& SourceBytes::of(const SourceRef& ref) {
  namespace fs = std::filesystem;
  auto [it, added] = bytes_.try_emplace(ref.file);
  if (!added) return it->second;
  constexpr std::uintmax_t kLargest = std::uintmax_t(16) << 20;
  std::error_code ec;
  const auto size = fs::file_size(ref.file, ec);
  if (ec || size > kLargest) return it->second = "\x01unread " + ref.file.string();
  std::ifstream in(ref.file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) return it->second = "\x01unread " + ref.file.string();
  return it->second = text.str();
}

std::string programKey(const PlannedStep& p, SourceBytes& bytes) {
  // Every field length-prefixed: no two different steps can spell the same key.
  std::string key;
  auto put = [&key](std::string_view field) { key.append(std::to_string(field.size())).append(":").append(field); };
  put(p.spec->id);
  put(p.options.strict ? "strict" : "canvas");
  put(p.options.manifestName);
  for (const SourceRef* ref : {&p.sources.vertex, &p.sources.fragment})
    for (const std::string* field : {&bytes.of(*ref), &ref->selector, &ref->shown, &ref->shownFile}) put(*field);
  // Each list starts with its length.
  put(std::to_string(p.sources.defines.size()));
  for (const auto& d : p.sources.defines) put(d.name), put(d.value);
  put(p.sources.webgl.key());
  put(std::to_string(p.options.bindings.size()));
  for (const auto& [name, quantity] : p.options.bindings) put(name), put(quantity);
  put(std::to_string(p.options.sharedBindings.size()));
  for (const auto& [name, quantity] : p.options.sharedBindings) put(name), put(quantity);
  put(std::to_string(p.options.constants.size()));
  for (const auto& [name, values] : p.options.constants) {
    put(name);
    std::ostringstream list;
    list.precision(17);
    for (double v : values) list << v << ',';
    put(list.str());
  }
  return key;
}

}  // namespace phongcheck
