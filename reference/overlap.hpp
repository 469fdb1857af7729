// Overlap oracle: no two cells' interiors intersect. 3D cells: candidate pairs from CGAL's
// box_intersection_d over cell boxes, then exact separating-plane tests (Epick face planes,
// Epeck edge-edge planes) on the cells and on their tets. 2D cells: exact triangle tests.
#pragma once
#include "mesh/mesh_arrays.hpp"
#include "reference/verdict.hpp"

namespace nhmd::ref {

/// A 3D cell is taken as the cone of its faces (quads split along the diagonal through the
/// smallest node id, as the neighbour splits it) from the centroid of its nodes; two cells
/// overlap if no plane separates them weakly (touching is allowed). So a cell entirely inside
/// another, a duplicated cell and crossing cells are found; cells that only touch, including
/// across unmerged coincident nodes or at hanging nodes, are not. 2D cells are tested against
/// 2D cells only (triangles sharing a vertex or an edge, by coordinates, may touch there only).
/// Violation kinds: cells_overlap, surface_cells_overlap.
[[nodiscard]] Verdict check_overlap(const MeshArrays& mesh);

}  // namespace nhmd::ref
