// The insertion oracle on surface and line targets (guarantee 3 in its surface and line forms,
// guarantee 2 for cells of every dimension), on hand-made insertions of the hex box [1,3]^3
// (2x2x2 hexes) into the quad plane z = 2 over [0,4]^2 (4x4 quads) and into the line
// y = z = 2, x in [0,4] (4 segments). A correct output passes every oracle; each broken one is
// flagged by the insertion oracle with exactly the broken property.
#include <gtest/gtest.h>

#include <set>

#include "generators/box.hpp"
#include "mesh_cases.hpp"
#include "reference/check.hpp"
#include "reference/insertion.hpp"
#include "reference/origin.hpp"
#include "support/verdicts.hpp"

namespace nhmd::test {
namespace {
namespace origin = ref::origin;
using P = std::array<double, 3>;

struct Case {
  MeshArrays target, tool, output;
};

struct Out {
  Builder b;
  void cell(CellType t, std::initializer_list<P> pts, std::int64_t org) {
    b.cell(t, pts);
    b.m.cell_data[origin::cell_data_name].push_back(org);
  }
  void copy(const MeshArrays& from, std::size_t c, std::int64_t org) {
    std::vector<index_t> n;
    for (index_t i : from.cell(c)) n.push_back(b.node(from.points[i]));
    b.m.add_cell(from.cell_types[c], n);
    b.m.cell_data[origin::cell_data_name].push_back(org);
  }
};

MeshArrays tool_box() { return gen::hex_box({{1, 1, 1}, {3, 3, 3}, {2, 2, 2}}); }

/// Keep(i, j) says whether the quad [i,i+1]x[j,j+1] is kept; by default the 12 outside [1,3]^2.
template <class Keep>
Case surface_case(Keep keep) {
  Case k;
  Builder t;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)
      t.cell(CellType::quadrilateral, {{double(i), double(j), 2}, {i + 1.0, double(j), 2}, {i + 1.0, j + 1.0, 2},
                                       {double(i), j + 1.0, 2}});
  k.target = t.m;
  k.tool = tool_box();
  Out o;
  for (std::size_t c = 0; c < k.tool.num_cells(); ++c) o.copy(k.tool, c, origin::tool);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)
      if (keep(i, j)) o.copy(k.target, static_cast<std::size_t>(i + 4 * j), origin::target_kept);
  k.output = o.b.m;
  return k;
}
bool outside_tool(int i, int j) { return i == 0 || i == 3 || j == 0 || j == 3; }

Case line_case(double first_end = 1) {
  Case k;
  Builder t;
  for (int i = 0; i < 4; ++i) t.cell(CellType::line, {{double(i), 2, 2}, {i + 1.0, 2, 2}});
  k.target = t.m;
  k.tool = tool_box();
  Out o;
  for (std::size_t c = 0; c < k.tool.num_cells(); ++c) o.copy(k.tool, c, origin::tool);
  o.cell(CellType::line, {{0, 2, 2}, {first_end, 2, 2}}, origin::target_kept);
  o.copy(k.target, 3, origin::target_kept);
  k.output = o.b.m;
  return k;
}

TEST(InsertionLower, CorrectSurfaceInsertionPasses) {
  const Case k = surface_case(outside_tool);
  const auto r = ref::check_insertion_output(k.output, k.target, k.tool);
  EXPECT_TRUE(r.passed()) << why(r);
  const auto& v = verdict(r, "insertion");
  EXPECT_EQ(v.tallies.at("surface_open_edges"), 24);  // the outer square and the ring on the tool
  EXPECT_EQ(v.tallies.at("surface_open_edges_on_target_boundary"), 16);
  EXPECT_EQ(v.tallies.at("surface_open_edges_on_tool"), 8);
}

TEST(InsertionLower, SurfaceHoleLeavesOpenEdges) {
  // The quad [1,2]x[0,1] dropped: its neighbours' edges x=1 and x=2 are open, and they are
  // neither target boundary nor tool edges (each joins a target boundary node to a tool node,
  // but as an edge of a kept target cell, not of a filler).
  const Case k = surface_case([](int i, int j) { return outside_tool(i, j) && !(i == 1 && j == 0); });
  const auto r = ref::check_insertion_output(k.output, k.target, k.tool);
  for (const char* o : {"validity", "conformity", "overlap"}) EXPECT_TRUE(verdict(r, o).passed()) << why(r);
  const auto& v = verdict(r, "insertion");
  EXPECT_EQ(count(v, "open_surface_edge"), 2u) << why(r);
  EXPECT_EQ(v.violations, 2u) << why(r);
  ASSERT_EQ(v.offenders.size(), 2u);
  std::set<double> xs;
  for (const auto& f : v.offenders) {
    EXPECT_EQ(f.points.at(0)[0], f.points.at(1)[0]);
    xs.insert(f.points.at(0)[0]);
  }
  EXPECT_EQ(xs, (std::set<double>{1, 2}));
}

