// Values of the "origin" cell data an insertion writes on its output, so that the insertion
// oracle (insertion.hpp) knows which cells filled the gap. Insertion code: use these constants.
#pragma once
#include <cstdint>

namespace nhmd::ref::origin {

inline constexpr const char* cell_data_name = "origin";
inline constexpr std::int64_t target_kept = 0;      // a target cell copied unchanged
inline constexpr std::int64_t target_modified = 1;  // a target cell that was changed
inline constexpr std::int64_t tool = 2;             // a tool cell (kept bit for bit)
inline constexpr std::int64_t filler = 3;           // a cell made to fill the gap

}  // namespace nhmd::ref::origin
