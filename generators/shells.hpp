// Closed shells used as tools: triangle sphere (subdivided icosahedron), ellipsoid, torus, an
// elongated submarine-like body of revolution and a cone (sharp tip); a quad sphere (a cube's
// faces projected onto the sphere) and the submarine in quads with triangle fans at its tips (a
// mixed shell). Every shell is closed, 2-manifold and oriented with outward normals (positive
// enclosed volume).
#pragma once
#include <array>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::gen {

/// Icosahedron subdivided `subdivisions` times (20 * 4^s triangles), projected on the sphere.
[[nodiscard]] MeshArrays tri_sphere(const std::array<double, 3>& center, double radius, int subdivisions);
/// The sphere scaled by radii (a, b, c) along x, y, z.
[[nodiscard]] MeshArrays tri_ellipsoid(const std::array<double, 3>& center, const std::array<double, 3>& radii,
                                       int subdivisions);
/// Torus around the z axis: tube centre circle of radius major, tube radius minor < major;
/// `around` segments along the big circle, `tube` around the tube (2*around*tube triangles).
[[nodiscard]] MeshArrays tri_torus(const std::array<double, 3>& center, double major, double minor, int around,
                                   int tube);

struct SubmarineSpec {
  std::array<double, 3> nose{0, 0, 0};  // the bow tip; the body runs along +x
  double length = 3.0, radius = 0.3;
  int along = 24, around = 16;
};
/// A body of revolution along +x: an elliptic bow (first 15%), a cylindrical middle and a
/// stern tapering to a point (last 40%); one node at each tip.
[[nodiscard]] MeshArrays tri_submarine(const SubmarineSpec& spec);
/// Half-radius profile of the submarine body at s = (x - nose) / length in [0, 1].
[[nodiscard]] double submarine_radius(const SubmarineSpec& spec, double s);

/// The submarine's body in quads between its rings and triangle fans at the bow and stern tips:
/// a closed tri/quad shell (2*around triangles, (along-2)*around quads). Its quads are planar
/// isosceles trapezoids up to rounding.
[[nodiscard]] MeshArrays mixed_submarine(const SubmarineSpec& spec);

/// A cube's six faces, n x n quads each, every node projected onto the sphere (c, r): a closed
/// quad shell of 6 n^2 quads (n >= 1). Its quads are warped (their corners are not coplanar),
/// which the warped-quad rule covers.
[[nodiscard]] MeshArrays quad_sphere(const std::array<double, 3>& center, double radius, int n);

/// A cone along +z: base disc of `radius` centred at base_center, apex at height above it.
[[nodiscard]] MeshArrays tri_cone(const std::array<double, 3>& base_center, double radius, double height,
                                  int segments);

}  // namespace nhmd::gen
