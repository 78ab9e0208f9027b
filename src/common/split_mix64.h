// SplitMix64: a deterministic 64-bit generator, the same draws on every
// platform and standard library (unlike std::uniform_real_distribution);
// the sweep's random draws and a search's starts come from it.
#pragma once

#include <cstdint>

namespace aquasim {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t Next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
  // Uniform in [0, 1) of draw `d` (0-based) from `seed`, without the draws
  // before it: SplitMix64's state after d + 1 steps is seed + (d + 1)·γ.
  static double UniformAt(std::uint64_t seed, std::uint64_t d) {
    SplitMix64 generator(seed + d * 0x9e3779b97f4a7c15ull);
    return generator.Uniform();
  }
  // Uniform integer in [0, n).
  std::uint64_t Below(std::uint64_t n) {
    return static_cast<std::uint64_t>(Uniform() * static_cast<double>(n));
  }

 private:
  std::uint64_t state_;
};

}  // namespace aquasim
