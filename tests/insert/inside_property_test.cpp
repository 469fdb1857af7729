// RapidCheck properties of the inside test: agreement with independent references (exact
// plane tests on random convex polyhedra with integer vertices, so rays through vertices and
// edges and points on faces are frequent; unions of disjoint ones; an analytic torus away from
// its surface), agreement with the all-triangles baseline, and invariance under permuting the
// triangles, rotating their corners, mirroring x (the ray then points the other way) and
// exchanging axes.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>

#include "inside_shapes_test.hpp"
#include "insert/inside.hpp"

namespace nhmd::insert {
namespace {

using geo::Point3;
using test::TriSurface;

rc::Gen<int> small(int lo, int hi) { return rc::gen::inRange(lo, hi + 1); }
rc::Gen<Point3> grid_point(int lo, int hi) {  // half-integers: on planes, edges and vertices
  return rc::gen::map(rc::gen::tuple(small(2 * lo, 2 * hi), small(2 * lo, 2 * hi), small(2 * lo, 2 * hi)),
                      [](std::tuple<int, int, int> t) {
                        return Point3{std::get<0>(t) / 2.0, std::get<1>(t) / 2.0, std::get<2>(t) / 2.0};
                      });
}

/// A random convex polyhedron with integer vertices: a tetrahedron, an octahedron or a box.
rc::Gen<TriSurface> convex_shape() {
  return rc::gen::exec([] {
    const int kind = *small(0, 2);
    if (kind == 0) {
      Point3 a = *grid_point(-3, 3), b = *grid_point(-3, 3), c = *grid_point(-3, 3), d = *grid_point(-3, 3);
      for (Point3* p : {&a, &b, &c, &d})
        for (double& v : *p) v = std::round(v);
      if (geo::orient3d(a, b, c, d) != 0) return test::tetra(a, b, c, d);
      // Flat draw: fall through to an octahedron (RC_PRE would discard too many cases).
    }
    Point3 c = *grid_point(-2, 2);
    for (double& v : c) v = std::round(v);
    const Point3 r{double(*small(1, 3)), double(*small(1, 3)), double(*small(1, 3))};
    if (kind <= 1) return test::octahedron(c, r);
    return test::split_quads(test::quad_box_surface(geo::sub(c, r), geo::add(c, r), *small(1, 2)));
  });
}

Side reference_side(int s) { return static_cast<Side>(s); }

RC_GTEST_PROP(InsideProperty, AgreesWithPlaneTestsOnRandomConvexPolyhedra, ()) {
  const TriSurface s = *convex_shape();
  const InsideTest t(s.points, s.triangles);
  for (int i = 0; i < 40; ++i) {
    Point3 p = *grid_point(-4, 4);
    if (i % 4 == 0) p = s.points[*rc::gen::inRange<std::size_t>(0, s.points.size())];  // a vertex
    if (i % 4 == 1) {  // same y, z as a vertex: the ray runs into it
      const Point3 v = s.points[*rc::gen::inRange<std::size_t>(0, s.points.size())];
      p[1] = v[1];
      p[2] = v[2];
    }
    const Side want = reference_side(test::convex_side(s, p));
    RC_ASSERT(t.classify(p) == want);
    RC_ASSERT(classify_brute_force(s.points, s.triangles, p) == want);
  }
}

RC_GTEST_PROP(InsideProperty, AgreesOnUnionsOfDisjointConvexPolyhedra, ()) {
  // Three shapes shifted apart along x (rays from the first cross the others) and along y.
  TriSurface u;
  std::vector<TriSurface> parts;
  for (int k = 0; k < 3; ++k) {
    TriSurface s = *convex_shape();
    for (auto& p : s.points) {
      p[0] += 20.0 * k;
      p[1] += (k == 2 ? 0.5 : 0.0);
    }
    parts.push_back(s);
    test::append(u, s);
  }
  const InsideTest t(u.points, u.triangles);
  for (int i = 0; i < 40; ++i) {
    Point3 p = *grid_point(-4, 4);
    p[0] += 20.0 * *small(0, 2);
    int want = 0;  // the parts are disjoint: at most one says inside or boundary
    for (const auto& s : parts)
      if (const int side = test::convex_side(s, p); side != 0) want = side;
    RC_ASSERT(t.classify(p) == reference_side(want));
  }
}

/// The same surface after a transformation that maps doubles to doubles exactly.
TriSurface transformed(const TriSurface& s, int perm, bool mirror_x) {
  TriSurface o = s;
  static constexpr int axes[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {1, 0, 2}, {0, 2, 1}, {2, 1, 0}};
  for (auto& p : o.points) {
    const Point3 q = p;
    for (int k = 0; k < 3; ++k) p[k] = q[axes[perm][k]];
    if (mirror_x) p[0] = -p[0];
  }
  return o;
}

RC_GTEST_PROP(InsideProperty, InvariantUnderPermutationsMirrorsAndAxisExchanges, ()) {
  const TriSurface s = *rc::gen::oneOf(convex_shape(), rc::gen::just(test::torus(3, 1, 12, 8)));
  std::vector<Point3> pts;
  for (int i = 0; i < 30; ++i) pts.push_back(*grid_point(-4, 4));
  for (const Point3& v : s.points) pts.push_back(v);
  const auto base = InsideTest(s.points, s.triangles).classify(pts);
  // Shuffled triangles with rotated corners.
  TriSurface sh = s;
  const auto order = *rc::gen::unique<std::vector<int>>(static_cast<std::size_t>(sh.triangles.size()),
                                                        rc::gen::inRange<int>(0, static_cast<int>(sh.triangles.size())));
  for (std::size_t i = 0; i < order.size(); ++i) {
    auto t = s.triangles[order[i]];
    std::rotate(t.begin(), t.begin() + (i % 3), t.end());
    sh.triangles[i] = t;
  }
  RC_ASSERT(InsideTest(sh.points, sh.triangles).classify(pts) == base);
  const int perm = *small(0, 5);
  const bool mirror = *rc::gen::arbitrary<bool>();
  const TriSurface tr = transformed(s, perm, mirror);
  std::vector<Point3> tp;
  for (const Point3& p : pts) tp.push_back(transformed(TriSurface{{p}, {}}, perm, mirror).points[0]);
  RC_ASSERT(InsideTest(tr.points, tr.triangles).classify(tp) == base);
}

RC_GTEST_PROP(InsideProperty, TorusAgreesWithTheAnalyticSideAwayFromTheSurface, ()) {
  // A fine torus: points farther than the chord error from the smooth torus must agree with
  // (sqrt(x^2 + y^2) - R)^2 + z^2 < r^2; points on the mesh's vertices are boundary.
  static const TriSurface tor = test::torus(2, 0.75, 64, 32);
  static const InsideTest t(tor.points, tor.triangles);
  const double R = 2, r = 0.75, margin = 0.01;
  for (int i = 0; i < 50; ++i) {
    const Point3 p{*rc::gen::inRange(-3000, 3001) / 1000.0, *rc::gen::inRange(-3000, 3001) / 1000.0,
                   *rc::gen::inRange(-1000, 1001) / 1000.0};
    const double d = std::hypot(std::hypot(p[0], p[1]) - R, p[2]) - r;
    if (std::fabs(d) < margin) continue;
    RC_ASSERT(t.classify(p) == (d < 0 ? Side::inside : Side::outside));
  }
  const auto& v = tor.points[*rc::gen::inRange<std::size_t>(0, tor.points.size())];
  RC_ASSERT(t.classify(v) == Side::boundary);
}

RC_GTEST_PROP(InsideProperty, GridAgreesWithTheAllTrianglesBaseline, ()) {
  static const TriSurface tor = test::torus(2, 0.75, 24, 12);
  static const InsideTest t(tor.points, tor.triangles);
  for (int i = 0; i < 50; ++i) {
    Point3 p{*rc::gen::inRange(-300, 301) / 100.0, *rc::gen::inRange(-300, 301) / 100.0,
             *rc::gen::inRange(-100, 101) / 100.0};
    if (i % 5 == 0) {  // on a vertex's ray, or on the midpoint of an edge
      const auto& tri = tor.triangles[*rc::gen::inRange<std::size_t>(0, tor.triangles.size())];
      p[1] = tor.points[tri[0]][1];
      p[2] = tor.points[tri[0]][2];
      if (i % 10 == 0) p = geo::midpoint(tor.points[tri[0]], tor.points[tri[1]]);
    }
    RC_ASSERT(t.classify(p) == classify_brute_force(tor.points, tor.triangles, p));
  }
}

}  // namespace
}  // namespace nhmd::insert
