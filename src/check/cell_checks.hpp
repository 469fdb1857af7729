// Cell-by-cell validity of an input (input_check.hpp): repeated node ids; 3D cells valid over
// the whole cell (geometry/cell_validity.hpp, exact; `undecided` counts as invalid) and
// star-shaped from their centroid; no degenerate 2D cells (a triangle with collinear corners,
// a quad with three consecutive corners collinear) and no zero-length lines.
#pragma once
#include "check/input_check.hpp"

namespace nhmd::check {

/// Adds one problem per offending cell of `m` to `out`.
void check_cells(const MeshArrays& m, InputCheck& out);

}  // namespace nhmd::check
