// The reference's own whole-cell validity of one hexahedron, prism or pyramid, written without
// src/geometry: the Jacobian determinant sampled at the Lagrange points of its degree (exactly,
// from the shape functions' derivatives), turned into Bezier coefficients (as Gmsh's
// JacobianBasis does), and subdivided by de Casteljau. Certified by CGAL's interval arithmetic
// first, then exact in CGAL::Exact_rational where the intervals do not decide.
// Node order: Gmsh's (nhmd's internal order); the pyramid is Gmsh's rational one.
#pragma once
#include <array>
#include <cmath>
#include <span>
#include <utility>

#include "mesh/cell_type.hpp"

namespace nhmd::ref {

enum class WholeCell { valid, invalid, undecided };

/// Depth and box limits of the reference subdivision (deeper than src's, on purpose: the oracle
/// may decide where the fast check says `undecided`, never the other way round).
inline constexpr int whole_cell_max_depth = 10;
inline constexpr int whole_cell_max_boxes = 8192;

/// J > 0 over the whole cell of type hexahedron, prism or pyramid (nodes.size() its node
/// count). Corners are included: a cell with a corner J <= 0 is invalid.
[[nodiscard]] WholeCell whole_cell_validity(CellType type, std::span<const std::array<double, 3>> nodes);

/// min J / max J over the cell (lower and upper bounds from the Bezier coefficients, refined
/// around the extremes to 1e-4 of max |J|), floating point: a measure, Gmsh's minJ/maxJ sense.
/// Refining only raises the ratio, so when the unrefined ratio is already >= `no_refine_above`
/// that one is returned: callers that want the minimum over many cells pass the minimum so far.
[[nodiscard]] double jacobian_ratio(CellType type, std::span<const std::array<double, 3>> nodes,
                                    double no_refine_above = INFINITY);

/// Both at once, from one interval evaluation (the ratio from the intervals' midpoints): what
/// check_validity calls. The ratio is refined as jacobian_ratio does, always for a cell that is
/// not valid.
[[nodiscard]] std::pair<WholeCell, double> whole_cell_validity_and_ratio(
    CellType type, std::span<const std::array<double, 3>> nodes, double no_refine_above = INFINITY);

}  // namespace nhmd::ref
