// Insertion oracle: given target T, tool S and output O, the guarantees of an insertion
// (architecture guide, "What an insertion must guarantee"): S kept bit for bit, no other node
// strictly inside S, boundary and volume balance, and a closed, non-intersecting filled gap.
#pragma once
#include "mesh/mesh_arrays.hpp"
#include "reference/verdict.hpp"

namespace nhmd::ref {

/// Violation kinds: tool_cell_missing (no output cell with the same type and node coordinates,
/// bit for bit, in the same order), node_inside_tool (an output node that is not a tool node
/// lies strictly inside the tool surface, CGAL Side_of_triangle_mesh), unexpected_boundary_face
/// and missing_boundary_face (boundary of O's 3D cells vs boundary of T's, plus the tool's 2D
/// cells when the tool is a surface; faces compared by coordinates), volume_mismatch (relative
/// 1e-9), gap_boundary_open, gap_boundary_self_intersecting (TetGen -d), gap_volume_mismatch
/// (TetGen's tets of the gap vs the filler cells), gap_tetgen_failed. Filler cells are those
/// whose "origin" cell data is origin::filler (reference/origin.hpp); without that data the gap
/// checks are skipped with a note. Volumes use each mesh's faces with quads split along the
/// diagonal through the smallest node id.
[[nodiscard]] Verdict check_insertion(const MeshArrays& output, const MeshArrays& target, const MeshArrays& tool);

/// Signed volume of the 3D cells (divergence theorem over their faces, quads split as above).
[[nodiscard]] double volume_of_3d_cells(const MeshArrays& m);

}  // namespace nhmd::ref
