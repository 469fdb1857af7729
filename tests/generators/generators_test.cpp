// Every generator kind over several seeds and transforms: valid, conforming, closed where a
// tool must be, the right volume, and deterministic (same seed -> same arrays).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "generators/box.hpp"
#include "generators/catalog.hpp"
#include "generators/cylinder.hpp"
#include "generators/det_math.hpp"
#include "generators/rng.hpp"
#include "generators/shells.hpp"
#include "generators/surfaces.hpp"
#include "generators/tet_ball.hpp"
#include "generators/transform.hpp"
#include "geometry/cell_star.hpp"
#include "support/mesh_checks.hpp"

namespace nhmd::gen {
namespace {

using namespace nhmd::gen_test;

// The checks that apply to any generated mesh, by its dimension; `tool` adds closedness.
std::string check_generated(const MeshArrays& m, bool tool) {
  if (m.num_cells() == 0) return "no cells";
  if (auto e = check_no_isolated_or_duplicate(m); !e.empty()) return e;
  if (m.dimension() == 3) {
    for (auto f : {check_positive_cells, check_conforming_volume, check_closed_boundary})
      if (auto e = f(m); !e.empty()) return e;
    if (!(volume_3d(m) > 0)) return "non-positive volume";
  } else if (m.dimension() == 2) {
    if (tool) {
      if (auto e = check_closed_shell(m); !e.empty()) return e;
      if (!(enclosed_volume(m) > 0)) return "shell encloses a non-positive volume (normals inward?)";
    } else if (auto e = check_surface(m, 4); !e.empty()) {
      return e;
    }
  }
  return "";
}

TEST(Generators, EveryKindIsValidOverSeedsAndTransforms) {
  for (const Kind& kind : all_kinds())
    for (std::uint64_t seed : {1, 2, 3, 17})
      for (const char* transform : {"none", "rotate", "translate"}) {
        if (seed > 2 && transform[0] != 'n') continue;
        Params p;
        p.seed = seed;
        p.transform = transform;
        const Generated g = generate(kind, p);
        const std::string where = fmt::format("kind {} seed {} transform {}", kind.name, seed, transform);
        EXPECT_EQ(check_generated(g.mesh, kind.role == Role::tool), "") << where;
        EXPECT_EQ(g.tool.has_value(), kind.role == Role::insertion_case) << where;
        if (g.tool) {
          EXPECT_EQ(check_generated(*g.tool, true), "") << where << " (tool)";
        }
      }
}

TEST(Generators, SameSeedSameArraysAndRotationDependsOnSeed) {
  for (const Kind& kind : all_kinds()) {
    Params p;
    p.seed = 5;
    p.transform = "rotate";
    const Generated a = generate(kind, p), b = generate(kind, p);
    EXPECT_TRUE(same_arrays(a.mesh, b.mesh)) << kind.name;
    if (a.tool) {
      EXPECT_TRUE(same_arrays(*a.tool, *b.tool)) << kind.name;
    }
    p.seed = 6;
    EXPECT_FALSE(same_arrays(a.mesh, generate(kind, p).mesh)) << kind.name;
  }
}

TEST(Generators, UnknownKindAndTransform) {
  EXPECT_EQ(find_kind("no-such-kind"), nullptr);
  Params p;
  p.transform = "shear";
  EXPECT_THROW((void)generate(*find_kind("hex-box"), p), std::invalid_argument);
}

/// "" or the first cell that is not star-shaped from its centroid (the input check's rule and
/// the overlap oracle's view of a cell, geometry/cell_star.hpp).
std::string check_star_shaped_cells(const MeshArrays& m) {
  std::vector<geo::Vec3> p;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const auto n = m.cell(c);
    p.clear();
    for (index_t v : n) p.push_back(m.points[v]);
    const int f = geo::face_seen_from_behind(m.cell_types[c], n, p, /*strict=*/false);
    if (f >= 0) return fmt::format("cell {} ({}): its centroid sees local face {} from behind", c, name(m.cell_types[c]), f);
  }
  return "";
}

TEST(Boxes, JitteredBoxesStayValidConformingAndFillTheBox) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    BoxSpec s{{-1, 0, 2}, {1, 0.5, 3.5}, {5, 4, 3}, max_box_jitter, seed};
    BoxSpec h = s;
    h.jitter = max_hybrid_jitter;
    const std::string where = fmt::format("seed {}", seed);
    const double box_volume = 2 * 0.5 * 1.5;
    for (const MeshArrays& m : {hex_box(s), tet_box(s, 5), tet_box(s, 6), prism_box(s), hybrid_box(h)}) {
      EXPECT_EQ(check_positive_cells(m), "") << where;
      EXPECT_EQ(check_conforming_volume(m), "") << where;
      EXPECT_EQ(check_boundary_on_box(m, s.lo, s.hi), "") << where;
      EXPECT_EQ(check_closed_boundary(m), "") << where;
      EXPECT_NEAR(volume_3d(m), box_volume, 1e-12) << where;
    }
  }
}

