// Seeded randomness for the generators: std::mt19937_64 (fully specified by the standard) and
// our own maps from its 64-bit outputs to doubles and ranges, so the same seed gives the same
// numbers (and the same bytes out) on every platform; std::*_distribution is not portable.
#pragma once
#include <cstdint>
#include <random>

namespace nhmd::gen {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1): the top 53 bits of one draw, times 2^-53 (exact, no rounding).
  [[nodiscard]] double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  [[nodiscard]] double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  /// Uniform integer in [0, n), n >= 1 (rejection sampling: no modulo bias).
  [[nodiscard]] std::uint64_t below(std::uint64_t n);
  [[nodiscard]] std::uint64_t bits() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

/// A 64-bit mix (splitmix64 finaliser): decorrelates seeds and hashes small keys.
[[nodiscard]] constexpr std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace nhmd::gen
