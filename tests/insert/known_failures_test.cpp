// Known failures of the surface connection (paper 3.2), kept in the suite as CGAL keeps its
// known failures: each case is a real input on which the paper's strip recipe builds a filler
// triangle that breaks a guarantee, and nhmd's self-check refuses to write the result. The
// test pins that the failure is reported (never a silently broken mesh). When the connection
// is fixed, a case here starts failing: move it to the guarantee tests and drop it here.
// Reproduce: nhmd generate quad-plane --lo -1.12 -1.12 L --hi 1.12 1.12 1.12 --cells 40 40 2
//            --axis 2 --seed 1 -o p.vtk && nhmd insert p.vtk ../shared/data/surfaces/sphere.obj -o o.vtk
#include <gtest/gtest.h>

#include <string>

#include "generators/catalog.hpp"
#include "insert/insert.hpp"
#include "io/mesh_io.hpp"

namespace nhmd {
namespace {

insert::InsertReport sphere_in_plane_at(double z) {
  gen::Params p;
  p.lo = std::array<double, 3>{-1.12, -1.12, 2 * z - 1.12};
  p.hi = std::array<double, 3>{1.12, 1.12, 1.12};
  p.cells = std::array<int, 3>{40, 40, 2};
  p.axis = 2;
  const gen::Generated plane = gen::generate(*gen::find_kind("quad-plane"), p);
  const MeshArrays tool = io::read_mesh(std::string(NHMD_SHARED_DIR) + "/data/surfaces/sphere.obj");
  return insert::insert_mesh(plane.mesh, tool, {}).report;
}

class SphereObjCutByAPlane : public ::testing::TestWithParam<double> {};

// Found 2026-12-13 by hand (planes at 4 of 5 heights through sphere.obj, radius 0.7): a fan
// triangle along the shortest tool path crosses the target plane.
TEST_P(SphereObjCutByAPlane, KnownFailureIsReportedNotWritten) {
  const insert::InsertReport r = sphere_in_plane_at(GetParam());
  EXPECT_FALSE(r.ok()) << "plane z = " << GetParam() << " now inserts cleanly: move it to the guarantee tests";
  EXPECT_FALSE(r.failures.empty());
}
INSTANTIATE_TEST_SUITE_P(KnownFailures, SphereObjCutByAPlane, ::testing::Values(0.30, 0.40, 0.441, 0.50));

TEST(SphereObjCutByAPlane, AHeightThatWorksMeetsTheSelfCheck) {
  EXPECT_TRUE(sphere_in_plane_at(0.55).ok());
}

}  // namespace
}  // namespace nhmd
