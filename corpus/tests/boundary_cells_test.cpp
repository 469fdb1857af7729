// corpus/boundary_cells.hpp, the `boundary-cells` property: hand-made outputs of a two-hex
// target with its boundary quads and edge lines, each breaking (or keeping) one rule.
#include "corpus/boundary_cells.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace nhmd::corpus {
namespace {

// Two unit hexes along x ([0,2] x [0,1] x [0,1]); their ten boundary quads (hex 0 has the five
// faces x=0, y=0, y=1, z=0, z=1 of x<1; hex 1 the rest) and the line of the edge y=z=0 of each,
// with gmsh:physical 1 (volume), 11 (quads of hex 0), 12 (quads of hex 1), 21 (lines).
MeshArrays two_hexes() {
  MeshArrays m;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) m.points.push_back({double(i), double(j), double(k)});
  auto id = [](int i, int j, int k) { return static_cast<index_t>(i + 3 * (j + 2 * k)); };
  auto& phys = m.cell_data["gmsh:physical"];
  for (int i = 0; i < 2; ++i) {
    m.add_cell(CellType::hexahedron, {id(i, 0, 0), id(i + 1, 0, 0), id(i + 1, 1, 0), id(i, 1, 0), id(i, 0, 1),
                                      id(i + 1, 0, 1), id(i + 1, 1, 1), id(i, 1, 1)});
    phys.push_back(1);
  }
  for (int i = 0; i < 2; ++i) {
    const std::int64_t tag = 11 + i;
    m.add_cell(CellType::quadrilateral, {id(i, 0, 0), id(i, 1, 0), id(i + 1, 1, 0), id(i + 1, 0, 0)});  // z = 0
    m.add_cell(CellType::quadrilateral, {id(i, 0, 1), id(i + 1, 0, 1), id(i + 1, 1, 1), id(i, 1, 1)});  // z = 1
    m.add_cell(CellType::quadrilateral, {id(i, 0, 0), id(i + 1, 0, 0), id(i + 1, 0, 1), id(i, 0, 1)});  // y = 0
    m.add_cell(CellType::quadrilateral, {id(i, 1, 0), id(i, 1, 1), id(i + 1, 1, 1), id(i + 1, 1, 0)});  // y = 1
    const int x = i == 0 ? 0 : 2;
    m.add_cell(CellType::quadrilateral, {id(x, 0, 0), id(x, 0, 1), id(x, 1, 1), id(x, 1, 0)});          // x = 0 or 2
    for (int q = 0; q < 5; ++q) phys.push_back(tag);
  }
  for (int i = 0; i < 2; ++i) {
    m.add_cell(CellType::line, {id(i, 0, 0), id(i + 1, 0, 0)});
    phys.push_back(21);
  }
  return m;
}

// The output of "an insertion" that keeps the cells of `target` for which keep(c) holds, with
// origin given by origin_of(c), as nhmd insert writes it (cell data carried, "origin" added).
MeshArrays output_of(const MeshArrays& target, auto keep, auto origin_of) {
  MeshArrays out;
  out.points = target.points;
  for (std::size_t c = 0; c < target.num_cells(); ++c) {
    if (!keep(c)) continue;
    out.add_cell(target.cell_types[c], target.cell(c));
    for (const auto& [k, v] : target.cell_data) out.cell_data[k].push_back(v[c]);
    out.cell_data["origin"].push_back(origin_of(c));
  }
  return out;
}

bool mentions(const BoundaryCellVerdict& v, const std::string& text) {
  return std::any_of(v.violations.begin(), v.violations.end(),
                     [&](const std::string& s) { return s.find(text) != std::string::npos; });
}

TEST(BoundaryCells, TargetHasThem) {
  const MeshArrays t = two_hexes();
  EXPECT_TRUE(has_boundary_cells(t));
  MeshArrays hexes_only = output_of(t, [&](std::size_t c) { return c < 2; }, [](std::size_t) { return 0; });
  EXPECT_FALSE(has_boundary_cells(hexes_only));
}

TEST(BoundaryCells, EverythingKeptPasses) {
  const MeshArrays t = two_hexes();
  const MeshArrays out = output_of(t, [](std::size_t) { return true; }, [](std::size_t) { return 0; });
  const BoundaryCellVerdict v = check_boundary_cells(t, out);
  EXPECT_TRUE(v.violations.empty()) << v.violations.front();
  EXPECT_EQ(v.target_cells, 12u);
  EXPECT_EQ(v.required, 12u);
  EXPECT_EQ(v.output_cells, 12u);
}

