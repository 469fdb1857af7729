// The generator tests' own checks of validity and conformity, written independently of
// src/mesh (own corner tables; faces and edges from the oracles' tables in
// reference/cell_tables.hpp, not src/mesh's descriptor(); own face matching by sorted node
// ids; double arithmetic with a relative threshold). Each returns "" if the mesh passes, else
// the first problem found.
#pragma once
#include <array>
#include <string>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::gen_test {

/// Every 3D cell: all corner determinants (and both diagonal splits of a pyramid) positive,
/// above 1e-9 times the cube of the cell's longest edge.
[[nodiscard]] std::string check_positive_cells(const MeshArrays& m);

/// 3D cells: each face (sorted node set) is on one cell, or on two with opposite orientation;
/// no triangle face lies inside a quad face of another cell.
[[nodiscard]] std::string check_conforming_volume(const MeshArrays& m);

/// Every boundary face of the 3D cells has all its nodes on one face of the box [lo, hi].
[[nodiscard]] std::string check_boundary_on_box(const MeshArrays& m, const std::array<double, 3>& lo,
                                                const std::array<double, 3>& hi);

/// Boundary faces of the 3D cells form a closed, consistently oriented surface: every edge of
/// them appears exactly once in each direction.
[[nodiscard]] std::string check_closed_boundary(const MeshArrays& m);

/// 2D cells only: every edge in two cells has opposite directions in them; edges in more
/// than two cells are allowed only if `max_cells_per_edge` says so.
[[nodiscard]] std::string check_surface(const MeshArrays& m, int max_cells_per_edge);

/// Closed oriented 2D shell: every edge exactly once in each direction, no isolated nodes.
[[nodiscard]] std::string check_closed_shell(const MeshArrays& m);

/// No node that no cell uses; no two cells with the same node set.
[[nodiscard]] std::string check_no_isolated_or_duplicate(const MeshArrays& m);

/// Sum of 3D cell volumes (outward face fans from face centroids, divergence theorem).
/// The same arrays: points bit for bit, cell types, offsets, connectivity and cell data (what a
/// generator's determinism and an option's effect are judged by).
[[nodiscard]] bool same_arrays(const MeshArrays& a, const MeshArrays& b);
[[nodiscard]] double volume_3d(const MeshArrays& m);
/// Volume enclosed by the 2D cells of a closed outward shell (divergence theorem).
[[nodiscard]] double enclosed_volume(const MeshArrays& m);

}  // namespace nhmd::gen_test
