// Rigid motions and other small whole-mesh operations for the generators: exact rational
// rotations (no libm), translations, merging meshes, bounding boxes.
#pragma once
#include <array>
#include <cstdint>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::gen {

using Vec3 = std::array<double, 3>;

/// A rotation matrix R = Q/n from an integer quaternion (a,b,c,d), n = a^2+b^2+c^2+d^2 > 0:
/// every entry is one correctly rounded division, so it is the same on every platform.
struct Rotation {
  std::array<std::array<double, 3>, 3> m{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  [[nodiscard]] Vec3 apply(const Vec3& p) const;
};
[[nodiscard]] Rotation rotation_from_quaternion(int a, int b, int c, int d);
/// A seeded rotation that is not axis-aligned (quaternion components in [-5, 5], b,c,d != 0).
[[nodiscard]] Rotation seeded_rotation(std::uint64_t seed);

/// p -> center + R (p - center) for every point.
void rotate(MeshArrays& m, const Rotation& r, const Vec3& center);
void translate(MeshArrays& m, const Vec3& t);
/// p -> center + s (p - center), per axis (all s > 0 keep orientations).
void scale(MeshArrays& m, const Vec3& s, const Vec3& center);

/// Appends b's nodes and cells to a (b's node ids shifted; cell data merged, missing -> 0).
void append(MeshArrays& a, const MeshArrays& b);

struct Box3 {
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};
  [[nodiscard]] Vec3 center() const { return {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2}; }
};
/// Bounding box of the points ({0,0,0} box for an empty mesh).
[[nodiscard]] Box3 bounding_box(const MeshArrays& m);

}  // namespace nhmd::gen
