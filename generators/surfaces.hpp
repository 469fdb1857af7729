// Surface and line targets: a quad plane, two perpendicular quad planes sharing a line (a
// non-manifold surface), a curved open quad surface shaped like a ship's hull, and a network
// of orthogonal lines sharing nodes where they cross.
#pragma once
#include <array>

#include "generators/box.hpp"
#include "mesh/mesh_arrays.hpp"

namespace nhmd::gen {

/// The plane x[axis] = mid of spec's box, cut into the grid's quads on the other two axes
/// (normal along +axis). Uses spec.lo/hi/cells; cells[axis] must be even (the plane is then
/// a grid plane of the matching hex_box).
[[nodiscard]] MeshArrays quad_plane(const BoxSpec& spec, int axis);

/// The planes z = mid and y = mid of spec's box (cells[1], cells[2] even), sharing the nodes
/// of the line y = z = mid: each quad edge on that line has four quads.
[[nodiscard]] MeshArrays quad_cross(const BoxSpec& spec);

struct HullSpec {
  double length = 4.0, beam = 1.0, depth = 0.6;  // x extent; half-width; draught below deck z = 0
  int along = 32, around = 16;                   // quads along x and around the U-shaped section
};
/// An open quad surface: at x = length*u the section is the half-ellipse y = b sin(t),
/// z = -d cos(t), t in [-pi/2, pi/2], with b and d tapering towards the stern (u = 0, to 30%
/// and 40%) and less towards the bow. Open at the deck and both ends; normals point outwards.
[[nodiscard]] MeshArrays quad_hull(const HullSpec& spec);
/// Half-width b(u) and depth d(u) of the hull section at x = length*u.
[[nodiscard]] std::array<double, 2> hull_section(const HullSpec& spec, double u);

/// Lines of spec's grid along x, y and z through every `spacing`-th grid line (the others are
/// left out), split at every grid node; crossing lines share their node.
[[nodiscard]] MeshArrays line_network(const BoxSpec& spec, int spacing);

}  // namespace nhmd::gen
