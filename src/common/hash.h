// Stable 64-bit FNV-1a hash, for run ids derived from resolved parameters.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace aquasim {

inline std::uint64_t Fnv1a64(std::string_view text) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ull;
  }
  return hash;
}

// FNV-1a over bytes given piece by piece (the same value as Fnv1a64 of
// their concatenation).
class Fnv1a64Stream {
 public:
  void Add(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      hash_ ^= bytes[i];
      hash_ *= 1099511628211ull;
    }
  }
  void Add(std::string_view text) { Add(text.data(), text.size()); }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ull;
};

// 16 lower-case hex digits.
inline std::string HexId(std::uint64_t value) {
  char buffer[17];
  std::snprintf(buffer, sizeof(buffer), "%016llx", static_cast<unsigned long long>(value));
  return buffer;
}

}  // namespace aquasim
