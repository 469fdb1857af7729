// The one orientation rule (README "Orientation"): two 2D cells on a manifold edge traverse it in
// opposite directions; non-manifold edges are exempt. The core's judge
// (src/mesh/surface_orientation.hpp: `nhmd inside`, the input check of `nhmd insert`) and the
// conformity oracle of `nhmd check` (its own code) must agree, and a closed surface that breaks
// the rule fails `check`, `inside` and `insert` alike.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>

#include "check/input_check.hpp"
#include "generators/shells.hpp"
#include "io/mesh_io.hpp"
#include "mesh/surface_orientation.hpp"
#include "reference/check.hpp"
#include "reference/conformity.hpp"
#include "support/files.hpp"

namespace nhmd::test {
namespace {
using ::testing::HasSubstr;

void flip(MeshArrays& m, std::size_t c) {
  std::reverse(m.connectivity.begin() + m.offsets[c], m.connectivity.begin() + m.offsets[c + 1]);
}

std::size_t oracle_count(const ref::Verdict& v, const std::string& kind) {
  const auto it = v.counts.find(kind);
  return it == v.counts.end() ? 0 : it->second;
}

TEST(OrientationRule, SphereWithOneFlippedTriangleBreaksItOnThreeEdges) {
  MeshArrays s = gen::tri_sphere({0, 0, 0}, 1, 2);
  EXPECT_TRUE(judge_surface_edges(polygons_of_2d_cells(s)).consistent());
  EXPECT_TRUE(ref::check_conformity(s).passed());
  flip(s, 7);
  const SurfaceEdges e = judge_surface_edges(polygons_of_2d_cells(s));
  EXPECT_TRUE(e.closed());
  ASSERT_EQ(e.inconsistent.size(), 3u);
  for (const SurfaceEdge& x : e.inconsistent) EXPECT_TRUE(x.first == 7 || x.second == 7);
  const ref::Verdict v = ref::check_conformity(s);
  EXPECT_FALSE(v.passed());
  EXPECT_EQ(oracle_count(v, "surface_orientation_inconsistent"), 3u);
  EXPECT_EQ(v.tallies.at("surface_inconsistent_edges_closed"), 3u);
  ASSERT_FALSE(v.offenders.empty());
  EXPECT_THAT(v.offenders[0].detail, HasSubstr("opposite directions"));
  EXPECT_FALSE(ref::check_mesh(s).passed());
  // The input check of `nhmd insert` refuses it by the same rule.
  const check::InputCheck in = check::check_tool(s, "sphere");
  EXPECT_FALSE(in.ok());
  EXPECT_TRUE(std::any_of(in.problems.begin(), in.problems.end(), [](const check::InputProblem& p) {
    return p.kind == check::ProblemKind::surface_misoriented;
  }));
}

TEST(OrientationRule, OpenSheetIsATallyNotAViolation) {
  MeshArrays s = gen::tri_sphere({0, 0, 0}, 1, 2);
  // Drop the last triangle: the surface is open, its flipped triangle is a figure only.
  s.cell_types.pop_back();
  s.offsets.pop_back();
  s.connectivity.resize(s.offsets.back());
  flip(s, 3);
  const SurfaceEdges e = judge_surface_edges(polygons_of_2d_cells(s));
  EXPECT_FALSE(e.closed());
  EXPECT_EQ(e.inconsistent.size(), 3u);
  const ref::Verdict v = ref::check_conformity(s);
  EXPECT_EQ(oracle_count(v, "surface_orientation_inconsistent"), 0u);
  EXPECT_EQ(v.tallies.at("surface_inconsistent_edges"), 3u);
}

TEST(OrientationRule, NonManifoldEdgesAreExempt) {
  // Two tetrahedron surfaces sharing edge 0-1, the second one reversed as a whole (inward: the
  // rule does not say which side is out): every manifold edge is consistent, the shared edge has
  // four uses and is exempt.
  MeshArrays m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, -1, 0}, {0, 0, -1}};
  for (const auto& t : std::vector<std::vector<index_t>>{{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}})
    m.add_cell(CellType::triangle, t);
  for (const auto& t : std::vector<std::vector<index_t>>{{0, 1, 4}, {0, 5, 1}, {1, 5, 4}, {0, 4, 5}})
    m.add_cell(CellType::triangle, t);
  const SurfaceEdges e = judge_surface_edges(polygons_of_2d_cells(m));
  EXPECT_TRUE(e.closed());
  EXPECT_TRUE(e.consistent());
  EXPECT_EQ(e.non_manifold, 1u);
  EXPECT_EQ(ref::check_conformity(m).tallies.at("surface_non_manifold_edges"), 1u);
  EXPECT_EQ(oracle_count(ref::check_conformity(m), "surface_orientation_inconsistent"), 0u);
}

