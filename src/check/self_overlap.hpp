// Improper intersections among the triangles and segments of one numbering (geometry/
// overlap.hpp, exact): two simplices that belong to different owners (cells, or surface
// triangles) must meet only in what their shared node ids span. A box tree gives the
// candidates. Used for the tool's closed surface (it must not intersect itself) and the
// target's 2D cells and lines (they must not overlap each other).
#pragma once
#include <utility>
#include <vector>

#include "geometry/overlap.hpp"
#include "mesh/index.hpp"

namespace nhmd::check {

struct OwnedSimplex {
  geo::IdSimplex s;
  index_t owner = 0;  // simplices of one owner are not tested against each other
};

/// The owner pairs (a < b, ascending, each once) with an improper intersection between one of
/// a's and one of b's simplices. Degenerate simplices are skipped (cell_checks reports them).
/// `threads` (0: the hardware's) only splits the work: the result does not depend on it.
[[nodiscard]] std::vector<std::pair<index_t, index_t>> improper_pairs(const std::vector<OwnedSimplex>& simplices,
                                                                      unsigned threads = 1);

}  // namespace nhmd::check
