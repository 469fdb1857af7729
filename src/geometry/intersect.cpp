// Exact closed incidence/intersection tests (see intersect.hpp for the projection argument).
#include "geometry/intersect.hpp"

#include <algorithm>

namespace nhmd::geo {
namespace {

template <std::size_t N>
bool in_box(const std::array<double, N>& p, const std::array<double, N>& a, const std::array<double, N>& b) {
  for (std::size_t k = 0; k < N; ++k)
    if (p[k] < std::min(a[k], b[k]) || p[k] > std::max(a[k], b[k])) return false;
  return true;
}

}  // namespace

bool point_on_segment_2d(const Point2& p, const Point2& a, const Point2& b) {
  return in_box(p, a, b) && orient2d(a, b, p) == 0;
}

bool point_in_triangle_2d(const Point2& p, const Point2& a, const Point2& b, const Point2& c) {
  const int s = orient2d(a, b, c);
  if (s == 0)  // a degenerate triangle is the union of its edges
    return point_on_segment_2d(p, a, b) || point_on_segment_2d(p, b, c) || point_on_segment_2d(p, c, a);
  return orient2d(a, b, p) * s >= 0 && orient2d(b, c, p) * s >= 0 && orient2d(c, a, p) * s >= 0;
}

bool segments_intersect_2d(const Point2& p, const Point2& q, const Point2& a, const Point2& b) {
  const int d1 = orient2d(a, b, p), d2 = orient2d(a, b, q);
  const int d3 = orient2d(p, q, a), d4 = orient2d(p, q, b);
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && in_box(p, a, b)) || (d2 == 0 && in_box(q, a, b)) || (d3 == 0 && in_box(a, p, q)) ||
         (d4 == 0 && in_box(b, p, q));
}

bool segment_intersects_triangle_2d(const Point2& p, const Point2& q, const Point2& a, const Point2& b,
                                    const Point2& c) {
  return point_in_triangle_2d(p, a, b, c) || point_in_triangle_2d(q, a, b, c) || segments_intersect_2d(p, q, a, b) ||
         segments_intersect_2d(p, q, b, c) || segments_intersect_2d(p, q, c, a);
}

bool collinear(const Point3& a, const Point3& b, const Point3& c) {
  return orient2d_projected(a, b, c, 0) == 0 && orient2d_projected(a, b, c, 1) == 0 &&
         orient2d_projected(a, b, c, 2) == 0;
}

bool point_on_segment(const Point3& p, const Point3& a, const Point3& b) {
  return in_box(p, a, b) && collinear(a, b, p);
}

bool point_on_triangle(const Point3& p, const Point3& a, const Point3& b, const Point3& c) {
  if (orient3d(a, b, c, p) != 0) return false;
  for (int axis = 0; axis < 3; ++axis)
    if (!point_in_triangle_2d(project(p, axis), project(a, axis), project(b, axis), project(c, axis))) return false;
  return true;
}

bool segments_intersect(const Point3& p, const Point3& q, const Point3& a, const Point3& b) {
  if (orient3d(p, q, a, b) != 0) return false;
  for (int axis = 0; axis < 3; ++axis)
    if (!segments_intersect_2d(project(p, axis), project(q, axis), project(a, axis), project(b, axis))) return false;
  return true;
}

bool segment_intersects_triangle(const Point3& p, const Point3& q, const Point3& a, const Point3& b,
                                 const Point3& c) {
  if (collinear(a, b, c))
    return segments_intersect(p, q, a, b) || segments_intersect(p, q, b, c) || segments_intersect(p, q, c, a);
  const int o1 = orient3d(a, b, c, p), o2 = orient3d(a, b, c, q);
  if (o1 * o2 > 0) return false;
  if (o1 == 0 && o2 == 0) {
    for (int axis = 0; axis < 3; ++axis)
      if (!segment_intersects_triangle_2d(project(p, axis), project(q, axis), project(a, axis), project(b, axis),
                                          project(c, axis)))
        return false;
    return true;
  }
  // The segment meets the plane in one point; it is in the closed triangle iff the line pq
  // does not pass strictly on both sides of the triangle's edges.
  const int s1 = orient3d(p, q, a, b), s2 = orient3d(p, q, b, c), s3 = orient3d(p, q, c, a);
  const bool pos = s1 > 0 || s2 > 0 || s3 > 0, neg = s1 < 0 || s2 < 0 || s3 < 0;
  return !(pos && neg);
}

bool triangles_intersect(const Point3& a0, const Point3& a1, const Point3& a2, const Point3& b0, const Point3& b1,
                         const Point3& b2) {
  // Neither meets the other if all corners of one lie strictly on one side of the other's
  // plane (a degenerate triangle has no plane: its signs are all 0 and nothing is decided).
  auto one_side = [](const Point3& p, const Point3& q, const Point3& r, const Point3& x, const Point3& y,
                     const Point3& z) {
    const int sx = orient3d(p, q, r, x);
    if (sx == 0) return false;
    return orient3d(p, q, r, y) == sx && orient3d(p, q, r, z) == sx;
  };
  if (one_side(b0, b1, b2, a0, a1, a2) || one_side(a0, a1, a2, b0, b1, b2)) return false;
  // Closed triangles meet iff an edge of one meets the other: an extreme point of the convex
  // intersection lies on the relative boundary of one of them.
  return segment_intersects_triangle(a0, a1, b0, b1, b2) || segment_intersects_triangle(a1, a2, b0, b1, b2) ||
         segment_intersects_triangle(a2, a0, b0, b1, b2) || segment_intersects_triangle(b0, b1, a0, a1, a2) ||
         segment_intersects_triangle(b1, b2, a0, a1, a2) || segment_intersects_triangle(b2, b0, a0, a1, a2);
}

}  // namespace nhmd::geo