TEST(BoundaryCellsRemoved, CellsOfARemovedHexGoWithIt) {
  // Hex 1 replaced by a filler with the same nodes (origin 3); its quads and line are dropped:
  // that is allowed, they bounded a removed cell. Keeping them is allowed too (a filler face).
  const MeshArrays t = two_hexes();
  const auto of_hex1 = [](std::size_t c) { return c == 1 || (c >= 7 && c <= 11) || c == 13; };
  const MeshArrays dropped = output_of(t, [&](std::size_t c) { return !of_hex1(c) || c == 1; },
                                       [](std::size_t c) { return c == 1 ? 3 : 0; });
  EXPECT_TRUE(check_boundary_cells(t, dropped).violations.empty());
  EXPECT_EQ(check_boundary_cells(t, dropped).required, 6u);
}

TEST(BoundaryCellsRemoved, AQuadThatOutlivesItsHexIsCaught) {
  const MeshArrays t = two_hexes();
  // Hex 1 removed with nothing in its place, but its quads and line stay.
  const MeshArrays out = output_of(t, [](std::size_t c) { return c != 1; }, [](std::size_t) { return 0; });
  const BoundaryCellVerdict v = check_boundary_cells(t, out);
  EXPECT_EQ(v.violations.size(), 6u);
  EXPECT_TRUE(mentions(v, "is not a face of any kept, modified or filler 3D cell"));
  EXPECT_TRUE(mentions(v, "is not an edge of any kept, modified or filler 3D cell"));
}

TEST(BoundaryCellsRemoved, AQuadOnAToolCellAloneIsCaught) {
  const MeshArrays t = two_hexes();
  // Hex 1 "becomes" a tool cell (origin 2): a kept quad on it bounds the tool alone.
  const MeshArrays out = output_of(t, [](std::size_t) { return true; }, [](std::size_t c) { return c == 1 ? 2 : 0; });
  EXPECT_EQ(check_boundary_cells(t, out).violations.size(), 6u);
}

TEST(BoundaryCellsKept, ALostQuadOfAKeptHexIsCaught) {
  const MeshArrays t = two_hexes();
  const MeshArrays out = output_of(t, [](std::size_t c) { return c != 2; }, [](std::size_t) { return 0; });
  const BoundaryCellVerdict v = check_boundary_cells(t, out);
  ASSERT_EQ(v.violations.size(), 1u);
  EXPECT_TRUE(mentions(v, "bounds a 3D cell kept unchanged but is not in the output"));
}

TEST(BoundaryCellsKept, AChangedOrMissingTagIsCaught) {
  const MeshArrays t = two_hexes();
  MeshArrays out = output_of(t, [](std::size_t) { return true; }, [](std::size_t) { return 0; });
  out.cell_data["gmsh:physical"][3] = 12;  // a quad of hex 0 relabelled as one of hex 1
  EXPECT_TRUE(mentions(check_boundary_cells(t, out), "carries gmsh:physical = 12, the target cell 3 had 11"));
  out.cell_data.erase("gmsh:physical");
  EXPECT_TRUE(mentions(check_boundary_cells(t, out), "\"gmsh:physical\" is not in the output"));
  out.cell_data.erase("origin");
  EXPECT_TRUE(mentions(check_boundary_cells(t, out), "no \"origin\" cell data"));
}

TEST(BoundaryCellsMoved, AQuadOnAMovedNodeMovesWithIt) {
  // Node (1,1,1), shared by both hexes, moves (an extraction onto S'): both hexes, their quads
  // and nothing else become "modified" (origin 1); they keep their tags.
  const MeshArrays t = two_hexes();
  const index_t moved = 1 + 3 * (1 + 2 * 1);
  MeshArrays out = output_of(t, [](std::size_t) { return true; }, [&](std::size_t c) {
    const auto n = t.cell(c);
    return std::find(n.begin(), n.end(), moved) != n.end() ? 1 : 0;
  });
  out.points[moved] = {1.1, 0.9, 0.95};
  BoundaryCellVerdict v = check_boundary_cells(t, out);
  EXPECT_TRUE(v.violations.empty()) << v.violations.front();
  EXPECT_EQ(v.required, 0u);  // both hexes use the moved node: no 3D cell is unchanged
  // A modified quad that claims a tag no target quad has is caught.
  for (std::size_t c = 0; c < out.num_cells(); ++c)
    if (out.cell_data["origin"][c] == 1 && out.cell_types[c] == CellType::quadrilateral) out.cell_data["gmsh:physical"][c] = 99;
  EXPECT_TRUE(mentions(check_boundary_cells(t, out), "which no 2D target cell has"));
  // A quad with origin 0 whose node moved is no target cell any more.
  out = output_of(t, [](std::size_t) { return true; }, [](std::size_t) { return 0; });
  out.points[moved] = {1.1, 0.9, 0.95};
  EXPECT_TRUE(mentions(check_boundary_cells(t, out), "has origin 0 (kept) but no target cell has its coordinates"));
}

}  // namespace
}  // namespace nhmd::corpus
