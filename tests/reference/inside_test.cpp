// The two inside oracles (CGAL Side_of_triangle_mesh, TetGen tetrahedralization + exact
// location) agree on thousands of random and degenerate points: on cubes with grid-aligned
// points (rays through vertices and along edges, points in face planes and on the surface),
// a sphere and a torus (surface vertices, edge midpoints, rays through vertices).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "generators/box.hpp"
#include "mesh_cases.hpp"
#include "mesh/error.hpp"
#include "reference/inside.hpp"
#include "reference/tetgen_wrap.hpp"
#include "reference/validity.hpp"

namespace nhmd::test {
namespace {
using P = std::array<double, 3>;

/// A closed surface of quads on a (u,v) grid, periodic in u and (for a torus) in v; poles
/// collapse to one node each when `poles` is set (sphere).
ref::Surface param_surface(int nu, int nv, bool poles, const std::function<P(double, double)>& f) {
  Builder b;
  auto node = [&](int i, int j) {
    const double u = 2 * std::numbers::pi * (i % nu) / nu;
    const double v = poles ? std::numbers::pi * j / nv : 2 * std::numbers::pi * (j % nv) / nv;
    if (poles && (j == 0 || j == nv)) return b.node(f(0, v));
    return b.node(f(u, v));
  };
  ref::Surface s;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const index_t a = node(i, j), c = node(i + 1, j), d = node(i + 1, j + 1), e = node(i, j + 1);
      if (a != c && a != d) s.triangles.push_back({a, c, d});
      if (a != d && d != e) s.triangles.push_back({a, d, e});
    }
  s.points = b.m.points;
  return s;
}

void expect_agreement(const ref::Surface& s, const std::vector<P>& pts, const char* what) {
  const ref::Verdict v = ref::compare_inside(s, pts);
  std::string why;
  for (const auto& o : v.offenders) why += o.detail + "\n";
  EXPECT_TRUE(v.passed()) << what << ": " << v.violations << " disagreements\n" << why;
  EXPECT_GT(v.tallies.at("inside"), 0) << what;
  EXPECT_GT(v.tallies.at("outside"), 0) << what;
}

std::vector<P> random_points(std::uint64_t seed, std::size_t n, double lo, double hi) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<P> p(n);
  for (auto& x : p) x = {u(rng), u(rng), u(rng)};
  return p;
}

TEST(Inside, CubeWithGridAlignedPoints) {
  const ref::Surface s = ref::tool_surface(gen::hex_box({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}));
  ASSERT_EQ(s.triangles.size(), 48u);
  std::vector<P> pts;
  const double g[] = {-0.25, 0, 0.25, 0.5, 0.75, 1, 1.25};
  for (double x : g)
    for (double y : g)
      for (double z : g) pts.push_back({x, y, z});
  const std::uint64_t seed = 20261213;
  SCOPED_TRACE("seed " + std::to_string(seed));
  for (const auto& p : random_points(seed, 1500, -0.5, 1.5)) pts.push_back(p);
  expect_agreement(s, pts, "cube");
  const ref::CgalInside cgal(s);
  const ref::TetgenInside tg(s);
  for (const auto* o : {static_cast<const void*>(&cgal), static_cast<const void*>(&tg)}) {
    auto side = [&](const P& p) { return o == &cgal ? cgal.side(p) : tg.side(p); };
    EXPECT_EQ(side({0.5, 0.5, 0.5}), ref::Side::inside);
    EXPECT_EQ(side({0.25, 0.5, 0.75}), ref::Side::inside);   // +x ray through a surface vertex line
    EXPECT_EQ(side({1, 0.5, 0.5}), ref::Side::boundary);     // on a face, at a vertex
    EXPECT_EQ(side({0.5, 1, 1}), ref::Side::boundary);       // on an edge
    EXPECT_EQ(side({1.25, 0.5, 0.5}), ref::Side::outside);
    EXPECT_EQ(side({-0.25, 1, 0.5}), ref::Side::outside);    // in a face plane, outside
  }
}

