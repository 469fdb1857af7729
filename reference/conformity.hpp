// Conformity oracle: faces of 3D cells matched by sorted node ids (at most two cells, opposite
// orientation, a quad never met by triangles); hanging nodes and coincident unmerged nodes
// (exact CGAL predicates, uniform node grid); for surfaces, edge sharing and non-manifold edges.
#pragma once
#include "mesh/mesh_arrays.hpp"
#include "reference/verdict.hpp"

namespace nhmd::ref {

/// Violation kinds: face_shared_by_more_than_two, face_same_orientation, quad_met_by_triangles,
/// hanging_node, coincident_nodes, surface_orientation_inconsistent (two 2D cells of a closed
/// surface, the 2D cells connected across manifold edges with every edge used an even number of
/// times, traverse their manifold edge in the same direction: README "Orientation"; judged by
/// this file's own code, not src/mesh/surface_orientation.cpp; 2D cells on faces of 3D cells,
/// boundary labels, and duplicated 2D cells are exempt). Tallies (integer counts, not
/// violations): boundary_faces, interior_faces, surface_boundary_edges, surface_manifold_edges,
/// surface_non_manifold_edges, surface_inconsistent_edges (manifold edges whose two 2D cells
/// traverse it alike, on open sheets too), surface_inconsistent_edges_closed (those on a closed
/// surface: the violations).
/// same_orientation_faces_of_invalid_cells: faces listed the same way by two cells one of which
/// has a corner tet that is not positive (the validity oracle's violation, not counted again).
/// Warnings (Verdict::warnings, not violations): isolated_node, with the tally isolated_nodes
/// (isolated_nodes.hpp).
/// `tolerance` (absolute, >= 0): 0 (the default) finds coincident nodes by exactly equal
/// coordinates; D > 0 also reports used nodes at most D apart (Euclidean, floating point) as
/// coincident_nodes, grouped transitively, and no longer as hanging on each other's edges or
/// faces (README "Tolerance"); measure `tolerance` then says which D was used.
[[nodiscard]] Verdict check_conformity(const MeshArrays& mesh, std::size_t max_offenders = default_max_offenders,
                                       double tolerance = 0);

}  // namespace nhmd::ref
