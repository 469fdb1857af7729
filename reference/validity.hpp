// Validity oracle: exact orientation (CGAL, Epick) of every tet and of every corner tet of
// hexes, prisms and pyramids; degenerate 2D/1D cells; scaled-Jacobian quality per type.
#pragma once
#include "mesh/mesh_arrays.hpp"
#include "reference/verdict.hpp"

namespace nhmd::ref {

/// Sign convention: a corner tet (c; a, b, d) is positive when det(a-c, b-c, d-c) > 0, which
/// is CGAL::orientation(c, a, b, d) == POSITIVE and TetGen/Shewchuk orient3d(c, a, b, d) < 0.
/// Measures: "min_scaled_jacobian.<type>" for every 3D type present (1 for the ideal cell).
[[nodiscard]] Verdict check_validity(const MeshArrays& mesh);

/// CGAL's exact orientation of four points: +1, 0 or -1 (sign of det(b-a, c-a, d-a)).
[[nodiscard]] int cgal_orientation(const std::array<double, 3>& a, const std::array<double, 3>& b,
                                   const std::array<double, 3>& c, const std::array<double, 3>& d);

}  // namespace nhmd::ref
