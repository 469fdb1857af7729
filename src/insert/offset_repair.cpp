// The sharp-corner repair of S' (offset_repair.hpp).
#include "insert/offset_repair.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nhmd::insert {

namespace {

// The parameter s where the line p + s u meets the closed triangle abc (Moller-Trumbore, in
// double), or nothing if it misses it or runs parallel to it.
std::optional<double> line_hit(const geo::Point3& p, const geo::Vec3& u, const geo::Point3& a, const geo::Point3& b,
                               const geo::Point3& c) {
  const geo::Vec3 e1 = geo::sub(b, a), e2 = geo::sub(c, a);
  const geo::Vec3 h = geo::cross(u, e2);
  const double det = geo::dot(e1, h);
  const double scale = geo::norm(e1) * geo::norm(e2);
  if (!(std::abs(det) > 1e-14 * scale)) return std::nullopt;
  const double inv = 1.0 / det;
  const geo::Vec3 w = geo::sub(p, a);
  const double beta = geo::dot(w, h) * inv;
  constexpr double slack = 1e-12;  // a hit on a side counts (the sides are shared)
  if (beta < -slack || beta > 1 + slack) return std::nullopt;
  const geo::Vec3 q = geo::cross(w, e1);
  const double gamma = geo::dot(u, q) * inv;
  if (gamma < -slack || beta + gamma > 1 + slack) return std::nullopt;
  return geo::dot(e2, q) * inv;
}

geo::Box3 cube_around(const geo::Point3& c, double r) {
  geo::Box3 b;
  b.extend(geo::Point3{c[0] - r, c[1] - r, c[2] - r});
  b.extend(geo::Point3{c[0] + r, c[1] + r, c[2] + r});
  return b;
}

}  // namespace

geo::Point3 closest_point_on_triangle(const geo::Point3& q, const geo::Point3& a, const geo::Point3& b,
                                      const geo::Point3& c) {
  // Ericson, Real-Time Collision Detection, 5.1.5: by the Voronoi regions of the corners, the
  // sides and the face.
  const geo::Vec3 ab = geo::sub(b, a), ac = geo::sub(c, a), ap = geo::sub(q, a);
  const double d1 = geo::dot(ab, ap), d2 = geo::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const geo::Vec3 bp = geo::sub(q, b);
  const double d3 = geo::dot(ab, bp), d4 = geo::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return geo::add(a, geo::scale(ab, d1 / (d1 - d3)));
  const geo::Vec3 cp = geo::sub(q, c);
  const double d5 = geo::dot(ab, cp), d6 = geo::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return geo::add(a, geo::scale(ac, d2 / (d2 - d6)));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return geo::add(b, geo::scale(geo::sub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6))));
  const double denom = 1.0 / (va + vb + vc);
  return geo::add(a, geo::add(geo::scale(ab, vb * denom), geo::scale(ac, vc * denom)));
}

std::optional<geo::Vec3> sharp_corner_move(std::span<const geo::Point3> points,
                                           std::span<const std::array<index_t, 3>> triangles,
                                           const geo::BoxTree& tree, index_t node, const geo::Vec3& d) {
  const geo::Point3& p = points[node];
  const geo::Point3 moved = geo::add(p, d);
  const double size = geo::norm(tree.bounds().size());
  const double eps = 1e-10 * size;
  // q1: the closest point of S to the moved position; p itself is on S, so it is no farther.
  const double reach = geo::norm(d);
  geo::Point3 q1 = p;
  double best = reach * reach;
  std::size_t best_tri = std::numeric_limits<std::size_t>::max();
  tree.for_each_overlap(cube_around(moved, reach), [&](index_t i) {
    const auto& t = triangles[i];
    const geo::Point3 c = closest_point_on_triangle(moved, points[t[0]], points[t[1]], points[t[2]]);
    const double d2 = geo::distance2(c, moved);
    if (d2 < best || (d2 == best && i < best_tri)) {  // ties: the smallest triangle index
      best = d2;
      best_tri = i;
      q1 = c;
    }
  });
  const double len = std::sqrt(best);
  if (!(len > eps)) return std::nullopt;
  const geo::Vec3 u = geo::scale(geo::sub(q1, moved), 1.0 / len);
  // q2: the first point of S on the ray q1 + s u, s > 0 (hits at q1 itself excluded). Every
  // point of S lies within `size` of q1.
  geo::Box3 query;
  query.extend(q1);
  query.extend(geo::add(q1, geo::scale(u, 2 * size)));
  double s2 = std::numeric_limits<double>::infinity();
  tree.for_each_overlap(query, [&](index_t i) {
    const auto& t = triangles[i];
    if (const auto s = line_hit(q1, u, points[t[0]], points[t[1]], points[t[2]]); s && *s > eps) s2 = std::min(s2, *s);
  });
  const double s = std::isfinite(s2) ? 0.5 * s2 : 0.2 * len;
  return geo::sub(geo::add(q1, geo::scale(u, s)), p);
}

std::optional<geo::Vec3> kernel_direction(std::span<const geo::Vec3> normals, const geo::Vec3& start) {
  if (normals.empty()) return std::nullopt;
  auto worst = [&](const geo::Vec3& d, std::size_t& at) {
    double m = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < normals.size(); ++i)
      if (const double v = geo::dot(d, normals[i]); v < m) {
        m = v;
        at = i;
      }
    return m;
  };
  geo::Vec3 d = start;
  geo::Vec3 best = start;
  double best_margin = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < 400; ++k) {
    const double len = geo::norm(d);
    if (!(len > 0)) break;
    d = geo::scale(d, 1.0 / len);
    std::size_t at = 0;
    const double m = worst(d, at);
    if (m > best_margin) {
      best_margin = m;
      best = d;
    }
    d = geo::add(d, geo::scale(normals[at], 1.0 / std::sqrt(k + 1.0)));
  }
  if (!(best_margin > 0)) return std::nullopt;
  return best;
}

}  // namespace nhmd::insert
