// Validity oracle: exact orientation (CGAL, Epick) of every tet and of every corner tet of
// hexes, prisms and pyramids (Verdict's rule); by default also the whole cell of every hex,
// prism and pyramid (whole_cell.hpp: the Jacobian positive everywhere, not only at the
// corners); degenerate 2D/1D cells; scaled-Jacobian quality per type.
#pragma once
#include "mesh/mesh_arrays.hpp"
#include "reference/verdict.hpp"

namespace nhmd::ref {

/// Sign convention: a corner tet (c; a, b, d) is positive when det(a-c, b-c, d-c) > 0, which
/// is CGAL::orientation(c, a, b, d) == POSITIVE and TetGen/Shewchuk orient3d(c, a, b, d) < 0.
/// Measures: "min_scaled_jacobian.<type>" for every 3D type present (Verdict's corner value, 1
/// for the ideal cell) and, under the whole-cell rule, "min_jacobian_ratio.<type>" (Gmsh's
/// minJ/maxJ over the whole cell; tets 1, or <= 0 when inverted).
/// Rules: `corners` (Verdict: every corner tet positive) or `whole_cell` (also J > 0 inside:
/// a cell folded inside is a "negative_jacobian" violation; one the subdivision cannot decide
/// is counted as "undecided_cells" in the tallies and named in a "warning:" note, not a
/// violation).
enum class ValidityRule { whole_cell, corners };
[[nodiscard]] Verdict check_validity(const MeshArrays& mesh, ValidityRule rule = ValidityRule::whole_cell,
                                     std::size_t max_offenders = default_max_offenders);

/// CGAL's exact orientation of four points: +1, 0 or -1 (sign of det(b-a, c-a, d-a)).
[[nodiscard]] int cgal_orientation(const std::array<double, 3>& a, const std::array<double, 3>& b,
                                   const std::array<double, 3>& c, const std::array<double, 3>& d);

}  // namespace nhmd::ref
