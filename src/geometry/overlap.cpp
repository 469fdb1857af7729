#include "geometry/overlap.hpp"

#include <algorithm>

#include "geometry/intersect.hpp"
#include "geometry/predicates.hpp"

namespace nhmd::geo {

namespace {

// An axis whose projection keeps the (non-degenerate) triangle abc non-degenerate.
int good_axis(const Point3& a, const Point3& b, const Point3& c) {
  for (int k = 2; k >= 0; --k)
    if (orient2d_projected(a, b, c, k) != 0) return k;
  return 2;  // degenerate: excluded by the precondition
}

// Positions in t of the ids of s (where[i] = -1 if s.ids[i] is not in t); returns the count.
int shared_ids(const IdSimplex& s, const IdSimplex& t, std::array<int, 3>& where) {
  int k = 0;
  for (int i = 0; i < s.size; ++i) {
    where[i] = -1;
    for (int j = 0; j < t.size; ++j)
      if (s.ids[i] == t.ids[j]) where[i] = j;
    k += where[i] >= 0;
  }
  return k;
}

// Triangles sharing exactly one vertex meet beyond it iff the edge of one opposite the shared
// vertex meets the other: their intersection is convex, so it has an extreme point other than
// the shared vertex, which lies on such an edge (tests/insert/overlap_test.cpp checks it).
bool triangles_beyond_vertex(const IdSimplex& s, int si, const IdSimplex& t, int ti) {
  const Point3& b = s.p[(si + 1) % 3];
  const Point3& c = s.p[(si + 2) % 3];
  const Point3& d = t.p[(ti + 1) % 3];
  const Point3& e = t.p[(ti + 2) % 3];
  return segment_intersects_triangle(b, c, t.p[0], t.p[1], t.p[2]) ||
         segment_intersects_triangle(d, e, s.p[0], s.p[1], s.p[2]);
}

// Triangles abc and abd on one edge: a fold iff coplanar with c and d on the same side of ab.
bool triangles_fold(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  if (orient3d(a, b, c, d) != 0) return false;
  const int k = good_axis(a, b, c);
  return orient2d_projected(a, b, c, k) == orient2d_projected(a, b, d, k);
}

// Segment from vertex a of triangle abc to q: does it go into the triangle beyond a?
bool segment_enters_from_vertex(const Point3& a, const Point3& q, const Point3& b, const Point3& c) {
  if (orient3d(a, b, c, q) != 0) return false;  // meets the plane at a only
  const int k = good_axis(a, b, c);
  const int s = orient2d_projected(a, b, c, k);
  return s * orient2d_projected(a, b, q, k) >= 0 && s * orient2d_projected(a, c, q, k) <= 0;
}

int sign_of_difference(double x, double y) { return (x > y) - (x < y); }  // exact for doubles

bool segment_triangle_improper(const IdSimplex& s, const IdSimplex& t) {
  std::array<int, 3> where{};
  const int k = shared_ids(s, t, where);
  if (k == 2) return false;  // s is an edge of t
  if (k == 1) {
    const int i = where[0] >= 0 ? 0 : 1;
    const int j = where[i];
    return segment_enters_from_vertex(t.p[j], s.p[1 - i], t.p[(j + 1) % 3], t.p[(j + 2) % 3]);
  }
  return segment_intersects_triangle(s.p[0], s.p[1], t.p[0], t.p[1], t.p[2]);
}

bool segments_improper(const IdSimplex& s, const IdSimplex& t) {
  std::array<int, 3> where{};
  const int k = shared_ids(s, t, where);
  if (k == 2) return true;
  if (k == 0) return segments_intersect(s.p[0], s.p[1], t.p[0], t.p[1]);
  const int i = where[0] >= 0 ? 0 : 1;
  const Point3& p = s.p[i];
  const Point3& q = s.p[1 - i];
  const Point3& b = t.p[1 - where[i]];
  if (!collinear(p, q, b)) return false;
  // Collinear from p: they overlap iff q - p and b - p point the same way.
  for (int c = 0; c < 3; ++c) {
    const int dq = sign_of_difference(q[c], p[c]), db = sign_of_difference(b[c], p[c]);
    if (dq != 0 || db != 0) return dq == db;
  }
  return true;
}
}  // namespace

bool improper_intersection(const IdSimplex& s, const IdSimplex& t) {
  if (s.size == 2 && t.size == 2) return segments_improper(s, t);
  if (s.size == 2) return segment_triangle_improper(s, t);
  if (t.size == 2) return segment_triangle_improper(t, s);
  std::array<int, 3> where{};
  const int k = shared_ids(s, t, where);
  if (k == 3) return true;
  if (k == 2) {
    const int apex_s = where[0] < 0 ? 0 : where[1] < 0 ? 1 : 2;
    int apex_t = 0;
    while (apex_t < 2 && std::find(s.ids.begin(), s.ids.end(), t.ids[apex_t]) != s.ids.end()) ++apex_t;
    return triangles_fold(s.p[(apex_s + 1) % 3], s.p[(apex_s + 2) % 3], s.p[apex_s], t.p[apex_t]);
  }
  if (k == 1) {
    const int i = where[0] >= 0 ? 0 : where[1] >= 0 ? 1 : 2;
    return triangles_beyond_vertex(s, i, t, where[i]);
  }
  return triangles_intersect(s.p[0], s.p[1], s.p[2], t.p[0], t.p[1], t.p[2]);
}

}  // namespace nhmd::geo
