// The paper's sharp-corner repair of S' (paper 3.3, offset.hpp): a node of S whose move along
// its normal ends inside S is placed again, out of S. Internal to make_offset; its own header so
// that the paper's rule is readable, and testable, on its own.
//
// How the paper's sentence is read: "projecting the displaced point back to the surface of S"
// is the orthogonal projection, the closest point q1 of S to the displaced point p'; "that
// projection is extended until it intersects again with S": the line from p' through q1,
// beyond q1 (it leaves S there, along S's normal at q1), to the next point q2 of S; the node
// goes to the middle of q1 and q2, or, without a q2, to the end of the segment p'q1 extended by
// 20% beyond q1: q1 + 0.2 (q1 - p'). (Projecting along the move instead, back to the node
// itself, and going on along -n, puts the node on the inner side of at least one of its faces'
// planes whenever n points into S, since -n . n < 0 for the weighted sum n of those faces'
// normals: its S' star then crosses S. tests/insert/offset_test.cpp has such a saddle.)
#pragma once
#include <optional>
#include <span>
#include <vector>

#include "geometry/box_tree.hpp"
#include "geometry/vec3.hpp"
#include "mesh/index.hpp"

namespace nhmd::insert {

/// The closest point of the closed triangle abc to q (double: a measurement).
[[nodiscard]] geo::Point3 closest_point_on_triangle(const geo::Point3& q, const geo::Point3& a, const geo::Point3& b,
                                                    const geo::Point3& c);

/// Where the repair puts tool node `node` (at p = points[node]) whose moved position p + d lies
/// inside S (see the header comment). `triangles` (over `points`) are S's guard triangles and
/// `tree` their boxes. The projection and the intersections are measurements (double, relative
/// tolerance 1e-10 of the surface's size); the caller decides exactly whether the position is
/// outside S and valid. Returns the new displacement (position - p), or nothing where the rule
/// gives no position (p + d on S itself: no projection line).
[[nodiscard]] std::optional<geo::Vec3> sharp_corner_move(std::span<const geo::Point3> points,
                                                         std::span<const std::array<index_t, 3>> triangles,
                                                         const geo::BoxTree& tree, index_t node, const geo::Vec3& d);

/// Beyond the paper (OffsetOptions::kernel_direction): a unit direction d with d . n > 0 for
/// every unit normal n of `normals` (the outer kernel of a node's faces), found from `start`
/// by steps towards the normal it sees worst (a perceptron, then subgradient steps that raise
/// the smallest d . n), keeping the best; nothing if none of its steps reaches a positive
/// margin. Deterministic (double: a choice of direction, judged exactly by the caller).
[[nodiscard]] std::optional<geo::Vec3> kernel_direction(std::span<const geo::Vec3> normals, const geo::Vec3& start);

}  // namespace nhmd::insert
