#include "harness/suite/toml_reader.h"

#include "harness/bind/quantity.h"

#include <algorithm>

namespace phongcheck::toml_reader {

std::shared_ptr<toml::table> Reader::parseFile(const std::filesystem::path& path) {
  // A manifest or ladder is a few kilobytes; an 82 MB one was parsed for
  // 28 s and then called a timeout.
  std::error_code ec;
  if (const auto size = std::filesystem::file_size(path, ec); !ec && size > kMaxTomlBytes) {
    errors_.push_back({file_, 0, 0, Severity::Error,
                       "larger than " + std::to_string(kMaxTomlBytes >> 20) + " MiB (" + std::to_string(size) + " bytes); that is no manifest",
                       "phongcheck"});
    return nullptr;
  }
  try {
    return std::make_shared<toml::table>(toml::parse_file(path.string()));
  } catch (const toml::parse_error& e) {
    errors_.push_back({file_, int(e.source().begin.line), int(e.source().begin.column), Severity::Error,
                       std::string(e.description()), "phongcheck"});
    return nullptr;
  }
}

void Reader::error(const toml::node* where, const std::string& message) {
  const int line = where ? int(where->source().begin.line) : 0;
  const int column = where ? int(where->source().begin.column) : 0;
  errors_.push_back({file_, line, column, Severity::Error, message, "phongcheck"});
}

void Reader::allowOnly(const toml::table& table, const std::vector<std::string_view>& keys) {
  std::vector<std::string> known(keys.begin(), keys.end());
  for (const auto& [key, node] : table) {
    if (std::find(keys.begin(), keys.end(), key.str()) != keys.end()) continue;
    const auto guesses = closestNames(key.str(), known, 1);
    errors_.push_back({file_, int(key.source().begin.line), int(key.source().begin.column), Severity::Error,
                       "unknown key '" + std::string(key.str()) + "'" +
                           (guesses.empty() ? "" : " (did you mean '" + guesses.front() + "'?)"),
                       "phongcheck"});
  }
}

std::string Reader::string(const toml::node* node, const std::string& fallback) {
  if (!node) return fallback;
  if (const auto* s = node->as_string()) return s->get();
  error(node, "expected a string");
  return fallback;
}


double Reader::number(const toml::node* node, double fallback) {
  if (!node) return fallback;
  if (const auto* i = node->as_integer()) return double(i->get());
  if (const auto* f = node->as_floating_point()) return f->get();
  error(node, "expected a number");
  return fallback;
}

glm::dvec3 Reader::vec3(const toml::node* node, const glm::dvec3& fallback) {
  if (!node) return fallback;
  const auto* a = node->as_array();
  if (!a || a->size() != 3) {
    error(node, "expected three numbers, like [0.0, 0.2, 0.1]");
    return fallback;
  }
  glm::dvec3 v;
  for (int i = 0; i < 3; ++i) v[i] = number(a->get(std::size_t(i)), fallback[i]);
  return v;
}

std::pair<int, int> Reader::intPair(const toml::node* node, std::pair<int, int> fallback) {
  const auto* a = node ? node->as_array() : nullptr;
  if (!a || a->size() != 2 || !a->get(0)->is_integer() || !a->get(1)->is_integer()) {
    if (node) error(node, "expected two whole numbers, like [256, 256]");
    return fallback;
  }
  return {int(a->get(0)->as_integer()->get()), int(a->get(1)->as_integer()->get())};
}

std::vector<std::string> Reader::strings(const toml::node* node) {
  std::vector<std::string> out;
  if (!node) return out;
  const auto* a = node->as_array();
  if (!a) {
    error(node, "expected a list of strings");
    return out;
  }
  for (const auto& item : *a) {
    if (const auto* s = item.as_string()) out.push_back(s->get());
    else error(&item, "expected a string");
  }
  return out;
}

}  // namespace phongcheck::toml_reader
