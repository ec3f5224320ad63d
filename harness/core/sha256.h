// SHA-256 (FIPS 180-4), for cache keys that no submission can forge: a
// result is reused only for input whose digest equals the one it was
// computed from. Not for anything secret.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace phongcheck {

class Sha256 {
 public:
  Sha256();
  Sha256& add(std::string_view bytes);
  // A length-prefixed field: ("ab","c") and ("a","bc") give different digests.
  Sha256& field(std::string_view bytes);
  // The digest as 64 lowercase hex digits; the object is spent after it.
  [[nodiscard]] std::string hex();

 private:
  void block(const unsigned char* p);
  std::array<std::uint32_t, 8> state_;
  std::array<unsigned char, 64> pending_{};
  std::size_t pendingSize_ = 0;
  std::uint64_t totalBytes_ = 0;
};

[[nodiscard]] inline std::string sha256Hex(std::string_view bytes) { return Sha256().add(bytes).hex(); }

}  // namespace phongcheck
