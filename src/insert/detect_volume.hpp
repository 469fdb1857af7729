// Removal for volume targets (paper 3.3; 3.1's detection with S' in place of S): every target
// cell with a node inside or on S', that meets S' or S (their triangles, quads by both splits as
// detect.cpp does; the warped-quad rule through the guard triangles), or that contains S' (a
// component of S' strictly inside the cell: exact parity over its faces, or inside the tet
// between a warped face's two triangulations), so that no kept cell reaches into the region
// bounded by S' and no later move onto S' can invert one by crossing the tool; then
// `extra_layers` more node-adjacent layers of 3D cells. The target's lower-dimensional cells
// follow their 3D cells: a 2D or 1D cell is removed when every 3D cell having all its nodes is
// removed (Gmsh's boundary quads and triangles of a removed cell go with it), and kept
// otherwise; one that bounds no 3D cell is judged by its own nodes and faces like a 3D cell.
// (nhmd has no point cells: a Gmsh point element is dropped by the readers.)
// Writes ctx.detection (reasons as detect.hpp's Removal: a cell holding S' is touches_tool;
// node_side is each target node's side of S'; terminal nodes, edges and faces marked by
// mark_terminals, as for surfaces). Deterministic; `threads` only speeds up the node sides.
#pragma once
#include "insert/offset.hpp"

namespace nhmd::insert {

class InsertionContext;

void detect_undesired_volume(InsertionContext& ctx, const OffsetSurface& offset, int extra_layers,
                             unsigned threads = 1);

}  // namespace nhmd::insert
