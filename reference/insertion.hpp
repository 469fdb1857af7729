// Insertion oracle: given target T, tool S and output O, the guarantees of an insertion
// (architecture guide, "What an insertion must guarantee"): S kept bit for bit, no other node
// strictly inside S and no other cell overlapping a cell of S, boundary and volume balance
// (volume targets), open edges (surface targets) and loose line ends (line targets) accounted
// for, and a closed, non-intersecting filled gap.
#pragma once
#include "mesh/mesh_arrays.hpp"
#include "reference/verdict.hpp"

namespace nhmd::ref {

/// Violation kinds: tool_cell_missing (no output cell with the same type and node coordinates,
/// bit for bit, in the same order), node_inside_tool (an output node that is not a tool node
/// lies strictly inside the tool surface, CGAL Side_of_triangle_mesh, or between the two
/// triangulations of a warped tool quad: the warped-quad rule of inside.hpp), overlaps_tool (an
/// output cell that is not a tool cell overlaps one, by the overlap oracle's rule: relative
/// interiors meet, any dimensions; tool cells are the output cells matched to S as above; or it
/// reaches between the two triangulations of a warped tool quad),
/// open_surface_edge (surface targets, guarantee 3: an edge used by one 2D cell of O that is
/// not a boundary edge of T's 2D cells, not an edge of a tool cell, and not an edge of a filler
/// cell joining a node of T's boundary edges to a tool node, as where the tool crosses T's
/// boundary; without "origin" data any cell's edge may be such a bridge), loose_line_end
/// (line targets: a node used by one line cell of O that is neither a loose end of T's lines
/// nor a tool node), surface_orientation_inconsistent (two 2D cells of O that share a manifold
/// edge, one used by exactly two 2D cells, traverse it in the same direction; edges of three or
/// more 2D cells are exempt; judged where T's own 2D cells keep that rule, else a note says the
/// target breaks it: the orientation rule of issue 17), unexpected_boundary_face
/// and missing_boundary_face (boundary of O's 3D cells vs boundary of T's, plus the tool's 2D
/// cells when the tool is a surface; faces compared by coordinates), volume_mismatch (relative
/// 1e-9), gap_boundary_open, gap_boundary_self_intersecting (TetGen -d), gap_volume_mismatch
/// (TetGen's tets of the gap vs the filler cells), gap_tetgen_failed. Filler cells are those
/// whose "origin" cell data is origin::filler (reference/origin.hpp); without that data the gap
/// checks are skipped with a note. Volumes use each mesh's faces with quads split along the
/// diagonal through the smallest node id.
[[nodiscard]] Verdict check_insertion(const MeshArrays& output, const MeshArrays& target, const MeshArrays& tool,
                                      std::size_t max_offenders = default_max_offenders);

/// Signed volume of the 3D cells (divergence theorem over their faces, quads split as above).
[[nodiscard]] double volume_of_3d_cells(const MeshArrays& m);

}  // namespace nhmd::ref
