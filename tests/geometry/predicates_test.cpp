// Exact predicates: sign conventions pinned, exactness on near-degenerate inputs (against an
// independent GMP evaluation), underflow/overflow, symmetries, and the SoS tie-break.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <random>

#include "exact_reference.hpp"
#include "geometry/predicates.hpp"
#include "mesh/cell_type.hpp"

namespace nhmd::geo {
namespace {

using test::ref_orient2d;
using test::ref_orient3d;

TEST(Predicates, Orient2dConventionCounterClockwiseIsPositive) {
  EXPECT_EQ(orient2d({0, 0}, {1, 0}, {0, 1}), 1);
  EXPECT_EQ(orient2d({0, 0}, {0, 1}, {1, 0}), -1);
  EXPECT_EQ(orient2d({0, 0}, {1, 1}, {2, 2}), 0);
}

TEST(Predicates, Orient3dConventionMatchesCgalAndIsOppositeToShewchuk) {
  const Point3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0}, above{0, 0, 1}, below{0, 0, -1};
  EXPECT_EQ(orient3d(a, b, c, above), 1);   // d above the ccw plane (a, b, c): CGAL POSITIVE
  EXPECT_EQ(orient3d(a, b, c, below), -1);
  EXPECT_EQ(orient3d(a, b, c, Point3{5, -3, 0}), 0);
  // Shewchuk's orient3d is det(a-d, b-d, c-d): computed here by hand it has the other sign.
  const Vec3 ad = sub(a, above), bd = sub(b, above), cd = sub(c, above);
  EXPECT_LT(dot(ad, cross(bd, cd)), 0.0);
  EXPECT_EQ(ref_orient3d(a, b, c, above), 1);
}

TEST(Predicates, PositiveTetrahedronOfTheCellTableIsPositive) {
  // The unit tetrahedron in the internal node order has positive volume (cell_type.hpp), and
  // its local faces are listed outward: the opposite node is below each face.
  const std::array<Point3, 4> p{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  EXPECT_EQ(orient3d(p[0], p[1], p[2], p[3]), 1);
  const auto& d = descriptor(CellType::tetrahedron);
  for (int f = 0; f < d.num_faces; ++f) {
    const auto& lf = d.faces[f];
    int opposite = 0 + 1 + 2 + 3 - lf.nodes[0] - lf.nodes[1] - lf.nodes[2];
    EXPECT_EQ(orient3d(p[lf.nodes[0]], p[lf.nodes[1]], p[lf.nodes[2]], p[opposite]), -1) << "face " << f;
  }
}

TEST(Predicates, Orient2dNearCollinearGridIsExact) {
  // Shewchuk's classic stress test: points within a few ulps of the line y = x.
  const Point2 b{12, 12}, c{24, 24};
  int zeros = 0, pos = 0, neg = 0;
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      double x = 0.5, y = 0.5;
      for (int k = 0; k < i; ++k) x = std::nextafter(x, 1.0);
      for (int k = 0; k < j; ++k) y = std::nextafter(y, 1.0);
      const Point2 a{x, y};
      const int s = orient2d(a, b, c);
      ASSERT_EQ(s, ref_orient2d(a, b, c)) << "i=" << i << " j=" << j;
      ASSERT_EQ(s, orient2d_exact(a, b, c));
      zeros += s == 0;
      pos += s > 0;
      neg += s < 0;
    }
  // The grid must really contain all three outcomes, or it tests nothing.
  EXPECT_GT(zeros, 0);
  EXPECT_GT(pos, 0);
  EXPECT_GT(neg, 0);
}

TEST(Predicates, Orient3dNearCoplanarIsExact) {
  // d close to the plane through three points with "ugly" coordinates, nudged by ulps.
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-1, 1);
  int zeros = 0, pos = 0, neg = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Point3 a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)}, c{u(rng), u(rng), u(rng)};
    // A point on the segment a..b (rounded: within an ulp of the plane) and a midpoint.
    const double t = u(rng) * 0.5 + 0.5;
    Point3 d = add(a, scale(sub(b, a), t));
    if (trial % 3 == 0) d = midpoint(a, c);
    for (int k = 0; k < 3; ++k)
      for (int step = -2; step <= 2; ++step) {
        Point3 e = d;
        for (int s = 0; s < std::abs(step); ++s) e[k] = std::nextafter(e[k], step > 0 ? 2.0 : -2.0);
        const int got = orient3d(a, b, c, e);
        ASSERT_EQ(got, ref_orient3d(a, b, c, e)) << "seed 12345 trial " << trial;
        zeros += got == 0;
        pos += got > 0;
        neg += got < 0;
      }
  }
  EXPECT_GT(zeros, 0);
  EXPECT_GT(pos, 0);
  EXPECT_GT(neg, 0);
}

