// Exact division of a 32-bit index by a small constant (the nodes per cell type, 2..8) as one
// 32x32->64-bit multiply and a shift (Granlund & Montgomery 1994): floor(r / d) =
// (r * magic) >> shift for every 32-bit r when 2^shift <= magic * d <= 2^shift + 2^(shift - 32).
// One `imul`, and vectorisable (pmuludq), unlike a division or a 64x64->128-bit multiply.
#pragma once
#include <cstdint>

namespace nhmd {

struct Divider {
  std::uint32_t magic = 1;
  std::uint8_t shift = 0;

  /// A power of two: magic 1 and its log2. Otherwise the smallest shift >= 32 whose rounded-up
  /// magic fits 32 bits and meets the bound.
  static constexpr Divider make(std::uint32_t d) {
    if (d != 0 && (d & (d - 1)) == 0) {
      std::uint8_t s = 0;
      while ((std::uint32_t{1} << s) != d) ++s;
      return {1, s};
    }
    for (int s = 32; s < 64; ++s) {
      const std::uint64_t two_s = std::uint64_t{1} << s;
      const std::uint64_t m = (two_s + d - 1) / d;
      if (m > 0xffffffffu) break;
      if (m * d - two_s <= (std::uint64_t{1} << (s - 32))) return {static_cast<std::uint32_t>(m), static_cast<std::uint8_t>(s)};
    }
    return {0, 0};  // no 32-bit magic (7 is the one such d <= 8; no cell type has 7 nodes)
  }
  [[nodiscard]] constexpr std::uint32_t operator()(std::uint32_t r) const {
    return static_cast<std::uint32_t>((static_cast<std::uint64_t>(r) * magic) >> shift);
  }
  [[nodiscard]] constexpr bool valid() const { return magic != 0; }
};

static_assert(Divider::make(1).valid() && Divider::make(2).valid() && Divider::make(3).valid() &&
              Divider::make(4).valid() && Divider::make(5).valid() && Divider::make(6).valid() &&
              Divider::make(8).valid());
static_assert(Divider::make(6)(0xffffffffu) == 0xffffffffu / 6 && Divider::make(5)(0xfffffffeu) == 0xfffffffeu / 5 &&
              Divider::make(3)(0xfffffffdu) == 0xfffffffdu / 3 && Divider::make(8)(0xffffffffu) == 0xffffffffu / 8);

}  // namespace nhmd
