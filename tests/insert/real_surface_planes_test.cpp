// Real tool surfaces (../shared/data/surfaces) cut by generated quad planes: the insertion
// succeeds and its output meets the guarantees, checked independently of src/insert.
// These heights of sphere.obj were known failures of the paper's strip recipe until the
// filler guard and the constrained fans (connect_surface.cpp): a fan triangle along the
// shortest tool path crossed the target plane or folded over a kept cell.
// Reproduce: nhmd generate quad-plane --lo -1.12 -1.12 L --hi 1.12 1.12 1.12 --cells 40 40 2
//            --axis 2 --seed 1 -o p.vtk && nhmd insert p.vtk ../shared/data/surfaces/sphere.obj -o o.vtk
// with L = 2 z - 1.12 for the plane z below.
#include <gtest/gtest.h>

#include <string>

#include "generators/catalog.hpp"
#include "insert/insert.hpp"
#include "insert_cases.hpp"
#include "io/mesh_io.hpp"

namespace nhmd {
namespace {

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

class SphereObjCutByAPlane : public ::testing::TestWithParam<double> {};

TEST_P(SphereObjCutByAPlane, InsertsAndMeetsTheGuarantees) {
  const double z = GetParam();
  gen::Params p;
  p.lo = std::array<double, 3>{-1.12, -1.12, 2 * z - 1.12};
  p.hi = std::array<double, 3>{1.12, 1.12, 1.12};
  p.cells = std::array<int, 3>{40, 40, 2};
  p.axis = 2;
  const gen::Generated plane = gen::generate(*gen::find_kind("quad-plane"), p);
  const MeshArrays tool = io::read_mesh(std::string(NHMD_SHARED_DIR) + "/data/surfaces/sphere.obj");
  const auto r = insert::insert_mesh(plane.mesh, tool, {});
  ASSERT_TRUE(r.report.ok()) << "plane z = " << z << "\n" << joined(r.report.failures);
  EXPECT_GT(r.report.strip_triangles, 0u);
  const auto bad = test::check_insertion(plane.mesh, tool, r.mesh);
  EXPECT_TRUE(bad.empty()) << "plane z = " << z << "\n" << joined(bad);
}
INSTANTIATE_TEST_SUITE_P(Heights, SphereObjCutByAPlane, ::testing::Values(0.0, 0.30, 0.40, 0.441, 0.50, 0.55));

}  // namespace
}  // namespace nhmd
