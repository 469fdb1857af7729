// The tool's closed triangle surface: extraction from surface and volume tools, the quad
// diagonal rule, and rejection of open or inconsistently oriented surfaces with the edges named.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "generators/box.hpp"
#include "inside_shapes_test.hpp"
#include "insert/tool_surface.hpp"
#include "mesh/error.hpp"
#include "support/input_error.hpp"

namespace nhmd::insert {
namespace {

using ::testing::HasSubstr;

std::string error_of(const MeshArrays& m) {
  return test::input_error_of([&] { (void)build_tool_surface(m, "tool.vtk"); });
}

TEST(ToolSurface, QuadBoxSurfaceIsClosedAndOutward) {
  const MeshArrays m = test::quad_box_surface({0, 0, 0}, {1, 2, 3}, 2);
  const ToolSurface s = build_tool_surface(m, "box");
  EXPECT_FALSE(s.from_volume);
  EXPECT_EQ(s.triangles.size(), 6u * 4u * 2u);
  EXPECT_EQ(s.source_cell.size(), s.triangles.size());
  EXPECT_DOUBLE_EQ(signed_volume6(s), 6.0 * 6.0);
  EXPECT_TRUE(find_defects(s).ok());
}

TEST(ToolSurface, VolumeToolUsesItsOutwardBoundary) {
  const MeshArrays m = gen::hex_box({{0, 0, 0}, {2, 3, 4}, {2, 3, 4}});
  const ToolSurface s = build_tool_surface(m, "hexes");
  EXPECT_TRUE(s.from_volume);
  EXPECT_EQ(s.triangles.size(), 2u * 2u * (2 * 3 + 3 * 4 + 2 * 4));
  EXPECT_NEAR(signed_volume6(s), 6.0 * 24.0, 1e-9);
  // Every triangle is a face of the 3D cell it names.
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const auto cell = m.cell(s.source_cell[t]);
    for (index_t v : s.triangles[t]) EXPECT_NE(std::find(cell.begin(), cell.end(), v), cell.end());
  }
}

TEST(ToolSurface, VolumeToolIgnoresItsSurfaceAndLineCells) {
  MeshArrays m = gen::hex_box({{0, 0, 0}, {1, 1, 1}, {1, 1, 1}});
  m.add_cell(CellType::quadrilateral, {0, 1, 3, 2});  // a stray boundary quad, as Gmsh writes
  m.add_cell(CellType::line, {0, 1});
  const ToolSurface s = build_tool_surface(m, "hex");
  EXPECT_EQ(s.triangles.size(), 12u);
}

TEST(ToolSurface, QuadDiagonalGoesThroughTheSmallestIdWhereverTheListStarts) {
  MeshArrays a, b;
  a.points = b.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0},
                         {0, 0, 0}, {0, 0, 0}};
  a.add_cell(CellType::quadrilateral, {5, 2, 7, 9});
  b.add_cell(CellType::quadrilateral, {7, 9, 5, 2});
  const auto sa = extract_tool_surface(a, "a"), sb = extract_tool_surface(b, "b");
  using T = std::array<index_t, 3>;
  EXPECT_EQ(sa.triangles, (std::vector<T>{{2, 7, 9}, {2, 9, 5}}));
  EXPECT_EQ(sb.triangles, sa.triangles);
}

TEST(ToolSurface, CollapsedTrianglesAreDropped) {
  MeshArrays m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  m.add_cell(CellType::quadrilateral, {0, 1, 1, 2});  // (0 1 1) is collapsed, (0 1 2) kept
  EXPECT_EQ(extract_tool_surface(m, "q").triangles.size(), 1u);
}

TEST(ToolSurface, OpenSurfaceIsRejectedNamingItsEdges) {
  MeshArrays m = test::quad_box_surface({0, 0, 0}, {1, 1, 1}, 2);
  // Drop the last quad: its four edges become open.
  m.cell_types.pop_back();
  m.offsets.pop_back();
  m.connectivity.resize(m.offsets.back());
  const std::string msg = error_of(m);
  EXPECT_THAT(msg, HasSubstr("tool.vtk"));
  EXPECT_THAT(msg, HasSubstr("not closed: 4 open edges"));
  EXPECT_THAT(msg, HasSubstr("used 1x"));
  EXPECT_THAT(msg, HasSubstr("first 4:"));
  const auto d = find_defects(extract_tool_surface(m, "t"));
  ASSERT_EQ(d.open_edges.size(), 4u);
  for (const EdgeUse& e : d.open_edges) {
    EXPECT_LT(e.a, e.b);
    EXPECT_EQ(e.uses, 1u);
    // The message names each open edge by its nodes and coordinates.
    const auto& p = m.points[e.a];
    EXPECT_THAT(msg, HasSubstr(fmt::format("nodes {}-{} ({}, {}, {})", e.a, e.b, p[0], p[1], p[2])));
  }
}

TEST(ToolSurface, FlippedQuadIsRejectedAsInconsistentlyOriented) {
  MeshArrays m = test::quad_box_surface({0, 0, 0}, {1, 1, 1}, 2);
  std::reverse(m.connectivity.begin() + m.offsets[3], m.connectivity.begin() + m.offsets[4]);
  const std::string msg = error_of(m);
  EXPECT_THAT(msg, HasSubstr("not consistently oriented: 4 edges"));
}

TEST(ToolSurface, NonManifoldButEvenSurfaceIsAccepted) {
  // Two unit cubes touching along the edge x = y = 1: that edge has four triangles.
  MeshArrays a = test::quad_box_surface({0, 0, 0}, {1, 1, 1}, 1);
  const MeshArrays b = test::quad_box_surface({1, 1, 0}, {2, 2, 1}, 1);
  // Merge b into a, sharing the nodes of the common edge.
  std::vector<index_t> map(b.points.size());
  for (std::size_t i = 0; i < b.points.size(); ++i) {
    auto it = std::find(a.points.begin(), a.points.end(), b.points[i]);
    map[i] = static_cast<index_t>(it - a.points.begin());
    if (it == a.points.end()) a.points.push_back(b.points[i]);
  }
  for (std::size_t c = 0; c < b.num_cells(); ++c) {
    std::vector<index_t> n;
    for (index_t v : b.cell(c)) n.push_back(map[v]);
    a.add_cell(CellType::quadrilateral, n);
  }
  const ToolSurface s = build_tool_surface(a, "two cubes");
  EXPECT_EQ(s.triangles.size(), 24u);
}

TEST(ToolSurface, ToolWithoutSurfaceOrVolumeIsRejected) {
  MeshArrays m;
  m.points = {{0, 0, 0}, {1, 0, 0}};
  m.add_cell(CellType::line, {0, 1});
  EXPECT_THAT(error_of(m), HasSubstr("no surface (2D) or volume (3D) cells"));
  EXPECT_THAT(error_of(MeshArrays{}), HasSubstr("no surface"));
}

}  // namespace
}  // namespace nhmd::insert
