// Strict, error-collecting reads from toml++ tables: every problem becomes a
// diagnostic at file:line, and an unknown key is an error naming the
// closest known key (a typo in a suite or manifest must not pass silently).
#pragma once

#include "harness/core/diagnostic.h"

#include <glm/glm.hpp>
#include <toml++/toml.h>

#include <filesystem>
#include <initializer_list>
#include <memory>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace phongcheck::toml_reader {

// What a TOML file of ours may weigh: every one is a few kilobytes.
inline constexpr std::uintmax_t kMaxTomlBytes = std::uintmax_t(1) << 20;

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[nodiscard]] std::shared_ptr<toml::table> parseFile(const std::filesystem::path& path);
  void error(const toml::node* where, const std::string& message);
  void allowOnly(const toml::table& table, const std::vector<std::string_view>& keys);
  void allowOnly(const toml::table& table, std::initializer_list<std::string_view> keys) {
    allowOnly(table, std::vector<std::string_view>(keys));
  }

  [[nodiscard]] std::string string(const toml::node* node, const std::string& fallback);
  [[nodiscard]] double number(const toml::node* node, double fallback);
  [[nodiscard]] glm::dvec3 vec3(const toml::node* node, const glm::dvec3& fallback);
  [[nodiscard]] std::pair<int, int> intPair(const toml::node* node, std::pair<int, int> fallback);
  [[nodiscard]] std::vector<std::string> strings(const toml::node* node);

  [[nodiscard]] const std::vector<Diagnostic>& errors() const { return errors_; }

 private:
  std::string file_;
  std::vector<Diagnostic> errors_;
};

}  // namespace phongcheck::toml_reader