TEST(Predicates, ExactlyCoplanarIntegerPointsGiveZero) {
  // Points of the plane x + 2y + 3z = 6 with large integer coordinates.
  const Point3 a{6, 0, 0}, b{0, 3, 0}, c{0, 0, 2};
  const Point3 d{6.0 - 3.6e15, 3e14, 1e15};
  EXPECT_EQ(ref_orient3d(a, b, c, d), 0);
  EXPECT_EQ(orient3d(a, b, c, d), 0);
}

TEST(Predicates, TinyAndHugeMagnitudesAreExact) {
  // Underflowing products (1e-200 squared) and overflowing ones (1e200 cubed).
  for (double s : {1e-200, 1e-310, 1e200, 1e300}) {
    const Point2 a{0, 0}, b{s, s}, c{2 * s, std::nextafter(2 * s, 0.0)};
    EXPECT_EQ(orient2d(a, b, c), ref_orient2d(a, b, c)) << s;
    EXPECT_EQ(orient2d(a, b, c), -1) << s;
    const Point3 p{0, 0, 0}, q{s, 0, 0}, r{0, s, 0}, t{s, s, std::nextafter(0.0, 1.0)};
    EXPECT_EQ(orient3d(p, q, r, t), ref_orient3d(p, q, r, t)) << s;
    EXPECT_EQ(orient3d(p, q, r, t), 1) << s;
  }
}

// The exact path alone (no filter in front), on nearly degenerate inputs at every magnitude:
// inside [2^-200, 2^200] it runs in floating-point expansions, outside in GMP rationals, and
// both must give the rational reference's sign. Points are exactly coplanar (collinear in 2D)
// integer combinations scaled by a power of two, or rounded points of a random plane, then
// half of them nudged by a few ulps: exact zeros and signs decided by the last bit are common.
TEST(Predicates, ExactPathAgreesWithTheReferenceAtEveryMagnitude) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> big(-(1 << 20), 1 << 20), small(-3, 3), nudge(-2, 2), axis(0, 2);
  int zeros = 0, pos = 0, neg = 0, zeros2 = 0;
  for (int e : {0, -199, -201, -250, 199, 201, -30, 40}) {
    const double two_e = std::ldexp(1.0, e);
    for (int trial = 0; trial < 3000; ++trial) {
      Point3 a, b, c, d;
      if (trial % 2 == 0) {  // exact: integers times 2^e
        auto ip = [&] { return std::array<double, 3>{double(big(rng)), double(big(rng)), double(big(rng))}; };
        const auto A = ip(), B = ip(), C = ip();
        const double s = small(rng), t = small(rng);
        for (int k = 0; k < 3; ++k) {
          a[k] = A[k] * two_e;
          b[k] = B[k] * two_e;
          c[k] = C[k] * two_e;
          d[k] = (A[k] + s * (B[k] - A[k]) + t * (C[k] - A[k])) * two_e;
        }
      } else {  // rounded: a random plane
        auto pt = [&] { return Point3{u(rng) * two_e, u(rng) * two_e, u(rng) * two_e}; };
        a = pt(), b = pt(), c = pt();
        d = add(a, add(scale(sub(b, a), u(rng)), scale(sub(c, a), u(rng))));
      }
      if (trial % 4 >= 2) {
        const int k = axis(rng);
        for (int n = nudge(rng); n != 0; n += n > 0 ? -1 : 1) d[k] = std::nextafter(d[k], n > 0 ? HUGE_VAL : -HUGE_VAL);
      }
      const int got = orient3d_exact(a, b, c, d);
      ASSERT_EQ(got, ref_orient3d(a, b, c, d)) << "seed 20261213 2^" << e << " trial " << trial;
      zeros += got == 0;
      pos += got > 0;
      neg += got < 0;
      // 2D: (a, b, d) projected, and the collinear integer point a + s (b - a).
      const Point2 p{a[0], a[1]}, q{b[0], b[1]}, r{d[0], d[1]};
      const Point2 m{2 * a[0] - b[0], 2 * a[1] - b[1]};
      for (const Point2& x : {r, m}) {
        const int g2 = orient2d_exact(p, q, x);
        ASSERT_EQ(g2, ref_orient2d(p, q, x)) << "seed 20261213 2^" << e << " trial " << trial;
        zeros2 += g2 == 0;
      }
    }
  }
  EXPECT_GT(zeros, 1000);
  EXPECT_GT(pos, 1000);
  EXPECT_GT(neg, 1000);
  EXPECT_GT(zeros2, 1000);
}

