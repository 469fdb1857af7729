// The paper's sharp-corner repair of S' (paper 3.3, offset.hpp): a node of S whose move along
// its normal ends inside S is placed again on the line of that move. Internal to make_offset;
// its own header so that the paper's rule is readable, and testable, on its own.
#pragma once
#include <optional>
#include <span>
#include <vector>

#include "geometry/box_tree.hpp"
#include "geometry/vec3.hpp"
#include "mesh/index.hpp"

namespace nhmd::insert {

/// Where the repair puts tool node `node` (at p = points[node]) whose moved position p + d lies
/// inside S (or on it). On the line x(s) = p + s u, u = d / |d|, t = |d|:
/// - the projection back onto S: the first point of S met from x(t) towards p, s1 (p itself,
///   s1 = 0, if nothing of S lies between them);
/// - that projection line extended beyond s1 (towards -u) to its second intersection s2 with S:
///   the node goes to the middle, x((s1 + s2) / 2);
/// - no second intersection: the line from x(t) to x(s1) extended by 20% beyond x(s1), the
///   node at its free end x(s1 - 0.2 (t - s1)).
/// `triangles` (over `points`) are S's guard triangles and `tree` their boxes; triangles with
/// `node` as a corner are not intersected (they meet the line at p, s = 0, which always counts).
/// The intersections are measurements (double, relative tolerance 1e-10 of the surface's size):
/// the caller decides exactly whether the position it returns is outside S. Returns the new
/// displacement (position - p), or nothing if the repair gives no move (a zero-length result).
[[nodiscard]] std::optional<geo::Vec3> sharp_corner_move(std::span<const geo::Point3> points,
                                                         std::span<const std::array<index_t, 3>> triangles,
                                                         const geo::BoxTree& tree, index_t node, const geo::Vec3& d);

}  // namespace nhmd::insert
