// Tool surfaces cut by generated quad planes: the stand-ins of data/surfaces (and libigl's
// cube.off), and the original libigl-tutorial-data files where NHMD_TEST_DATA is set
// (tests/test_data.hpp; skipped, naming the file, otherwise). The insertion succeeds and its
// output meets the guarantees, checked independently of src/insert.
// These heights of the original sphere.obj were known failures of the paper's strip recipe until the
// filler guard and the constrained fans (connect_surface.cpp): a fan triangle along the
// shortest tool path crossed the target plane or folded over a kept cell.
// Reproduce: nhmd generate quad-plane --lo -1.12 -1.12 L --hi 1.12 1.12 1.12 --cells 40 40 2
//            --axis 2 --seed 1 -o p.vtk && nhmd insert p.vtk sphere.obj -o o.vtk
// with L = 2 z - 1.12 for the plane z below. The stand-in (data/surfaces/sphere-standin.obj,
// the same UV sphere made by parametric.py, equal to 1e-6) runs at the same heights.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "generators/catalog.hpp"
#include "insert/insert.hpp"
#include "support/insert_cases.hpp"
#include "io/mesh_io.hpp"
#include "test_data.hpp"

namespace nhmd {
namespace {

using test::joined;

// The independent oracles (CGAL, TetGen) where they are built: nhmd check --target --tool.
void expect_reference_pass(const MeshArrays& target, const MeshArrays& tool, const MeshArrays& out) {
  const auto oracles = test::reference_check(target, tool, out);
  EXPECT_TRUE(oracles.empty()) << joined(oracles);
}

void expect_sphere_cut_at(const std::string& sphere, double z) {
  gen::Params p;
  p.lo = std::array<double, 3>{-1.12, -1.12, 2 * z - 1.12};
  p.hi = std::array<double, 3>{1.12, 1.12, 1.12};
  p.cells = std::array<int, 3>{40, 40, 2};
  p.axis = 2;
  const gen::Generated plane = gen::generate(*gen::find_kind("quad-plane"), p);
  const MeshArrays tool = io::read_mesh(sphere);
  const auto r = insert::insert_mesh(plane.mesh, tool, {});
  ASSERT_TRUE(r.report.ok()) << sphere << ", plane z = " << z << "\n" << joined(r.report.failures);
  EXPECT_GT(r.report.strip_triangles, 0u);
  const auto bad = test::check_insertion(plane.mesh, tool, r.mesh);
  EXPECT_TRUE(bad.empty()) << "plane z = " << z << "\n" << joined(bad);
  expect_reference_pass(plane.mesh, tool, r.mesh);
}

class SphereStandinCutByAPlane : public ::testing::TestWithParam<double> {};
TEST_P(SphereStandinCutByAPlane, InsertsAndMeetsTheGuarantees) {
  expect_sphere_cut_at(test::data_surface("sphere-standin.obj"), GetParam());
}
INSTANTIATE_TEST_SUITE_P(Heights, SphereStandinCutByAPlane, ::testing::Values(0.0, 0.30, 0.40, 0.441, 0.50, 0.55));

class SphereObjCutByAPlane : public ::testing::TestWithParam<double> {};
TEST_P(SphereObjCutByAPlane, InsertsAndMeetsTheGuarantees) {
  NHMD_ORIGINAL_SURFACE_OR_SKIP(sphere, "sphere.obj");
  expect_sphere_cut_at(sphere, GetParam());
}
INSTANTIATE_TEST_SUITE_P(Heights, SphereObjCutByAPlane, ::testing::Values(0.0, 0.30, 0.40, 0.441, 0.50, 0.55));

// Every closed surface (stand-ins and originals), cut by a 40 x 40 quad plane normal to each axis at 1/3 and 2/3 of
// its bounding box (the plane's square is 1.2 times the box). A sweep of 8 heights per axis
// (168 cases) passed on 2026-12-13; these 42 stay in the suite.
struct RealCase {
  std::string surface;
  int axis;
  int third;  // the plane at lo + third / 3 (hi - lo)
  bool original = false;  // in NHMD_TEST_DATA, not in the repository
};
// Names the case in test listings (otherwise gtest prints the struct's bytes).
void PrintTo(const RealCase& c, std::ostream* os) {
  *os << c.surface << (c.original ? " (original)" : "") << " axis " << c.axis << " third " << c.third;
}
std::string case_name(const ::testing::TestParamInfo<RealCase>& i) {
  std::string n = i.param.surface.substr(0, i.param.surface.rfind('.'));
  std::replace(n.begin(), n.end(), '-', '_');
  return n + (i.param.original ? "_original" : "") + "_axis" + std::to_string(i.param.axis) + "_third" +
         std::to_string(i.param.third);
}
std::vector<RealCase> real_cases() {
  std::vector<RealCase> v;
  for (const char* s : {"3holes-standin.off", "bumpy-standin.off", "cube.off", "cylinder-standin.obj",
                        "decimated-max-standin.obj", "screwdriver-standin.off", "sphere-standin.obj"})
    for (int axis = 0; axis < 3; ++axis)
      for (int third = 1; third <= 2; ++third) v.push_back({s, axis, third, false});
  for (const char* s : {"3holes.off", "bumpy.off", "cube.off", "cylinder.obj", "decimated-max.obj", "screwdriver.off",
                        "sphere.obj"})
    for (int axis = 0; axis < 3; ++axis)
      for (int third = 1; third <= 2; ++third) v.push_back({s, axis, third, true});
  return v;
}

class RealSurfaceCutByAPlane : public ::testing::TestWithParam<RealCase> {};

TEST_P(RealSurfaceCutByAPlane, InsertsAndMeetsTheGuarantees) {
  const RealCase& c = GetParam();
  const std::string path = c.original ? test::original_surface(c.surface) : test::data_surface(c.surface);
  if (path.empty()) GTEST_SKIP() << test::missing_original(c.surface);
  const MeshArrays tool = io::read_mesh(path);
  std::array<double, 3> lo{}, hi{};
  for (int k = 0; k < 3; ++k) {
    lo[k] = hi[k] = tool.points[0][k];
    for (const auto& p : tool.points) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  gen::Params p;
  std::array<double, 3> plo{}, phi{};
  for (int k = 0; k < 3; ++k) {
    const double mid = (lo[k] + hi[k]) / 2, half = (hi[k] - lo[k]) * 0.6 + 1e-3;
    plo[k] = mid - half;
    phi[k] = mid + half;
  }
  const double at = lo[c.axis] + (hi[c.axis] - lo[c.axis]) * c.third / 3.0;
  plo[c.axis] = 2 * at - phi[c.axis];  // the mid plane of [plo, phi] along the axis is `at`
  std::array<int, 3> cells{40, 40, 40};
  cells[c.axis] = 2;
  p.lo = plo;
  p.hi = phi;
  p.cells = cells;
  p.axis = c.axis;
  const gen::Generated plane = gen::generate(*gen::find_kind("quad-plane"), p);
  const auto r = insert::insert_mesh(plane.mesh, tool, {});
  ASSERT_TRUE(r.report.ok()) << joined(r.report.failures);
  EXPECT_GT(r.report.strip_triangles, 0u);
  const auto bad = test::check_insertion(plane.mesh, tool, r.mesh);
  EXPECT_TRUE(bad.empty()) << joined(bad);
  expect_reference_pass(plane.mesh, tool, r.mesh);
}
INSTANTIATE_TEST_SUITE_P(Surfaces, RealSurfaceCutByAPlane, ::testing::ValuesIn(real_cases()), case_name);

}  // namespace
}  // namespace nhmd
