// The sharp-corner repair of S' (offset_repair.hpp).
#include "insert/offset_repair.hpp"

#include <algorithm>
#include <cmath>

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

}  // namespace

std::optional<geo::Vec3> sharp_corner_move(std::span<const geo::Point3> points,
                                           std::span<const std::array<index_t, 3>> triangles,
                                           const geo::BoxTree& tree, index_t node, const geo::Vec3& d) {
  const geo::Point3& p = points[node];
  const double t = geo::norm(d);
  if (!(t > 0)) return std::nullopt;
  const geo::Vec3 u = geo::scale(d, 1.0 / t);
  const geo::Box3 bounds = tree.bounds();
  const double size = geo::norm(bounds.size());
  const double eps = 1e-10 * std::max(size, t);
  // Every point of S lies within `size` of p (p is on S): the line beyond that meets nothing.
  const double reach = 2 * size + t;
  geo::Box3 query;
  query.extend(geo::add(p, geo::scale(u, t)));
  query.extend(geo::add(p, geo::scale(u, -reach)));
  std::vector<double> hits{0.0};  // p itself
  tree.for_each_overlap(query, [&](index_t i) {
    const auto& tri = triangles[i];
    if (tri[0] == node || tri[1] == node || tri[2] == node) return;
    if (const auto s = line_hit(p, u, points[tri[0]], points[tri[1]], points[tri[2]]); s && *s <= t + eps)
      hits.push_back(*s);
  });
  std::sort(hits.begin(), hits.end());
  // s1: the largest hit not beyond the moved position; s2: the next one below it (hits within
  // eps of each other are one intersection, e.g. a side shared by two triangles).
  const auto first = std::upper_bound(hits.begin(), hits.end(), t + eps);
  const double s1 = *(first - 1);  // hits[0] = 0 <= t always
  double s2 = 0;
  bool second = false;
  for (auto it = first - 1; it != hits.begin();) {
    --it;
    if (*it < s1 - eps) {
      s2 = *it;
      second = true;
      break;
    }
  }
  const double s = second ? 0.5 * (s1 + s2) : s1 - 0.2 * (t - s1);
  if (!(std::abs(s) > eps)) return std::nullopt;
  return geo::scale(u, s);
}

}  // namespace nhmd::insert
