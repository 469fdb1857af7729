// The inside test on hand-made cases: each of the paper's special cases (rays through
// vertices, along edges, in face planes: tangent a/b/c), points on the surface, and the
// axis-aligned quad cube (like cube.off) probed on its own grid planes.
#include <gtest/gtest.h>

#include "generators/box.hpp"
#include "inside_shapes_test.hpp"
#include "insert/inside.hpp"

namespace nhmd::insert {
namespace {

using geo::Point3;

Side side(const test::TriSurface& s, const Point3& p) {
  const InsideTest t(s.points, s.triangles);
  const Side grid = t.classify(p);
  EXPECT_EQ(grid, classify_brute_force(s.points, s.triangles, p)) << "grid and brute force differ";
  return grid;
}

TEST(InsideCases, NamesOfTheSides) {
  EXPECT_EQ(to_string(Side::inside), "inside");
  EXPECT_EQ(to_string(Side::outside), "outside");
  EXPECT_EQ(to_string(Side::boundary), "boundary");
}

TEST(InsideCases, TetrahedronInteriorFacesEdgesVertices) {
  const auto t = test::tetra({0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {0, 0, 4});
  EXPECT_EQ(side(t, {1, 1, 1}), Side::inside);
  EXPECT_EQ(side(t, {-1, 1, 1}), Side::outside);
  EXPECT_EQ(side(t, {3, 3, 3}), Side::outside);
  EXPECT_EQ(side(t, {0, 1, 1}), Side::boundary);   // on a face parallel to the ray
  EXPECT_EQ(side(t, {1, 1, 2}), Side::boundary);   // on the slanted face
  EXPECT_EQ(side(t, {2, 0, 0}), Side::boundary);   // on an edge along the ray
  EXPECT_EQ(side(t, {4, 0, 0}), Side::boundary);   // vertex
  EXPECT_EQ(side(t, {0, 0, 0}), Side::boundary);   // vertex
  EXPECT_EQ(side(t, {-1, 0, 0}), Side::outside);   // ray along an edge (tangent a)
  EXPECT_EQ(side(t, {-1, 0, 4}), Side::outside);   // ray through the top vertex only
  EXPECT_EQ(side(t, {-1, 2, 2}), Side::outside);   // ray in the plane x = 0 face... hits its edge
  EXPECT_EQ(side(t, {1, 0, 1}), Side::boundary);   // in the face y = 0
  EXPECT_EQ(side(t, {1, 1e-300, 1}), Side::inside);
  EXPECT_EQ(side(t, {1, -1e-300, 1}), Side::outside);
}

TEST(InsideCases, OctahedronRaysThroughVerticesAndEdges) {
  const auto o = test::octahedron({0, 0, 0}, {1, 1, 1});
  EXPECT_EQ(side(o, {0, 0, 0}), Side::inside);          // ray through the +x vertex (4 triangles)
  EXPECT_EQ(side(o, {-0.5, 0, 0}), Side::inside);
  EXPECT_EQ(side(o, {-2, 0, 0}), Side::outside);        // through two vertices
  EXPECT_EQ(side(o, {0, 0.5, 0}), Side::inside);         // through the edge (1,0,0)-(0,1,0)
  EXPECT_EQ(side(o, {-2, 0.5, 0}), Side::outside);       // through two edges
  EXPECT_EQ(side(o, {-2, 1, 0}), Side::outside);         // through the +y vertex, tangent
  EXPECT_EQ(side(o, {0.5, 0.5, 0}), Side::boundary);
  EXPECT_EQ(side(o, {0, 1, 0}), Side::boundary);
  EXPECT_EQ(side(o, {0.25, 0.25, 0.5}), Side::boundary);
  EXPECT_EQ(side(o, {0.25, 0.25, 0.25}), Side::inside);
}

TEST(InsideCases, PrismWithFacesParallelToTheRay) {
  // A triangular prism along x: its three side faces contain the x direction (tangent cases
  // a: through two nodes of a triangle, b: through one, c: through none).
  MeshArrays m;
  m.points = {{0, 0, 0}, {0, 2, 0}, {0, 0, 2}, {4, 0, 0}, {4, 2, 0}, {4, 0, 2}, {2, 0, 1}};
  m.add_cell(CellType::triangle, {0, 2, 1});
  m.add_cell(CellType::triangle, {3, 4, 5});
  m.add_cell(CellType::quadrilateral, {1, 2, 5, 4});  // slanted side y + z = 2
  m.add_cell(CellType::quadrilateral, {0, 1, 4, 3});  // bottom z = 0
  // Side y = 0 as a fan around node 6 = (2, 0, 1): the ray z = 1 meets that node only.
  m.add_cell(CellType::triangle, {0, 3, 6});
  m.add_cell(CellType::triangle, {3, 5, 6});
  m.add_cell(CellType::triangle, {5, 2, 6});
  m.add_cell(CellType::triangle, {2, 0, 6});
  const ToolSurface s = build_tool_surface(m, "prism");
  const InsideTest t(s);
  auto check = [&](Point3 p, Side want) {
    EXPECT_EQ(t.classify(p), want) << p[0] << " " << p[1] << " " << p[2];
    EXPECT_EQ(classify_brute_force(s.points, s.triangles, p), want);
  };
  check({1, 0.5, 0.5}, Side::inside);
  check({-1, 0, 0}, Side::outside);     // along the bottom edge (a)
  check({-1, 0, 1}, Side::outside);     // in face y = 0, through node 6 (b)
  check({-1, 0, 0.5}, Side::outside);   // in face y = 0, through no node (c)
  check({-1, 1, 0}, Side::outside);     // in the bottom face (c)
  check({-1, 1, 1}, Side::outside);     // in the slanted face (c)
  check({-1, 0.5, 0.5}, Side::outside);
  check({5, 0.5, 0.5}, Side::outside);
  check({2, 0, 1}, Side::boundary);
  check({3, 0, 0.5}, Side::boundary);
  check({3, 1, 1}, Side::boundary);
  check({0, 0.5, 0.5}, Side::boundary);
  check({2, 0.5, 0.5}, Side::inside);   // its ray leaves through the end cap x = 4
}

// Points of a 7^3 grid around a box, many on its planes, edges and corners.
void probe_box(const InsideTest& t, std::array<double, 3> lo, std::array<double, 3> hi) {
  const double f[] = {-0.5, 0, 0.25, 0.5, 0.75, 1, 1.5};
  int counts[3] = {0, 0, 0};
  for (double a : f)
    for (double b : f)
      for (double c : f) {
        const double u[3] = {a, b, c};
        Point3 p;
        bool in = true, on = false;
        for (int k = 0; k < 3; ++k) {
          p[k] = u[k] == 0 ? lo[k] : (u[k] == 1 ? hi[k] : lo[k] + u[k] * (hi[k] - lo[k]));
          in &= u[k] >= 0 && u[k] <= 1;
          on |= u[k] == 0 || u[k] == 1;
        }
        const Side want = !in ? Side::outside : (on ? Side::boundary : Side::inside);
        const Side got = t.classify(p);
        ++counts[static_cast<int>(got)];
        ASSERT_EQ(got, want) << "point " << p[0] << " " << p[1] << " " << p[2];
      }
  EXPECT_EQ(counts[1], 27);           // 3^3 strictly inside
  EXPECT_EQ(counts[2], 125 - 27);     // on the surface
}

TEST(InsideCases, QuadCubeSurfaceOnItsGridPlanes) {
  for (int n : {1, 2, 4}) {
    const ToolSurface s = build_tool_surface(test::quad_box_surface({0, 0, 0}, {1, 1, 1}, n), "cube");
    probe_box(InsideTest(s), {0, 0, 0}, {1, 1, 1});
  }
  const ToolSurface s = build_tool_surface(test::quad_box_surface({-3, 0.1, 7}, {-1, 0.3, 7.5}, 2), "box");
  probe_box(InsideTest(s), {-3, 0.1, 7}, {-1, 0.3, 7.5});
}

TEST(InsideCases, HexVolumeToolOnItsGridPlanes) {
  const MeshArrays m = gen::hex_box({{0, 0, 0}, {1, 1, 1}, {4, 4, 4}});
  probe_box(InsideTest(build_tool_surface(m, "hexes")), {0, 0, 0}, {1, 1, 1});
}

TEST(InsideCases, TwoCubesTouchingAlongAnEdge) {
  test::TriSurface s = test::split_quads(test::quad_box_surface({0, 0, 0}, {1, 1, 1}, 1));
  test::append(s, test::split_quads(test::quad_box_surface({1, 1, 0}, {2, 2, 1}, 1)));
  EXPECT_EQ(side(s, {0.5, 0.5, 0.5}), Side::inside);
  EXPECT_EQ(side(s, {1.5, 1.5, 0.5}), Side::inside);
  EXPECT_EQ(side(s, {1.5, 0.5, 0.5}), Side::outside);
  EXPECT_EQ(side(s, {0.5, 1, 0.5}), Side::boundary);
  EXPECT_EQ(side(s, {1, 1, 0.5}), Side::boundary);  // the shared edge
  EXPECT_EQ(side(s, {-1, 1, 0.5}), Side::outside);  // ray along the top face of one, into the other's side
  EXPECT_EQ(side(s, {0.5, 1, 0.5}), Side::boundary);
}

TEST(InsideCases, EmptySurfaceHasNoInside) {
  const InsideTest t(std::vector<Point3>{}, std::vector<std::array<index_t, 3>>{});
  EXPECT_EQ(t.classify({0, 0, 0}), Side::outside);
}

// A batch of 4096 points or more is visited grid cell by grid cell: the answers must still come
// back in input order, equal to one-by-one classification, for any thread count (points
// inside, outside, outside the box, and on the surface: the torus's own vertices).
TEST(InsideCases, ManyPointsInOrderWithAnyThreadCount) {
  const auto tor = test::torus(2, 0.5, 40, 20);
  const InsideTest t(tor.points, tor.triangles);
  std::vector<Point3> pts;
  for (int i = 0; i < 20000; ++i) {
    pts.push_back({-3 + 6.0 * (i % 97) / 96, -3 + 6.0 * (i % 89) / 88, -1 + (i % 83) / 41.0});
    if (i % 5 == 0) pts.push_back(tor.points[i % tor.points.size()]);
    if (i % 11 == 0) pts.push_back({10.0 + i, -5, 0});
  }
  const auto one = t.classify(pts, 1);
  EXPECT_EQ(t.classify(pts, 2), one);
  EXPECT_EQ(t.classify(pts, 0), one);
  std::size_t counts[3] = {0, 0, 0};
  for (std::size_t i = 0; i < pts.size(); ++i) {
    ASSERT_EQ(one[i], t.classify(pts[i])) << i;
    ++counts[static_cast<int>(one[i])];
  }
  EXPECT_GT(counts[static_cast<int>(Side::inside)], 100u);
  EXPECT_GT(counts[static_cast<int>(Side::outside)], 100u);
  EXPECT_GE(counts[static_cast<int>(Side::boundary)], 4000u);
}

}  // namespace
}  // namespace nhmd::insert
