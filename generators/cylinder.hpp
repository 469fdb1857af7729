// Volume tools swept along an axis: the hex cylinder (an O-grid: a square block of hexes
// inside rings that turn it into a disc), the hex tube (a hollow cylinder), the same disc in
// prisms, and a cylinder of pyramids and tets. All cells positive, all conforming.
#pragma once
#include <array>
#include <cstdint>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::gen {

struct CylinderSpec {
  std::array<double, 3> base{0, 0, 0};  // centre of the first end disc
  int axis = 2;                          // the cylinder runs from base along +axis (0, 1, 2)
  double radius = 0.25, length = 1.0;
  double inner_radius = 0.0;             // hex_tube only: 0 < inner_radius < radius
  int block = 2;                         // cells per side of the central square (4*block around)
  int rings = 2;                         // cell layers from the square (or inner wall) out to the wall
  int layers = 4;                        // cell layers along the axis
  int around = 16;                       // hex_tube only: cells around
};

/// O-grid disc swept into hexes: (block^2 + 4 block rings) * layers cells.
[[nodiscard]] MeshArrays hex_cylinder(const CylinderSpec& spec);
/// Annulus inner_radius..radius, around x rings cells, swept into hexes.
[[nodiscard]] MeshArrays hex_tube(const CylinderSpec& spec);
/// The O-grid disc with each quad cut into two triangles, swept into prisms.
[[nodiscard]] MeshArrays prism_cylinder(const CylinderSpec& spec);
/// The hex cylinder with every hex split from its centre into pyramids and tets; the choice
/// per face is seeded (boundary faces included), so the surface mixes quads and triangles.
[[nodiscard]] MeshArrays pyramid_tet_cylinder(const CylinderSpec& spec, std::uint64_t seed);

/// Rotates points built along +z about `origin` so that +z becomes +axis (a cyclic
/// permutation of coordinates: exact, orientation preserving).
void align_z_to_axis(MeshArrays& m, int axis, const std::array<double, 3>& origin);

}  // namespace nhmd::gen
