// Does a volume tool cover each point near its boundary exactly once (input_check.hpp)? With
// positive cells and conforming faces, the number of cells covering a point is the winding
// number of the tool's boundary around it; with a boundary that does not intersect itself
// (self_overlap), it is 1 everywhere inside unless parts of the tool nest in each other (a
// second shell inside the first, one hex block inside another), where it is 2. So, for every
// cell with a boundary face, a point q strictly inside the corner tet at that face (exact
// orient3d) must be `inside` by the parity test of insert/inside.hpp: `outside` (even) means q
// is covered twice, `boundary` that the surface passes through the cell.
// Not proved here: that each cell's own triangulated boundary is embedded (positive corners
// imply it for tets; for distorted hexes, prisms and pyramids it is assumed), and that q lies
// in the cell where a warped face cuts into the corner tet (q is taken near the corner).
#pragma once
#include "check/input_check.hpp"
#include "insert/tool_surface.hpp"

namespace nhmd::check {

/// `surface` is tool's boundary, closed (validated) and not self-intersecting.
void check_tool_coverage(const MeshArrays& tool, const insert::ToolSurface& surface, InputCheck& out);

}  // namespace nhmd::check