TEST(OrientationRule, BoundaryLabelsOfVolumesAndDuplicatesAreExempt) {
  // A hex with its six boundary quads, one of them reversed (as Gmsh's built-in kernel writes
  // physical surfaces): the hex's faces carry the orientation, the quads are labels.
  MeshArrays m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  m.add_cell(CellType::hexahedron, {0, 1, 2, 3, 4, 5, 6, 7});
  for (const auto& q : std::vector<std::vector<index_t>>{
           {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {0, 4, 7, 3}})
    m.add_cell(CellType::quadrilateral, q);
  EXPECT_TRUE(ref::check_conformity(m).passed());
  flip(m, 1);
  const ref::Verdict v = ref::check_conformity(m);
  EXPECT_EQ(v.tallies.at("surface_inconsistent_edges"), 4u);
  EXPECT_EQ(oracle_count(v, "surface_orientation_inconsistent"), 0u) << v.offenders.at(0).detail;
  // The same quads without the hex: a closed surface, and the reversed quad is a violation.
  MeshArrays s = m;
  s.cell_types.erase(s.cell_types.begin());
  s.connectivity.erase(s.connectivity.begin(), s.connectivity.begin() + 8);
  s.offsets.erase(s.offsets.begin());
  for (auto& o : s.offsets) o -= 8;
  EXPECT_EQ(oracle_count(ref::check_conformity(s), "surface_orientation_inconsistent"), 4u);
  // Two copies of one quad, same order: a duplicate (overlap's), not an orientation break.
  MeshArrays d;
  d.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  d.add_cell(CellType::quadrilateral, {0, 1, 2, 3});
  d.add_cell(CellType::quadrilateral, {1, 2, 3, 0});
  EXPECT_EQ(oracle_count(ref::check_conformity(d), "surface_orientation_inconsistent"), 0u);
}

// The core's judge and the oracle agree on every closed surface with random flips.
RC_GTEST_PROP(OrientationRule, CoreAndOracleAgreeOnRandomFlips, ()) {
  const bool quads = *rc::gen::arbitrary<bool>();
  MeshArrays s = quads ? gen::quad_sphere({0, 0, 0}, 1, 3) : gen::tri_sphere({0, 0, 0}, 1, 1);
  const auto flips = *rc::gen::container<std::vector<std::size_t>>(rc::gen::inRange<std::size_t>(0, s.num_cells()));
  std::vector<char> flipped(s.num_cells(), 0);
  for (std::size_t c : flips) {
    flip(s, c);
    flipped[c] ^= 1;
  }
  const SurfaceEdges e = judge_surface_edges(polygons_of_2d_cells(s));
  const ref::Verdict v = ref::check_conformity(s);
  RC_ASSERT(e.closed());
  RC_ASSERT(oracle_count(v, "surface_orientation_inconsistent") == e.inconsistent.size());
  // Independent of both: an edge is inconsistent iff exactly one of its two cells is flipped.
  for (const SurfaceEdge& x : e.inconsistent) RC_ASSERT(flipped[x.first] != flipped[x.second]);
  std::size_t expected = 0;
  for (std::size_t c = 0; c < s.num_cells(); ++c) expected += flipped[c];
  RC_ASSERT((expected == 0 || expected == s.num_cells()) == e.consistent());
}

TEST(OrientationRule, CheckInsideAndInsertRefuseTheSameFile) {
  TempDir d;
  MeshArrays s = gen::tri_sphere({0, 0, 0}, 1, 2);
  flip(s, 7);
  io::write_mesh(d / "flipped.off", s);
  std::ofstream(d / "points.txt") << "0 0 0\n";
  const CommandResult c = run_command(std::string(NHMD_CLI) + " check " + (d / "flipped.off") + " 2>&1");
  EXPECT_EQ(c.exit_code, 1) << c.output;
  EXPECT_THAT(c.output, HasSubstr("surface_orientation_inconsistent"));
  const CommandResult i =
      run_command(std::string(NHMD_CLI) + " inside " + (d / "flipped.off") + " " + (d / "points.txt") + " 2>&1");
  EXPECT_EQ(i.exit_code, 2) << i.output;
  EXPECT_THAT(i.output, HasSubstr("not consistently oriented: 3 edges"));
}

}  // namespace
}  // namespace nhmd::test