// Every cell of every box kind at its largest jitter is star-shaped from its centroid, the
// rule nhmd insert's input check applies (a hybrid box at jitter 0.1 broke it: campaign hybrid
// seed 1092, a centred pyramid on a warped quad, box.hpp). 400 boxes of 9 x 8 x 8 cells per kind;
// with max_hybrid_jitter raised to 0.1 five of the hybrid boxes fail here (0.07: none).
TEST(Boxes, AtTheirLargestJitterEveryCellIsStarShapedFromItsCentroid) {
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    const BoxSpec s{{0, 0, 0}, {1, 1, 1}, {9, 8, 8}, max_box_jitter, seed};
    BoxSpec h = s;
    h.jitter = max_hybrid_jitter;
    const std::string where = fmt::format("seed {}", seed);
    EXPECT_EQ(check_star_shaped_cells(hex_box(s)), "") << "hex box, " << where;
    EXPECT_EQ(check_star_shaped_cells(tet_box(s, 5)), "") << "tet box, " << where;
    EXPECT_EQ(check_star_shaped_cells(prism_box(s)), "") << "prism box, " << where;
    EXPECT_EQ(check_star_shaped_cells(hybrid_box(h)), "") << "hybrid box, " << where;
  }
  BoxSpec over{{0, 0, 0}, {1, 1, 1}, {6, 5, 5}, max_hybrid_jitter * 1.01, 1};
  EXPECT_THROW((void)hybrid_box(over), std::invalid_argument);
}

TEST(Boxes, CountsAndTypes) {
  const BoxSpec s{{0, 0, 0}, {1, 1, 1}, {6, 3, 2}};
  EXPECT_EQ(hex_box(s).num_cells(), 36u);
  EXPECT_EQ(tet_box(s, 5).num_cells(), 5u * 36);
  EXPECT_EQ(tet_box(s, 6).num_cells(), 6u * 36);
  EXPECT_EQ(prism_box(s).count_by_type()[1], 72u);
  EXPECT_EQ(hex_box(s).points.back(), (std::array<double, 3>{1, 1, 1}));
  // The hybrid box has all four 3D types, and a pyramid wherever its split cells meet hexes.
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    BoxSpec h{{0, 0, 0}, {1, 1, 1}, {6, 4, 4}, 0, seed};
    const auto n = hybrid_box(h).count_by_type();
    for (int t = 0; t < 4; ++t) EXPECT_GT(n[t], 0u) << "type " << t << " seed " << seed;
  }
  EXPECT_THROW((void)hybrid_box({{0, 0, 0}, {1, 1, 1}, {2, 4, 4}}), std::invalid_argument);
  EXPECT_THROW((void)tet_box(s, 4), std::invalid_argument);
  EXPECT_THROW((void)hex_box({{0, 0, 0}, {1, 1, 1}, {0, 1, 1}}), std::invalid_argument);
  EXPECT_THROW((void)hex_box({{0, 0, 0}, {1, 1, 1}, {1, 1, 1}, 0.2}), std::invalid_argument);
}

