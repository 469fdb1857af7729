#include "io/polygon_triangulate.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/predicates.hpp"

namespace nhmd::io {

namespace {

// Whether segments ab and cd may share a point. Exact: false when their bounding boxes are
// apart or the four (exact) orientations show no crossing; a zero orientation with
// overlapping boxes answers true (they may touch), so "false" is always certain.
bool may_intersect(const geo::Point2& a, const geo::Point2& b, const geo::Point2& c, const geo::Point2& d) {
  for (int k = 0; k < 2; ++k)
    if (std::max(a[k], b[k]) < std::min(c[k], d[k]) || std::max(c[k], d[k]) < std::min(a[k], b[k])) return false;
  const int o1 = geo::orient2d(a, b, c), o2 = geo::orient2d(a, b, d);
  const int o3 = geo::orient2d(c, d, a), o4 = geo::orient2d(c, d, b);
  if (o1 == 0 || o2 == 0 || o3 == 0 || o4 == 0) return true;
  return o1 != o2 && o3 != o4;
}

// True if no two non-adjacent sides of the closed polygon q may touch (O(n^2)).
bool is_simple(const std::vector<geo::Point2>& q) {
  const std::size_t n = q.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through vertex 0
      if (may_intersect(q[i], q[i + 1], q[j], q[(j + 1) % n])) return false;
    }
  return true;
}

}  // namespace

bool triangulate_polygon(std::span<const std::array<double, 3>> pts, std::span<const index_t> poly,
                         std::vector<std::array<index_t, 3>>& out) {
  const std::size_t n = poly.size();
  geo::Point3 nrm{0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    const geo::Point3& a = pts[poly[i]];
    const geo::Point3& b = pts[poly[(i + 1) % n]];
    nrm[0] += (a[1] - b[1]) * (a[2] + b[2]);
    nrm[1] += (a[2] - b[2]) * (a[0] + b[0]);
    nrm[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  // Drop the dominant axis; swap the other two if needed so the polygon turns counter-clockwise.
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::fabs(nrm[k]) > std::fabs(nrm[axis])) axis = k;
  if (nrm[axis] == 0.0) return false;
  int u = (axis + 1) % 3, v = (axis + 2) % 3;
  if (nrm[axis] < 0) std::swap(u, v);
  std::vector<geo::Point2> q(n);
  for (std::size_t i = 0; i < n; ++i) q[i] = {pts[poly[i]][u], pts[poly[i]][v]};
  if (!is_simple(q)) return false;

  // Strictly convex (every turn certainly counter-clockwise): fan from the first vertex.
  bool convex = true;
  for (std::size_t i = 0; i < n && convex; ++i) convex = geo::orient2d(q[i], q[(i + 1) % n], q[(i + 2) % n]) > 0;
  if (convex) {
    for (std::size_t i = 1; i + 1 < n; ++i) out.push_back({poly[0], poly[i], poly[i + 1]});
    return true;
  }
  // Ear clipping over the remaining vertex list.
  std::vector<std::size_t> rest(n);
  for (std::size_t i = 0; i < n; ++i) rest[i] = i;
  while (rest.size() > 3) {
    bool clipped = false;
    for (std::size_t i = 0; i < rest.size() && !clipped; ++i) {
      const std::size_t a = rest[(i + rest.size() - 1) % rest.size()], b = rest[i], c = rest[(i + 1) % rest.size()];
      if (geo::orient2d(q[a], q[b], q[c]) <= 0) continue;
      bool empty = true;  // no other remaining vertex inside or on the ear (unsure counts as inside)
      for (std::size_t j : rest) {
        if (j == a || j == b || j == c) continue;
        if (geo::orient2d(q[a], q[b], q[j]) >= 0 && geo::orient2d(q[b], q[c], q[j]) >= 0 &&
            geo::orient2d(q[c], q[a], q[j]) >= 0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.push_back({poly[a], poly[b], poly[c]});
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) return false;
  }
  if (geo::orient2d(q[rest[0]], q[rest[1]], q[rest[2]]) <= 0) return false;
  out.push_back({poly[rest[0]], poly[rest[1]], poly[rest[2]]});
  return true;
}

}  // namespace nhmd::io
