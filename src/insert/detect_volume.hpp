// Removal for volume targets (paper 3.3; 3.1's detection with S' in place of S): every target
// cell with a node inside or on S', that meets S' or S (their triangles, quads by both
// splits as detect.cpp does; the warped-quad rule through the guard triangles), or that
// contains S' (a node of S' strictly inside the cell), so that no kept cell reaches into the
// region bounded by S' and no later move onto S' can invert one by crossing the tool; then
// `extra_layers` more layers. The target's lower-dimensional cells follow their 3D cells: a
// 2D, 1D or 0D cell is removed when every 3D cell it is a face (edge, node) of is removed
// (Gmsh's boundary quads and triangles of a removed cell go with it), and kept otherwise.
// Writes ctx.detection (reasons as detect.hpp's Removal; terminal nodes and faces marked).
#pragma once
#include "insert/offset.hpp"

namespace nhmd::insert {

class InsertionContext;

void detect_undesired_volume(InsertionContext& ctx, const OffsetSurface& offset, int extra_layers,
                             unsigned threads = 1);

}  // namespace nhmd::insert
