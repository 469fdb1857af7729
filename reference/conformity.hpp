// Conformity oracle: faces of 3D cells matched by sorted node ids (at most two cells, opposite
// orientation, a quad never met by triangles); hanging nodes and coincident unmerged nodes
// (exact CGAL predicates, uniform node grid); for surfaces, edge sharing and non-manifold edges.
#pragma once
#include "mesh/mesh_arrays.hpp"
#include "reference/verdict.hpp"

namespace nhmd::ref {

/// Violation kinds: face_shared_by_more_than_two, face_same_orientation, quad_met_by_triangles,
/// hanging_node, coincident_nodes. Tallies (integer counts, not violations): boundary_faces,
/// interior_faces, surface_boundary_edges, surface_manifold_edges, surface_non_manifold_edges,
/// surface_inconsistent_edges (2D cells sharing an edge with the same orientation).
/// same_orientation_faces_of_invalid_cells: faces listed the same way by two cells one of which
/// has a corner tet that is not positive (the validity oracle's violation, not counted again).
/// Warnings (Verdict::warnings, not violations): isolated_node, with the tally isolated_nodes
/// (isolated_nodes.hpp).
[[nodiscard]] Verdict check_conformity(const MeshArrays& mesh, std::size_t max_offenders = default_max_offenders);

}  // namespace nhmd::ref
