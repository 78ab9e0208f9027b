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

// 16 lower-case hex digits.
inline std::string HexId(std::uint64_t value) {
  char buffer[17];
  std::snprintf(buffer, sizeof(buffer), "%016llx", static_cast<unsigned long long>(value));
  return buffer;
}

}  // namespace aquasim