TEST(Boxes, JitterMovesOnlyInteriorNodesAndDependsOnSeed) {
  const BoxSpec plain{{0, 0, 0}, {1, 1, 1}, {3, 3, 3}};
  BoxSpec j = plain;
  j.jitter = 0.1;
  j.seed = 9;
  const auto a = box_grid_points(plain), b = box_grid_points(j);
  j.seed = 10;
  const auto c = box_grid_points(j);
  int moved = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const bool boundary = a[i][0] == 0 || a[i][0] == 1 || a[i][1] == 0 || a[i][1] == 1 || a[i][2] == 0 || a[i][2] == 1;
    if (boundary) EXPECT_EQ(a[i], b[i]);
    else {
      EXPECT_NE(a[i], b[i]);
      EXPECT_NE(b[i], c[i]);
      ++moved;
      for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(a[i][k] - b[i][k]), 0.1 / 3 + 1e-15);
    }
  }
  EXPECT_EQ(moved, 8);
}

TEST(Tools, CylinderVolumesAreThoseOfTheirPolygonalSections) {
  CylinderSpec c;
  c.radius = 0.5;
  c.length = 2;
  for (int block : {1, 2, 3}) {
    c.block = block;
    const int n = 4 * block;
    const double polygon = n / 2.0 * c.radius * c.radius * std::sin(2 * std::numbers::pi / n);
    EXPECT_NEAR(volume_3d(hex_cylinder(c)), polygon * c.length, 1e-12) << block;
    EXPECT_NEAR(volume_3d(prism_cylinder(c)), polygon * c.length, 1e-12) << block;
    EXPECT_NEAR(volume_3d(pyramid_tet_cylinder(c, 3)), polygon * c.length, 1e-12) << block;
  }
  c.inner_radius = 0.25;
  c.around = 12;
  const double ring = 6 * std::sin(2 * std::numbers::pi / 12) * (0.25 - 0.0625);
  EXPECT_NEAR(volume_3d(hex_tube(c)), ring * 2, 1e-12);
  // Pyramids and tets both appear, and the boundary mixes quads and triangles.
  const auto n = pyramid_tet_cylinder(c, 3).count_by_type();
  EXPECT_GT(n[2], 0u);
  EXPECT_GT(n[3], 0u);
  for (int axis = 0; axis < 3; ++axis) {
    c.axis = axis;
    const Box3 b = bounding_box(hex_cylinder(c));
    EXPECT_DOUBLE_EQ(b.hi[axis] - b.lo[axis], 2.0) << axis;
    EXPECT_EQ(check_positive_cells(hex_cylinder(c)), "") << axis;
  }
}

TEST(Tools, TetBallKeepsTheSphereSurface) {
  BallSpec b;
  b.subdivisions = 1;
  const MeshArrays ball = tet_ball(b);
  const MeshArrays sphere = tri_sphere(b.center, b.radius, 1);
  EXPECT_EQ(check_positive_cells(ball), "");
  EXPECT_EQ(check_conforming_volume(ball), "");
  EXPECT_EQ(check_closed_boundary(ball), "");
  EXPECT_NEAR(volume_3d(ball), enclosed_volume(sphere), 1e-12);
  EXPECT_GT(ball.num_cells(), sphere.num_cells());
  EXPECT_TRUE(same_arrays(ball, tet_ball(b)));
}

TEST(Tools, ShellsAreClosedOutwardAndNearTheirExactVolume) {
  const double pi = std::numbers::pi;
  const MeshArrays sphere = tri_sphere({1, 2, 3}, 2, 4);
  EXPECT_EQ(sphere.num_cells(), 20u * 256);
  EXPECT_NEAR(enclosed_volume(sphere), 4 * pi / 3 * 8, 0.01 * 4 * pi / 3 * 8);
  for (const auto& p : sphere.points)
    EXPECT_NEAR(std::hypot(p[0] - 1, p[1] - 2, p[2] - 3), 2, 1e-14);
  const MeshArrays ell = tri_ellipsoid({0, 0, 0}, {1, 2, 3}, 4);
  EXPECT_NEAR(enclosed_volume(ell), 4 * pi / 3 * 6, 0.01 * 4 * pi / 3 * 6);
  const MeshArrays torus = tri_torus({0, 0, 0}, 1, 0.25, 64, 32);
  EXPECT_NEAR(enclosed_volume(torus), 2 * pi * pi * 1 * 0.0625, 0.01 * 2 * pi * pi * 0.0625);
  const MeshArrays cone = tri_cone({0, 0, 0}, 1, 2, 64);
  EXPECT_NEAR(enclosed_volume(cone), pi * 2 / 3, 0.01 * pi * 2 / 3);
  SubmarineSpec s;
  const MeshArrays sub = tri_submarine(s);
  EXPECT_GT(enclosed_volume(sub), 0.5 * pi * s.radius * s.radius * s.length);
  EXPECT_LT(enclosed_volume(sub), pi * s.radius * s.radius * s.length);
  for (const MeshArrays* m : {&sphere, &ell, &torus, &cone, &sub}) EXPECT_EQ(check_closed_shell(*m), "");
}

