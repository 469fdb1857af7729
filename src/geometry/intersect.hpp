// Exact incidence and intersection tests between points, segments and triangles in 3D, built
// only on orient2d/orient3d (predicates.hpp). All sets are CLOSED: touching counts as
// intersecting (a shared vertex, a point on an edge). Degenerate inputs (zero-length segments,
// zero-area triangles) are allowed and treated as the point sets they are.
// Coplanar cases are decided in the three axis projections: coplanar sets meet in 3D iff they
// meet in every axis projection (one of the three is injective on their common plane).
#pragma once
#include "geometry/predicates.hpp"

namespace nhmd::geo {

// --- 2D, closed, degenerate inputs allowed --------------------------------------------------
[[nodiscard]] bool point_on_segment_2d(const Point2& p, const Point2& a, const Point2& b);
[[nodiscard]] bool point_in_triangle_2d(const Point2& p, const Point2& a, const Point2& b, const Point2& c);
[[nodiscard]] bool segments_intersect_2d(const Point2& p, const Point2& q, const Point2& a, const Point2& b);
[[nodiscard]] bool segment_intersects_triangle_2d(const Point2& p, const Point2& q, const Point2& a,
                                                  const Point2& b, const Point2& c);

// --- 3D ---------------------------------------------------------------------------------------
/// True if a, b, c lie on one line (or coincide).
[[nodiscard]] bool collinear(const Point3& a, const Point3& b, const Point3& c);
/// p on the closed segment [a, b].
[[nodiscard]] bool point_on_segment(const Point3& p, const Point3& a, const Point3& b);
/// p in the closed triangle abc (p must be coplanar with it to be on it).
[[nodiscard]] bool point_on_triangle(const Point3& p, const Point3& a, const Point3& b, const Point3& c);
/// The closed segments [p, q] and [a, b] share a point.
[[nodiscard]] bool segments_intersect(const Point3& p, const Point3& q, const Point3& a, const Point3& b);
/// The closed segment [p, q] and the closed triangle abc share a point.
[[nodiscard]] bool segment_intersects_triangle(const Point3& p, const Point3& q, const Point3& a, const Point3& b,
                                               const Point3& c);
/// The closed triangles share a point.
[[nodiscard]] bool triangles_intersect(const Point3& a0, const Point3& a1, const Point3& a2, const Point3& b0,
                                       const Point3& b1, const Point3& b2);

}  // namespace nhmd::geo
