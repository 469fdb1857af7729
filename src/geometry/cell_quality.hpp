// The shape measure of a 3D cell that users know: Verdict's scaled Jacobian at the corners
// (the one `nhmd check` reports as min_scaled_jacobian, and VTK's and Cubit's). Floating
// point: a measurement for reports and a floor against cells that are valid by the exact signs
// yet numerically flat; validity itself is decided by cell_validity.hpp.
#pragma once
#include <span>

#include "geometry/vec3.hpp"
#include "mesh/cell_type.hpp"

namespace nhmd::geo {

/// The smallest, over the cell's corners, of det(e1, e2, e3) / (|e1| |e2| |e3|) with e1..e3 the
/// edge vectors at the corner (for a pyramid its four base corners with the apex; for a tet,
/// as Verdict, its one determinant over the largest corner product), scaled so
/// that the regular tet, the right prism on an equilateral triangle, the pyramid of unit edges
/// and the cube give 1 (tet and pyramid sqrt 2, prism 2 / sqrt 3, hex 1). In [-1, 1]; 0 where
/// an edge at a corner has zero length. nodes.size() == num_nodes(type), type 3D (else
/// std::invalid_argument).
[[nodiscard]] double corner_scaled_jacobian(CellType type, std::span<const Vec3> nodes);

/// The floor of the volume front's guard (front_pockets.cpp through FillerGuard): a made cell
/// whose corner scaled Jacobian is below this is refused as flat, whatever its exact signs say
/// (a tet of 1e-17 passes every orientation and breaks every consumer that computes in floats).
inline constexpr double flat_cell_floor = 1e-6;

}  // namespace nhmd::geo
