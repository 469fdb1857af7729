// Overlap oracle: no two cells' interiors intersect, for cells of every dimension. Candidate
// pairs from CGAL's box_intersection_d over cell boxes, then exact proper-separation tests
// (Epick orientations behind a semi-static filter; Epeck on uncertain edge-edge planes).
#pragma once
#include <cstddef>
#include <utility>
#include <vector>

#include "mesh/mesh_arrays.hpp"
#include "reference/verdict.hpp"

namespace nhmd::ref {

/// The rule: two cells overlap when their relative interiors intersect (the open solid of a 3D
/// cell, the open surface of a 2D cell, the open segment of a line). Each cell is a closed
/// piecewise-linear set:
/// - a 3D cell is the cone of its faces from the centroid of its nodes (quad faces split along
///   the diagonal through the smallest node id, as the neighbour splits them); a tet is itself;
/// - a quad is its two triangles along the diagonal through its smallest node id;
/// - a triangle and a line are themselves.
/// So a cell entirely inside another, a duplicated cell (of any dimension), crossing cells, a
/// triangle piercing a tet, a quad inside a hex, a line through a tet, two crossing triangles,
/// two crossing lines are found; cells that only touch are not: neighbours sharing a face, edge
/// or node (by id or only by coordinates), a triangle lying on a face of a 3D cell (the mesh's
/// own boundary cells, as Gmsh writes them, or a tool shell face on a cell face), a line on an
/// edge or a face, a cell ending on another's face (a hanging node: the conformity oracle's
/// business). Degenerate pieces (zero-length, zero-area, flat cone tets) are skipped: the
/// validity oracle reports such cells. Pairs are decided on up to two threads.
/// Violation kinds: cells_overlap (two 3D cells), cell_crosses_volume (a 1D/2D cell and a 3D
/// cell), surface_cells_overlap (two 1D/2D cells). Tally: candidate_pairs.
[[nodiscard]] Verdict check_overlap(const MeshArrays& mesh, std::size_t max_offenders = default_max_offenders);

/// Whether cells a and b of m overlap by the rule above (false for a == b).
[[nodiscard]] bool cells_overlap(const MeshArrays& m, std::size_t a, std::size_t b);

/// All overlapping pairs (a < b), sorted. With `side` (one entry per cell, 1 or 2), only pairs
/// of a side-1 cell and a side-2 cell are tested (cells with any other value are left out).
[[nodiscard]] std::vector<std::pair<std::size_t, std::size_t>> overlapping_pairs(
    const MeshArrays& m, const std::vector<char>* side = nullptr, std::size_t* candidates = nullptr);

}  // namespace nhmd::ref
