// Values of the output cell data "origin" written by nhmd insert. They MUST match the
// constants of reference/origin.hpp (the checker's copy: src/ may not include reference/).
#pragma once
#include <cstdint>

namespace nhmd::insert::origin {

inline constexpr std::int64_t target_kept = 0;      // a target cell, unchanged
inline constexpr std::int64_t target_modified = 1;  // a target cell whose nodes were moved (part 2)
inline constexpr std::int64_t tool = 2;             // a tool cell, bit-exact
inline constexpr std::int64_t filler = 3;           // made to fill the gap

}  // namespace nhmd::insert::origin