TEST(Targets, SurfacesAndLines) {
  const BoxSpec s{{0, 0, 0}, {1, 1, 1}, {4, 6, 8}};
  const MeshArrays plane = quad_plane(s, 2);
  EXPECT_EQ(plane.num_cells(), 24u);
  for (const auto& p : plane.points) EXPECT_EQ(p[2], 0.5);
  EXPECT_EQ(check_surface(plane, 2), "");
  const MeshArrays cross = quad_cross(s);
  EXPECT_EQ(cross.num_cells(), 4u * 6 + 4u * 8);
  EXPECT_EQ(cross.num_points(), 5u * 7 + 5u * 9 - 5);  // the shared line's 5 nodes once
  EXPECT_EQ(check_surface(cross, 4), "");
  EXPECT_NE(check_surface(cross, 2), "");               // it is non-manifold
  const MeshArrays hull = quad_hull({});
  EXPECT_EQ(check_surface(hull, 2), "");
  const MeshArrays lines = line_network({{0, 0, 0}, {1, 1, 1}, {4, 4, 4}}, 2);
  EXPECT_EQ(lines.num_cells(), 3u * 9 * 4);              // 9 lines per axis, 4 segments each
  EXPECT_EQ(check_no_isolated_or_duplicate(lines), "");
  EXPECT_THROW((void)quad_cross({{0, 0, 0}, {1, 1, 1}, {4, 3, 4}}), std::invalid_argument);
}

TEST(Deterministic, TrigIsCloseToLibmAndExactAtQuarters) {
  for (int i = -40; i <= 40; ++i) {
    const double t = i / 37.0;
    const auto [c, s] = cos_sin_turns(t);
    EXPECT_NEAR(c, std::cos(2 * std::numbers::pi * t), 1e-15) << t;
    EXPECT_NEAR(s, std::sin(2 * std::numbers::pi * t), 1e-15) << t;
  }
  EXPECT_EQ(cos_sin_turns(0.25), (std::pair<double, double>{0.0, 1.0}));
  EXPECT_EQ(cos_sin_turns(0.5), (std::pair<double, double>{-1.0, 0.0}));
  EXPECT_EQ(cos_sin_turns(-0.25), (std::pair<double, double>{0.0, -1.0}));
}

TEST(Deterministic, RngIsPinned) {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) {
    const double u = a.unit();
    EXPECT_EQ(u, b.unit());
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
    EXPECT_LT(a.below(7), 7u);
    (void)b.below(7);
  }
  // mt19937_64 is specified by the standard: its 10000th output from the default seed.
  std::mt19937_64 e;
  e.discard(9999);
  EXPECT_EQ(e(), 9981545732273789042ULL);
  // The unit mapping is ours: pinned so a change shows.
  EXPECT_EQ(Rng(1).unit(), static_cast<double>(std::mt19937_64(1)() >> 11) * 0x1.0p-53);
}

TEST(Transforms, RotationsAreOrthonormalAndKeepCellsValid) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const Rotation r = seeded_rotation(seed);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double dot = 0;
        for (int k = 0; k < 3; ++k) dot += r.m[i][k] * r.m[j][k];
        EXPECT_NEAR(dot, i == j ? 1.0 : 0.0, 1e-15);
      }
    MeshArrays m = hybrid_box({{0, 0, 0}, {1, 1, 1}, {3, 2, 2}});
    rotate(m, r, {0.5, 0.5, 0.5});
    EXPECT_EQ(check_positive_cells(m), "") << seed;
  }
  MeshArrays a = hex_box({});
  append(a, hex_box({{2, 0, 0}, {3, 1, 1}, {1, 1, 1}}));
  EXPECT_EQ(a.num_cells(), 65u);
  EXPECT_EQ(check_closed_boundary(a), "");
}

}  // namespace
}  // namespace nhmd::gen
