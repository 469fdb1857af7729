// Splitting a planar (or nearly planar) polygon of a surface file into triangles, for the
// surface readers (off.cpp, obj.cpp, ply.cpp). Deterministic: projected on the plane of its
// Newell normal, a strictly convex polygon is fanned from its first vertex; otherwise it is
// ear-clipped (the first ear in vertex order each time). A polygon whose sides touch (O(n^2)
// test) is rejected first. Every orientation sign is exact (geometry/predicates.hpp) on the
// projected coordinates; a zero counts as "touching" / "not convex" / "not an ear", so a
// degenerate or self-intersecting polygon is rejected rather than triangulated wrongly.
#pragma once
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "mesh/index.hpp"

namespace nhmd::io {

/// Polygons above this size are rejected by the readers: the simplicity test is quadratic and
/// ear clipping cubic in the worst case, and no real surface file needs more.
inline constexpr std::size_t max_polygon_sides = 1024;

/// Splits polygon `poly` (n >= 3 node ids into `pts`, all in range) into n - 2 triangles
/// appended to `out`, with the polygon's orientation; returns false (and may have appended
/// some) if the polygon is degenerate or self-intersecting in its best-fit plane.
[[nodiscard]] bool triangulate_polygon(std::span<const std::array<double, 3>> pts, std::span<const index_t> poly,
                                       std::vector<std::array<index_t, 3>>& out);

}  // namespace nhmd::io