/// A double from a few integer bits times a power of two: degeneracies are frequent.
rc::Gen<double> coordinate() {
  return rc::gen::map(rc::gen::pair(rc::gen::inRange(-8, 9), rc::gen::inRange(-3, 4)),
                      [](std::pair<int, int> m) { return std::ldexp(static_cast<double>(m.first), m.second); });
}
rc::Gen<Point3> point3() {
  return rc::gen::map(rc::gen::tuple(coordinate(), coordinate(), coordinate()), [](std::tuple<double, double, double> t) {
    return Point3{std::get<0>(t), std::get<1>(t), std::get<2>(t)};
  });
}
rc::Gen<Point3> wild_point3() {  // arbitrary doubles, any magnitude
  return rc::gen::map(rc::gen::tuple(rc::gen::arbitrary<double>(), rc::gen::arbitrary<double>(),
                                     rc::gen::arbitrary<double>()),
                      [](std::tuple<double, double, double> t) {
                        auto fin = [](double v) { return std::isfinite(v) ? v : 1.0; };
                        return Point3{fin(std::get<0>(t)), fin(std::get<1>(t)), fin(std::get<2>(t))};
                      });
}

RC_GTEST_PROP(PredicatesProperty, Orient3dAgreesWithRationalReference, ()) {
  const auto a = *point3(), b = *point3(), c = *point3(), d = *point3();
  RC_ASSERT(orient3d(a, b, c, d) == ref_orient3d(a, b, c, d));
}

RC_GTEST_PROP(PredicatesProperty, Orient3dAgreesOnArbitraryDoubles, ()) {
  const auto a = *wild_point3(), b = *wild_point3(), c = *wild_point3(), d = *wild_point3();
  RC_ASSERT(orient3d(a, b, c, d) == ref_orient3d(a, b, c, d));
}

RC_GTEST_PROP(PredicatesProperty, Orient3dSymmetries, ()) {
  const auto a = *point3(), b = *point3(), c = *point3(), d = *point3();
  const int s = orient3d(a, b, c, d);
  RC_ASSERT(orient3d(b, a, c, d) == -s);
  RC_ASSERT(orient3d(b, c, a, d) == s);
  RC_ASSERT(orient3d(a, b, d, c) == -s);
  RC_ASSERT(orient3d(d, a, b, c) == -s);  // moving d to the front is an odd permutation
}

RC_GTEST_PROP(PredicatesProperty, Orient2dAgreesWithRationalReference, ()) {
  const auto a = *point3(), b = *point3(), c = *point3();
  const Point2 a2{a[0], a[1]}, b2{b[0], b[1]}, c2{c[0], c[1]};
  const int s = orient2d(a2, b2, c2);
  RC_ASSERT(s == ref_orient2d(a2, b2, c2));
  RC_ASSERT(orient2d(b2, a2, c2) == -s);
  RC_ASSERT(orient2d(b2, c2, a2) == s);
  // The projected orientation is the matching component of the normal.
  const Vec3 n = cross(sub(b, a), sub(c, a));
  for (int axis = 0; axis < 3; ++axis) RC_ASSERT(orient2d_projected(a, b, c, axis) == ((n[axis] > 0) - (n[axis] < 0)));
}

RC_GTEST_PROP(PredicatesProperty, PerturbedQueryMatchesATinyRealPerturbation, ()) {
  // Inputs are multiples of 1/8 below 8 in size, so a real shift by (2^-80, 2^-160) is small
  // enough to behave like the infinitesimal one: compare with the exact sign of that.
  const auto a3 = *point3(), b3 = *point3(), q3 = *point3();
  const Point2 a{a3[0], a3[1]}, b{b3[0], b3[1]}, q{q3[0], q3[1]};
  const int s = orient2d_perturbed_query(a, b, q);
  if (a == b) {
    RC_ASSERT(s == 0);
    return;
  }
  RC_ASSERT(s != 0);
  RC_ASSERT(orient2d_perturbed_query(b, a, q) == -s);
  using test::Q;
  const Q e(std::ldexp(1.0, -80)), e2(std::ldexp(1.0, -160));
  const Q ax(a[0]), ay(a[1]), bx(b[0]), by(b[1]);
  const Q qx = Q(q[0]) + e, qy = Q(q[1]) + e2;
  const Q det = (bx - ax) * (qy - ay) - (by - ay) * (qx - ax);
  RC_ASSERT(det.sign() == s);
}

TEST(Predicates, FilterHandlesEasyCasesWithoutTheExactPath) {
  const auto before = predicate_stats();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int sum = 0;
  for (int i = 0; i < 1000; ++i) sum += orient3d({u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)},
                                                 {u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)});
  const auto after = predicate_stats();
  EXPECT_EQ(after.orient3d_exact, before.orient3d_exact) << sum;
}

}  // namespace
}  // namespace nhmd::geo