TEST(InsertionLower, FillerBridgingTheTargetBoundaryToTheToolIsAllowed) {
  // Without the quad [1,2]x[0,1]: fillers (1,0)-(2,0)-(1,1) and (2,0)-(2,1)-(1,1) close the
  // hole; the same quad dropped and only the first filler leaves the edge (2,0)-(1,1) open, a
  // filler edge from a target boundary node to a tool node: allowed, counted as bridging.
  Case k = surface_case([](int i, int j) { return outside_tool(i, j) && !(i == 1 && j == 0); });
  Out o;
  o.b.m = k.output;
  for (std::size_t i = 0; i < o.b.m.num_points(); ++i) o.b.ids.emplace(o.b.m.points[i], static_cast<index_t>(i));
  o.cell(CellType::triangle, {{1, 0, 2}, {2, 0, 2}, {1, 1, 2}}, origin::filler);
  Case one_filler = k;
  one_filler.output = o.b.m;
  o.cell(CellType::triangle, {{2, 0, 2}, {2, 1, 2}, {1, 1, 2}}, origin::filler);
  k.output = o.b.m;
  auto r = ref::check_insertion_output(k.output, k.target, k.tool);
  EXPECT_TRUE(r.passed()) << why(r);
  EXPECT_EQ(verdict(r, "insertion").tallies.at("surface_open_edges_bridging"), 0);
  // One filler: its edge (2,0)-(1,1) bridges; the kept quad [2,3]x[0,1]'s edge x=2 is open.
  r = ref::check_insertion_output(one_filler.output, one_filler.target, one_filler.tool);
  const auto& v = verdict(r, "insertion");
  EXPECT_EQ(v.tallies.at("surface_open_edges_bridging"), 1) << why(r);
  EXPECT_EQ(count(v, "open_surface_edge"), 1u) << why(r);
  EXPECT_EQ(v.offenders.at(0).points.at(0)[0], 2);
  EXPECT_EQ(v.offenders.at(0).points.at(1)[0], 2);
}

// The orientation rule (issues 17 and 19): two 2D cells on a manifold edge traverse it in
// opposite directions. The two fillers of the hole [1,2]x[0,1] continue the kept quads'
// orientation (counter-clockwise seen from +z) and pass; the second one turned clockwise
// traverses (2,0)-(2,1) as its kept neighbour does and (2,0)-(1,1) as the first filler does:
// two violations, named as such, and nothing else broken.
TEST(InsertionLower, FillerAgainstTheKeptCellsOrientationIsAViolation) {
  Case k = surface_case([](int i, int j) { return outside_tool(i, j) && !(i == 1 && j == 0); });
  Out o;
  o.b.m = k.output;
  for (std::size_t i = 0; i < o.b.m.num_points(); ++i) o.b.ids.emplace(o.b.m.points[i], static_cast<index_t>(i));
  o.cell(CellType::triangle, {{1, 0, 2}, {2, 0, 2}, {1, 1, 2}}, origin::filler);
  Case flipped = k;
  Out f = o;
  o.cell(CellType::triangle, {{2, 0, 2}, {2, 1, 2}, {1, 1, 2}}, origin::filler);
  f.cell(CellType::triangle, {{2, 0, 2}, {1, 1, 2}, {2, 1, 2}}, origin::filler);
  k.output = o.b.m;
  flipped.output = f.b.m;
  auto r = ref::check_insertion_output(k.output, k.target, k.tool);
  EXPECT_TRUE(r.passed()) << why(r);
  EXPECT_EQ(verdict(r, "insertion").tallies.at("surface_orientation_inconsistent_edges"), 0);
  r = ref::check_insertion_output(flipped.output, flipped.target, flipped.tool);
  for (const char* oracle : {"validity", "conformity", "overlap"}) EXPECT_TRUE(verdict(r, oracle).passed()) << why(r);
  const auto& v = verdict(r, "insertion");
  EXPECT_EQ(count(v, "surface_orientation_inconsistent"), 2u) << why(r);
  EXPECT_EQ(v.violations, 2u) << why(r);
  EXPECT_EQ(v.tallies.at("surface_orientation_inconsistent_edges"), 2);
  std::set<std::pair<double, double>> ends;  // x of the two ends of each offending edge
  for (const auto& off : v.offenders) ends.insert(std::minmax(off.points.at(0)[0], off.points.at(1)[0]));
  EXPECT_EQ(ends, (std::set<std::pair<double, double>>{{2, 2}, {1, 2}}));
}

