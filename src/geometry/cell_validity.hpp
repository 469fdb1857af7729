// Whole-cell validity of linear 3D cells: is the Jacobian determinant of the cell's map from
// its reference cell positive everywhere, not only at the corners? For a tet the determinant
// is one constant (its orientation). For a hexahedron it is a tri-quadratic polynomial, for a
// prism linear on the triangle times quadratic along the height, for a pyramid (Gmsh's and
// Johnen-Remacle-Geuzaine's rational form, where it does not depend on the height) a
// bi-quadratic polynomial on the base square. Its Bezier (Bernstein) coefficients bound it:
// all positive -> valid; a corner coefficient (the value at a corner) <= 0 -> invalid;
// otherwise subdivide (de Casteljau at 1/2) and look again, up to kMaxSubdivisionDepth.
//
// Arithmetic: the corners by the exact orient3d of predicates.hpp; the coefficients and the
// subdivision first in floating point with a proved error bound per coefficient (valid for
// coordinates of magnitude 0 or in [2^-200, 2^200], where nothing can underflow or overflow),
// and where that does not decide, exactly in GMP integers (every double is an integer times a
// power of two). The prism is then decided in closed form (three quadratics in Bernstein form),
// the hexahedron and the pyramid by exact subdivision. Still undecided at the depth limit (the
// determinant touches 0 inside, or comes within 2^-depth of it) -> `undecided`: callers that
// need a yes/no (the insertion's guard) treat it as invalid.
//
// This file knows nhmd's node order (Gmsh's; see mesh/cell_type.hpp) through the reference
// coordinates of each node; tests/geometry/cell_validity_test.cpp pins it on the unit cells.
#pragma once
#include <cstdint>
#include <span>

#include "geometry/vec3.hpp"
#include "mesh/cell_type.hpp"

namespace nhmd::geo {

enum class CellValidity : std::uint8_t { valid, invalid, undecided };

/// Largest number of bisections of the parameter box along one path of the subdivision
/// (sub-boxes of side 2^-8 of the reference cell), and the most sub-boxes looked at per cell;
/// past either the verdict is `undecided`.
inline constexpr int kMaxSubdivisionDepth = 8;
inline constexpr int kMaxSubdivisionBoxes = 4096;

/// Whole-cell validity of a linear 3D cell in nhmd's node order (Gmsh's; see
/// src/mesh/cell_type.hpp): the Jacobian determinant positive over the whole cell.
/// nodes.size() == num_nodes(type), finite coordinates; type must be 3D (else
/// std::invalid_argument). A zero anywhere (a flat corner, a flat tet, a pyramid with its apex
/// in its base plane) is never `valid`.
[[nodiscard]] CellValidity whole_cell_validity(CellType type, std::span<const Vec3> nodes);

/// Verdict's rule: every corner tet positive (kept for `--validity corners`). Exact; never
/// `undecided`. Same preconditions.
[[nodiscard]] CellValidity corner_validity(CellType type, std::span<const Vec3> nodes);

/// A bound on the scaled Jacobian over the whole cell in Gmsh's minJ/maxJ sense: a lower bound
/// of min J divided by an upper bound of max J (both from Bezier coefficients, refined until
/// the lower bound is within 1e-4 * maxJ of a value J actually takes, or the depth limit).
/// 1 for an affine cell, <= 0 when the cell is invalid somewhere, -1 when J <= 0 everywhere.
/// Floating point: a measure for reports, not a verdict (use whole_cell_validity for that).
[[nodiscard]] double scaled_jacobian_bound(CellType type, std::span<const Vec3> nodes);

}  // namespace nhmd::geo
