// The insertion oracle on hand-made insertions into a 4x4x4 hex box [0,4]^3: a correct one
// (a volume tool with a filled gap, and a closed-shell tool) passes every oracle; each broken
// one (tool cell moved by one ulp, target nodes left inside the tool, an open gap) is flagged
// by the insertion oracle while validity, conformity and overlap raise no false alarm.
#include <gtest/gtest.h>

#include <cmath>

#include "generators/box.hpp"
#include "mesh_cases.hpp"
#include "reference/check.hpp"
#include "reference/faces.hpp"
#include "reference/insertion.hpp"
#include "reference/origin.hpp"
#include "support/verdicts.hpp"

namespace nhmd::test {
namespace {
namespace origin = ref::origin;

struct Case {
  MeshArrays target, tool, output;
};

std::array<double, 3> at(const MeshArrays& m, index_t n) { return m.points[n]; }

bool in_cavity(const MeshArrays& m, std::size_t c) {
  std::array<double, 3> g{0, 0, 0};
  for (index_t n : m.cell(c))
    for (int k = 0; k < 3; ++k) g[k] += m.points[n][k] / 8;
  return g[0] > 1 && g[0] < 3 && g[1] > 1 && g[1] < 3 && g[2] > 1 && g[2] < 3;
}

void add(Builder& b, const MeshArrays& from, std::size_t c, std::int64_t org) {
  std::vector<index_t> n;
  for (index_t i : from.cell(c)) n.push_back(b.node(at(from, i)));
  b.m.add_cell(from.cell_types[c], n);
  b.m.cell_data[origin::cell_data_name].push_back(org);
}

/// Tool: 2x2x2 hexes on [1.25,2.75]^3; the cavity [1,3]^3 is emptied and the gap filled by
/// one hex per tool boundary quad, joining it to the matching cavity quad.
Case volume_tool_case(bool drop_one_filler = false) {
  Case k;
  k.target = gen::hex_box({{0, 0, 0}, {4, 4, 4}, {4, 4, 4}});
  k.tool = gen::hex_box({{1.25, 1.25, 1.25}, {2.75, 2.75, 2.75}, {2, 2, 2}});
  Builder b;
  for (std::size_t c = 0; c < k.target.num_cells(); ++c)
    if (!in_cavity(k.target, c)) add(b, k.target, c, origin::target_kept);
  bool dropped = false;
  for (const auto& f : ref::boundary_faces(k.tool)) {
    if (drop_one_filler && !dropped) {
      dropped = true;
      continue;
    }
    std::vector<index_t> n;
    for (int i = 0; i < 4; ++i) n.push_back(b.node(at(k.tool, f[i])));
    for (int i = 0; i < 4; ++i) {
      auto p = at(k.tool, f[i]);
      for (double& x : p) x = 1 + (x - 1.25) / 0.75;  // exact: 1.25, 2, 2.75 -> 1, 2, 3
      n.push_back(b.node(p));
    }
    b.m.add_cell(CellType::hexahedron, n);
    b.m.cell_data[origin::cell_data_name].push_back(origin::filler);
  }
  for (std::size_t c = 0; c < k.tool.num_cells(); ++c) add(b, k.tool, c, origin::tool);
  k.output = b.m;
  return k;
}

/// Tool: the closed shell of [1,3]^3 as 24 unit quads (outward); output: the target without
/// the 8 cells inside the shell, plus the shell quads.
Case shell_tool_case(bool keep_inside = false) {
  Case k;
  k.target = gen::hex_box({{0, 0, 0}, {4, 4, 4}, {4, 4, 4}});
  const MeshArrays inner = gen::hex_box({{1, 1, 1}, {3, 3, 3}, {2, 2, 2}});
  Builder tb;
  for (const auto& f : ref::boundary_faces(inner))
    tb.cell(CellType::quadrilateral, {at(inner, f[0]), at(inner, f[1]), at(inner, f[2]), at(inner, f[3])});
  k.tool = tb.m;
  Builder b;
  for (std::size_t c = 0; c < k.target.num_cells(); ++c)
    if (keep_inside || !in_cavity(k.target, c)) add(b, k.target, c, origin::target_kept);
  for (std::size_t c = 0; c < k.tool.num_cells(); ++c) add(b, k.tool, c, origin::tool);
  k.output = b.m;
  return k;
}

void expect_others_pass(const ref::CheckReport& r) {
  for (std::size_t i = 0; i < 3; ++i) EXPECT_TRUE(r.verdicts[i].passed()) << why(r);
}

TEST(InsertionOracle, CorrectVolumeInsertionWithFilledGapPasses) {
  const Case k = volume_tool_case();
  const auto r = ref::check_insertion_output(k.output, k.target, k.tool);
  EXPECT_TRUE(r.passed()) << why(r);
  const auto& v = r.verdicts[3];
  EXPECT_EQ(v.tallies.at("filler_cells"), 24);
  EXPECT_NEAR(v.measures.at("filler_volume"), 8 - 1.5 * 1.5 * 1.5, 1e-12);
  EXPECT_NEAR(v.measures.at("gap_tetgen_volume"), 8 - 1.5 * 1.5 * 1.5, 1e-9);
  EXPECT_EQ(v.tallies.at("gap_intersecting_pairs"), 0);
  EXPECT_DOUBLE_EQ(v.measures.at("volume_output"), 64);
}

TEST(InsertionOracle, CorrectShellInsertionPasses) {
  const Case k = shell_tool_case();
  const auto r = ref::check_insertion_output(k.output, k.target, k.tool);
  EXPECT_TRUE(r.passed()) << why(r);
  EXPECT_DOUBLE_EQ(r.verdicts[3].measures.at("volume_expected"), 56);
}

TEST(InsertionOracle, ToolCellMovedByOneUlp) {
  Case k = volume_tool_case();
  // The tool's corner node (1.25,1.25,1.25) belongs to one tool cell (and to filler cells).
  for (auto& p : k.output.points)
    if (p == std::array<double, 3>{1.25, 1.25, 1.25}) p[0] = std::nextafter(p[0], 2.0);
  const auto r = ref::check_insertion_output(k.output, k.target, k.tool);
  expect_others_pass(r);
  EXPECT_EQ(r.verdicts[3].violations, 1u) << why(r);
  EXPECT_EQ(count(r.verdicts[3], "tool_cell_missing"), 1u);
}

TEST(InsertionOracle, TargetNodesLeftInsideTheTool) {
  const Case k = shell_tool_case(/*keep_inside=*/true);
  const auto r = ref::check_insertion_output(k.output, k.target, k.tool);
  expect_others_pass(r);
  const auto& v = r.verdicts[3];
  EXPECT_EQ(count(v, "node_inside_tool"), 1u) << why(r);  // (2,2,2): the others are on the shell
  EXPECT_EQ(v.offenders.at(0).points.at(0), (std::array<double, 3>{2, 2, 2}));
  EXPECT_EQ(count(v, "missing_boundary_face"), 24u);  // the shell is not a boundary of the output
  EXPECT_EQ(count(v, "volume_mismatch"), 1u);
  EXPECT_EQ(count(v, "tool_cell_missing"), 0u);
}

TEST(InsertionOracle, OpenGap) {
  const Case k = volume_tool_case(/*drop_one_filler=*/true);
  const auto r = ref::check_insertion_output(k.output, k.target, k.tool);
  expect_others_pass(r);
  const auto& v = r.verdicts[3];
  // The hole's six faces: a cavity quad, a tool quad and the sides of the four neighbouring fillers.
  EXPECT_EQ(count(v, "unexpected_boundary_face"), 6u) << why(r);
  EXPECT_EQ(count(v, "volume_mismatch"), 1u);
  EXPECT_EQ(count(v, "tool_cell_missing"), 0u);
  EXPECT_EQ(count(v, "node_inside_tool"), 0u);
}

TEST(InsertionOracle, OriginConstantsArePinned) {
  EXPECT_EQ(origin::target_kept, 0);
  EXPECT_EQ(origin::target_modified, 1);
  EXPECT_EQ(origin::tool, 2);
  EXPECT_EQ(origin::filler, 3);
}

}  // namespace
}  // namespace nhmd::test