// A target that breaks the rule itself (one quad turned clockwise): the output keeps that quad
// as it is, so its edges are the target's business. The oracle notes it and does not judge.
TEST(InsertionLower, TargetThatBreaksTheOrientationRuleIsNotedNotJudged) {
  Case k = surface_case(outside_tool);
  auto flip = [](MeshArrays& m, std::size_t c) {
    std::swap(m.connectivity[m.offsets[c] + 1], m.connectivity[m.offsets[c] + 3]);
  };
  flip(k.target, 0);
  const auto& origin_of = k.output.cell_data.at(origin::cell_data_name);
  for (std::size_t c = 0; c < k.output.num_cells(); ++c)
    if (origin_of[c] == origin::target_kept) {  // the first kept quad is the target's quad 0
      flip(k.output, c);
      break;
    }
  const auto r = ref::check_insertion_output(k.output, k.target, k.tool);
  const auto& v = verdict(r, "insertion");
  EXPECT_EQ(count(v, "surface_orientation_inconsistent"), 0u) << why(r);
  bool noted = false;
  for (const auto& n : v.notes) noted = noted || n.find("orientation") != std::string::npos;
  EXPECT_TRUE(noted) << why(r);
  EXPECT_TRUE(r.passed()) << why(r);
}

TEST(InsertionLower, FillerTrianglesThroughAToolHexOverlapIt) {
  // Two triangles on tool nodes (1,1,1), (2,2,1), (2,2,2), in the diagonal plane of the tool
  // hex [1,2]^3 (through its interior), sharing all their edges: no open edge, no node inside.
  Case k = surface_case(outside_tool);
  Out o;
  o.b.m = k.output;
  for (std::size_t i = 0; i < o.b.m.num_points(); ++i) o.b.ids.emplace(o.b.m.points[i], static_cast<index_t>(i));
  o.cell(CellType::triangle, {{1, 1, 1}, {2, 2, 1}, {2, 2, 2}}, origin::filler);
  o.cell(CellType::triangle, {{1, 1, 1}, {2, 2, 2}, {2, 2, 1}}, origin::filler);
  k.output = o.b.m;
  const auto r = ref::check_insertion_output(k.output, k.target, k.tool);
  EXPECT_TRUE(verdict(r, "validity").passed()) << why(r);
  EXPECT_TRUE(verdict(r, "conformity").passed()) << why(r);
  const auto& v = verdict(r, "insertion");
  EXPECT_EQ(count(v, "overlaps_tool"), 2u) << why(r);
  EXPECT_EQ(v.violations, 2u) << why(r);
  const auto& ov = verdict(r, "overlap");  // a true alarm: the same overlaps, and the duplicate
  EXPECT_EQ(count(ov, "cell_crosses_volume"), 2u) << why(r);
  EXPECT_EQ(count(ov, "surface_cells_overlap"), 1u) << why(r);
}

TEST(InsertionLower, CorrectLineInsertionPasses) {
  const Case k = line_case();
  const auto r = ref::check_insertion_output(k.output, k.target, k.tool);
  EXPECT_TRUE(r.passed()) << why(r);
  const auto& v = verdict(r, "insertion");
  EXPECT_EQ(v.tallies.at("line_loose_ends"), 4);
  EXPECT_EQ(v.tallies.at("line_loose_ends_on_target"), 2);
  EXPECT_EQ(v.tallies.at("line_loose_ends_on_tool"), 2);
}

TEST(InsertionLower, LooseLineEnd) {
  const Case k = line_case(0.5);
  const auto r = ref::check_insertion_output(k.output, k.target, k.tool);
  for (const char* o : {"validity", "conformity", "overlap"}) EXPECT_TRUE(verdict(r, o).passed()) << why(r);
  const auto& v = verdict(r, "insertion");
  EXPECT_EQ(count(v, "loose_line_end"), 1u) << why(r);
  EXPECT_EQ(v.violations, 1u);
  EXPECT_EQ(v.offenders.at(0).points.at(0), (P{0.5, 2, 2}));
}

TEST(InsertionLower, FillerLineThroughAToolHex) {
  Case k = line_case();
  Out o;
  o.b.m = k.output;
  for (std::size_t i = 0; i < o.b.m.num_points(); ++i) o.b.ids.emplace(o.b.m.points[i], static_cast<index_t>(i));
  o.cell(CellType::line, {{1, 1, 1}, {2, 2, 2}}, origin::filler);  // the main diagonal of hex [1,2]^3
  k.output = o.b.m;
  const auto r = ref::check_insertion_output(k.output, k.target, k.tool);
  EXPECT_TRUE(verdict(r, "validity").passed()) << why(r);
  EXPECT_TRUE(verdict(r, "conformity").passed()) << why(r);
  const auto& v = verdict(r, "insertion");
  EXPECT_EQ(count(v, "overlaps_tool"), 1u) << why(r);
  EXPECT_EQ(v.violations, 1u) << why(r);  // both ends are tool nodes: no loose end
  EXPECT_EQ(count(verdict(r, "overlap"), "cell_crosses_volume"), 1u);
}

}  // namespace
}  // namespace nhmd::test
