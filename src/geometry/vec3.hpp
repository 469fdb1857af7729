// Small vector math on the points nhmd stores (std::array<double, 3>, as in MeshArrays):
// differences, dot and cross products, squared distances and axis-aligned boxes.
// Nothing here decides a topological sign: that is the job of predicates.hpp.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>

namespace nhmd::geo {

using Point3 = std::array<double, 3>;
using Vec3 = std::array<double, 3>;
using Point2 = std::array<double, 2>;

[[nodiscard]] constexpr Vec3 sub(const Point3& a, const Point3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
[[nodiscard]] constexpr Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
[[nodiscard]] constexpr Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
[[nodiscard]] constexpr double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
[[nodiscard]] constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
[[nodiscard]] constexpr double norm2(const Vec3& a) { return dot(a, a); }
[[nodiscard]] inline double norm(const Vec3& a) { return std::sqrt(norm2(a)); }
[[nodiscard]] constexpr double distance2(const Point3& a, const Point3& b) { return norm2(sub(a, b)); }
[[nodiscard]] constexpr Point3 midpoint(const Point3& a, const Point3& b) {
  return {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
}
/// The 2D point obtained by dropping coordinate `axis` (0, 1 or 2) and keeping the other two
/// in cyclic order: axis 0 -> (y, z), 1 -> (z, x), 2 -> (x, y). Cyclic order keeps the sign
/// of the projected orientation equal to the sign of the normal's `axis` component.
[[nodiscard]] constexpr Point2 project(const Point3& p, int axis) {
  return {p[(axis + 1) % 3], p[(axis + 2) % 3]};
}

/// Closed axis-aligned box. A default box is empty (lo > hi) and contains nothing.
struct Box3 {
  Point3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
            std::numeric_limits<double>::infinity()};
  Point3 hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
            -std::numeric_limits<double>::infinity()};

  [[nodiscard]] bool empty() const { return lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2]; }
  void extend(const Point3& p) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  void extend(const Box3& b) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], b.lo[k]);
      hi[k] = std::max(hi[k], b.hi[k]);
    }
  }
  /// Closed containment (a point on a face of the box is contained). Exact.
  [[nodiscard]] bool contains(const Point3& p) const {
    return lo[0] <= p[0] && p[0] <= hi[0] && lo[1] <= p[1] && p[1] <= hi[1] && lo[2] <= p[2] && p[2] <= hi[2];
  }
  /// Closed overlap (touching boxes overlap). Exact.
  [[nodiscard]] bool overlaps(const Box3& b) const {
    return lo[0] <= b.hi[0] && b.lo[0] <= hi[0] && lo[1] <= b.hi[1] && b.lo[1] <= hi[1] && lo[2] <= b.hi[2] &&
           b.lo[2] <= hi[2];
  }
  [[nodiscard]] Point3 center() const { return midpoint(lo, hi); }
  [[nodiscard]] Vec3 size() const { return sub(hi, lo); }
};

[[nodiscard]] inline Box3 bounding_box(std::span<const Point3> points) {
  Box3 b;
  for (const Point3& p : points) b.extend(p);
  return b;
}
[[nodiscard]] inline Box3 bounding_box(const Point3& a, const Point3& b, const Point3& c) {
  Box3 r;
  r.extend(a);
  r.extend(b);
  r.extend(c);
  return r;
}

}  // namespace nhmd::geo