TEST(Inside, SphereRandomAndDegeneratePoints) {
  const ref::Surface s = param_surface(32, 16, true, [](double u, double v) {
    return P{std::sin(v) * std::cos(u), std::sin(v) * std::sin(u), std::cos(v)};
  });
  const std::uint64_t seed = 7;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::vector<P> pts = random_points(seed, 2000, -1.2, 1.2);
  for (const auto& p : s.points) {
    pts.push_back(p);                                   // on the surface
    pts.push_back({p[0] - 0.3, p[1], p[2]});            // +x ray through a vertex
    pts.push_back({p[0] * 0.5, p[1] * 0.5, p[2] * 0.5});
  }
  for (const auto& t : s.triangles)
    for (int k = 0; k < 3; ++k) {
      const P &a = s.points[t[k]], &b = s.points[t[(k + 1) % 3]];
      pts.push_back({0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])});
    }
  pts.push_back({0, 0, 0});
  pts.push_back({0, 0, 1});   // the pole: a vertex, on the surface
  pts.push_back({0, 0, -2});  // below the pole, +x ray misses
  expect_agreement(s, pts, "sphere");
  EXPECT_EQ(ref::CgalInside(s).side({0, 0, 0}), ref::Side::inside);
  EXPECT_EQ(ref::CgalInside(s).side({0, 0, 1}), ref::Side::boundary);
}

TEST(Inside, TorusRandomAndDegeneratePoints) {
  const ref::Surface s = param_surface(24, 12, false, [](double u, double v) {
    const double R = 1, r = 0.4;
    return P{(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)};
  });
  const std::uint64_t seed = 11;
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::vector<P> pts = random_points(seed, 2000, -1.5, 1.5);
  for (const auto& p : s.points) {
    pts.push_back(p);
    pts.push_back({p[0] - 0.1, p[1], p[2]});
  }
  for (double z : {-0.5, -0.4, 0.0, 0.4}) pts.push_back({0, 0, z});  // the hole
  pts.push_back({1, 0, 0});                                          // in the tube
  expect_agreement(s, pts, "torus");
  const ref::TetgenInside tg(s);
  EXPECT_EQ(tg.side({0, 0, 0}), ref::Side::outside);
  EXPECT_EQ(tg.side({1, 0, 0}), ref::Side::inside);
  EXPECT_EQ(tg.side({1.4, 0, 0}), ref::Side::boundary);
}

TEST(Inside, OpenSurfaceIsRejected) {
  ref::Surface s = ref::tool_surface(unit_hex());
  s.triangles.pop_back();
  EXPECT_THROW(ref::CgalInside{s}, InputError);
}

TEST(Inside, TetgenAndCgalOrientationSignsAreOpposite) {
  // Pinned: the positive unit tet (det(b-a, c-a, d-a) = +1) is POSITIVE for CGAL and
  // negative for TetGen's (Shewchuk's) orient3d; the validity oracle uses CGAL's.
  const P a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0}, d{0, 0, 1};
  EXPECT_EQ(ref::cgal_orientation(a, b, c, d), 1);
  EXPECT_LT(ref::tetgen::orient3d(a, b, c, d), 0);
  EXPECT_EQ(ref::tetgen::orient3d(a, b, c, {1, 1, 0}), 0);
  // Exact far from the unit box, where a static filter sized for [0,1] would be wrong.
  const P e{1e30, 1e30, 1e30};
  EXPECT_EQ(ref::tetgen::orient3d(e, {1e30 + 1e15, 1e30, 1e30}, {1e30, 1e30 + 1e15, 1e30}, {1e30, 1e30, 1e30 + 1e15}) < 0,
            ref::cgal_orientation(e, {1e30 + 1e15, 1e30, 1e30}, {1e30, 1e30 + 1e15, 1e30}, {1e30, 1e30, 1e30 + 1e15}) > 0);
}

}  // namespace
}  // namespace nhmd::test
