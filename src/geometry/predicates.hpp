// Exact geometric predicates: orient2d and orient3d with a floating-point filter (Shewchuk's
// proven error bounds, evaluated on the actual terms) and an exact fallback (floating-point
// expansions, GMP rationals for extreme magnitudes: predicates.cpp),
// plus the symbolic perturbation (Simulation of Simplicity) the ray-parity inside test uses.
//
// Sign conventions (pinned by tests/geometry/predicates_test.cpp):
//   orient2d(a, b, c) = sign det(b - a, c - a): +1 iff a, b, c turn counter-clockwise.
//                      Same sign as Shewchuk's orient2d and CGAL::orientation (2D).
//   orient3d(a, b, c, d) = sign det(b - a, c - a, d - a): +1 iff d lies on the side of the
//                      plane (a, b, c) towards which (b - a) x (c - a) points, i.e. above the
//                      plane when a, b, c are seen counter-clockwise. Same sign as
//                      CGAL::orientation(a, b, c, d); OPPOSITE to Shewchuk's/TetGen's orient3d.
//   A positive tetrahedron of cell_type.hpp (nodes 0,1,2,3) has orient3d(p0,p1,p2,p3) = +1.
// Preconditions: finite coordinates (NaN/inf are the caller's fault: readers reject them).
// Results are exact for every finite input, underflow and overflow included (the filter
// declines and the exact path decides).
#pragma once
#include <cmath>

#include "geometry/vec3.hpp"

namespace nhmd::geo {

namespace detail {
inline constexpr double kEps = 0x1p-53;  // half an ulp of 1: Shewchuk's epsilon
inline constexpr double kOrient2dBound = (3.0 + 16.0 * kEps) * kEps;
inline constexpr double kOrient3dBound = (7.0 + 56.0 * kEps) * kEps;
// Absolute slack that covers the error of gradual underflow (at most a few times 2^-1074 over
// the dozen operations of a filter), which Shewchuk's relative bound does not include.
inline constexpr double kUnderflowSlack = 0x1p-1000;
inline constexpr int sign_of(double v) { return (v > 0) - (v < 0); }
}  // namespace detail

/// Exact sign of det(b - a, c - a) without the floating-point filter (expansions or rationals,
/// after shortcuts for obvious exact zeros). For tests and for the filter's fallback.
[[nodiscard]] int orient2d_exact(const Point2& a, const Point2& b, const Point2& c);
/// Exact sign of det(b - a, c - a, d - a) without the floating-point filter (as above).
[[nodiscard]] int orient3d_exact(const Point3& a, const Point3& b, const Point3& c, const Point3& d);

/// Exact sign of det(b - a, c - a): +1 counter-clockwise, -1 clockwise, 0 collinear.
[[nodiscard]] inline int orient2d(const Point2& a, const Point2& b, const Point2& c) {
  const double detleft = (a[0] - c[0]) * (b[1] - c[1]);
  const double detright = (a[1] - c[1]) * (b[0] - c[0]);
  const double det = detleft - detright;
  const double bound = detail::kOrient2dBound * (std::fabs(detleft) + std::fabs(detright)) + detail::kUnderflowSlack;
  if (det > bound) return 1;   // NaN/inf from overflow fail both tests and go exact
  if (-det > bound) return -1;
  return orient2d_exact(a, b, c);
}

/// Exact sign of det(b - a, c - a, d - a); see the convention at the top of this file.
[[nodiscard]] inline int orient3d(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  // Shewchuk's filter for his orient3d (= -ours), term by term as in predicates.c.
  const double adx = a[0] - d[0], bdx = b[0] - d[0], cdx = c[0] - d[0];
  const double ady = a[1] - d[1], bdy = b[1] - d[1], cdy = c[1] - d[1];
  const double adz = a[2] - d[2], bdz = b[2] - d[2], cdz = c[2] - d[2];
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * std::fabs(adz) +
                           (std::fabs(cdxady) + std::fabs(adxcdy)) * std::fabs(bdz) +
                           (std::fabs(adxbdy) + std::fabs(bdxady)) * std::fabs(cdz);
  const double bound = detail::kOrient3dBound * permanent + detail::kUnderflowSlack;
  if (det > bound) return -1;
  if (-det > bound) return 1;
  return orient3d_exact(a, b, c, d);
}

/// orient2d of the projections dropping coordinate `axis` (see project() in vec3.hpp): the
/// sign of the `axis` component of (b - a) x (c - a).
[[nodiscard]] inline int orient2d_projected(const Point3& a, const Point3& b, const Point3& c, int axis) {
  return orient2d(project(a, axis), project(b, axis), project(c, axis));
}

/// Simulation of Simplicity for a query point: the sign of orient2d(a, b, q') where
/// q' = q + (e, e^2) for an infinitesimal e > 0. Never 0 unless a == b. The perturbed sign is
/// orient2d(a, b, q) when that is non-zero, else sign(a[1] - b[1]), else sign(b[0] - a[0]).
/// Antisymmetric in (a, b) like orient2d, so two triangles sharing an edge see it consistently.
[[nodiscard]] inline int orient2d_perturbed_query(const Point2& a, const Point2& b, const Point2& q) {
  if (const int s = orient2d(a, b, q); s != 0) return s;
  if (const int s = detail::sign_of(a[1] - b[1]); s != 0) return s;
  return detail::sign_of(b[0] - a[0]);
}

/// Counters of the exact evaluations (the filter declined: floating-point expansions, or GMP
/// rationals outside their range) since program start (all threads), for benchmarks; exact
/// zeros recognised directly (repeated points, points on one axis-parallel line or plane) are
/// not counted.
struct PredicateStats {
  unsigned long long orient2d_exact = 0;
  unsigned long long orient3d_exact = 0;
};
[[nodiscard]] PredicateStats predicate_stats();

}  // namespace nhmd::geo
