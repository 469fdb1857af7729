// The inside test agrees with the CGAL oracle (reference/inside.hpp: Side_of_triangle_mesh
// with exact predicates) on random and degenerate points (vertices, edge midpoints, rays
// through vertices, points in face planes) for random convex polyhedra, tori and the
// generators' shells; and with TetGen's opinion on a few of them. Needs the reference build.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#if defined(NHMD_HAVE_REFERENCE)
#include <random>

#include "generators/shells.hpp"
#include "inside_shapes_test.hpp"
#include "insert/inside.hpp"
#include "insert/tool_surface.hpp"
#include "io/mesh_io.hpp"
#include "reference/inside.hpp"
#include "test_data.hpp"

namespace nhmd::insert {
namespace {

using geo::Point3;
using test::TriSurface;

Side from_ref(ref::Side s) {
  return s == ref::Side::inside ? Side::inside : (s == ref::Side::boundary ? Side::boundary : Side::outside);
}

ref::Surface to_ref(const TriSurface& s) { return {s.points, s.triangles}; }

TriSurface from_mesh(const MeshArrays& m) { return test::split_quads(m); }

/// Degenerate and random probes for surface s (seeded).
std::vector<Point3> probes(const TriSurface& s, std::uint64_t seed, int random_count) {
  std::mt19937_64 rng(seed);
  geo::Box3 box = geo::bounding_box(s.points);
  std::vector<Point3> out;
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  for (int i = 0; i < random_count; ++i) {
    Point3 p;
    for (int k = 0; k < 3; ++k) p[k] = box.lo[k] + u(rng) * (box.hi[k] - box.lo[k]);
    out.push_back(p);
  }
  std::uniform_int_distribution<std::size_t> pick(0, s.triangles.size() - 1);
  for (int i = 0; i < random_count; ++i) {
    const auto& t = s.triangles[pick(rng)];
    const Point3 a = s.points[t[0]], b = s.points[t[1]], c = s.points[t[2]];
    switch (i % 5) {
      case 0: out.push_back(a); break;                                   // a vertex
      case 1: out.push_back(geo::midpoint(a, b)); break;                 // an edge (up to rounding)
      case 2: out.push_back({box.lo[0] + u(rng) * (box.hi[0] - box.lo[0]), a[1], a[2]}); break;  // ray through a vertex
      case 3: {  // ray through an edge midpoint
        const Point3 m = geo::midpoint(b, c);
        out.push_back({box.lo[0] - 1, m[1], m[2]});
        break;
      }
      default: {  // in the triangle's plane, near its centroid (up to rounding)
        out.push_back({(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3});
      }
    }
  }
  return out;
}

void expect_agreement(const TriSurface& s, const std::vector<Point3>& pts, const char* what, bool tetgen = false) {
  const InsideTest mine(s.points, s.triangles);
  const ref::CgalInside cgal(to_ref(s));
  std::unique_ptr<ref::TetgenInside> tg;
  if (tetgen) tg = std::make_unique<ref::TetgenInside>(to_ref(s));
  int counts[3] = {0, 0, 0};
  for (const Point3& p : pts) {
    const Side got = mine.classify(p);
    ++counts[static_cast<int>(got)];
    ASSERT_EQ(got, from_ref(cgal.side(p))) << what << ": point " << p[0] << " " << p[1] << " " << p[2];
    if (tg) {
      ASSERT_EQ(got, from_ref(tg->side(p))) << what << " (TetGen): point " << p[0] << " " << p[1] << " " << p[2];
    }
  }
  // The probes must exercise all three answers.
  EXPECT_GT(counts[0], 0) << what;
  EXPECT_GT(counts[1], 0) << what;
  EXPECT_GT(counts[2], 0) << what;
}

TEST(InsideVsCgal, GeneratorShells) {
  expect_agreement(from_mesh(gen::tri_sphere({0.1, 0.2, 0.3}, 1.0, 3)), probes(from_mesh(gen::tri_sphere({0.1, 0.2, 0.3}, 1.0, 3)), 1, 400), "sphere", true);
  const TriSurface tor = from_mesh(gen::tri_torus({0, 0, 0}, 2.0, 0.5, 48, 24));
  expect_agreement(tor, probes(tor, 2, 600), "torus");
  const TriSurface cone = from_mesh(gen::tri_cone({0, 0, 0}, 1.0, 2.0, 32));
  expect_agreement(cone, probes(cone, 3, 400), "cone", true);
  const TriSurface sub = from_mesh(gen::tri_submarine({}));
  expect_agreement(sub, probes(sub, 4, 400), "submarine");
}

TEST(InsideVsCgal, AxisAlignedQuadCubesOnTheirGrid) {
  for (int n : {1, 3}) {
    const TriSurface s = from_mesh(test::quad_box_surface({0, 0, 0}, {1, 1, 1}, n));
    std::vector<Point3> pts;
    const double f[] = {-0.5, 0, 1.0 / 3, 0.5, 2.0 / 3, 1, 1.5};
    for (double a : f)
      for (double b : f)
        for (double c : f) pts.push_back({a, b, c});
    expect_agreement(s, pts, n == 1 ? "cube" : "cube 3x3", n == 1);
  }
}

void expect_agreement_on_file(const std::string& path) {
  const ToolSurface ts = build_tool_surface(io::read_mesh(path), path);
  const TriSurface s{ts.points, ts.triangles};
  expect_agreement(s, probes(s, 5, 300), path.c_str());
}

TEST(InsideVsCgal, DataSurfaces) {
  // Closed surfaces of data/surfaces: stand-ins made by Gmsh and parametric.py, libigl's cube.
  for (const char* name : {"3holes-standin.off", "bumpy-standin.off", "screwdriver-standin.off",
                           "decimated-max-standin.obj", "sphere-standin.obj", "cube.off", "cylinder-standin.obj"})
    expect_agreement_on_file(test::data_surface(name));
}

TEST(InsideVsCgal, OriginalSurfaces) {
  // Real closed surfaces made by other tools (libigl-tutorial-data, NHMD_TEST_DATA).
  for (const char* name : {"3holes.off", "bumpy.off", "screwdriver.off", "sphere.obj", "cube.off", "cylinder.obj"}) {
    NHMD_ORIGINAL_SURFACE_OR_SKIP(path, name);
    expect_agreement_on_file(path);
  }
}

rc::Gen<Point3> half_grid() {
  return rc::gen::map(rc::gen::tuple(rc::gen::inRange(-8, 9), rc::gen::inRange(-8, 9), rc::gen::inRange(-8, 9)),
                      [](std::tuple<int, int, int> t) {
                        return Point3{std::get<0>(t) / 2.0, std::get<1>(t) / 2.0, std::get<2>(t) / 2.0};
                      });
}

RC_GTEST_PROP(InsideVsCgalProperty, RandomTetrahedraAndOctahedraOnHalfIntegerPoints, ()) {
  auto ipt = [] { return Point3{double(*rc::gen::inRange(-3, 4)), double(*rc::gen::inRange(-3, 4)), double(*rc::gen::inRange(-3, 4))}; };
  TriSurface s;
  if (*rc::gen::arbitrary<bool>()) {
    const Point3 a = ipt(), b = ipt(), c = ipt(), d = ipt();
    RC_PRE(geo::orient3d(a, b, c, d) != 0);
    s = test::tetra(a, b, c, d);
  } else {
    s = test::octahedron(ipt(), {double(*rc::gen::inRange(1, 4)), double(*rc::gen::inRange(1, 4)), double(*rc::gen::inRange(1, 4))});
  }
  const InsideTest mine(s.points, s.triangles);
  const ref::CgalInside cgal(to_ref(s));
  for (int i = 0; i < 30; ++i) {
    const Point3 p = *half_grid();
    RC_ASSERT(mine.classify(p) == from_ref(cgal.side(p)));
  }
}

}  // namespace
}  // namespace nhmd::insert
#endif  // NHMD_HAVE_REFERENCE
