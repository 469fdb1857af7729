#include "generators/rng.hpp"

namespace nhmd::gen {

std::uint64_t Rng::below(std::uint64_t n) {
  if (n <= 1) return 0;
  // Accept draws below the largest multiple of n, then reduce: every residue equally likely.
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
  for (;;) {
    const std::uint64_t x = engine_();
    if (x < limit) return x % n;
  }
}

}  // namespace nhmd::gen
