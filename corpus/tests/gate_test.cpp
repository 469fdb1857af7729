// corpus/gate.hpp: the clearance that decides, per volume row, between judged and pending.
#include "corpus/gate.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "generators/box.hpp"

namespace nhmd::corpus {
namespace {

// A 4 x 4 x 4 hex box [0,4]^3 (cell size 1), and a hex block tool [lo, hi] of cells of
// about 0.2 (its longest edge 0.2 exactly where a side is a multiple of 0.2).
MeshArrays box() { return gen::hex_box({{0, 0, 0}, {4, 4, 4}, {4, 4, 4}}); }
MeshArrays block(std::array<double, 3> lo, std::array<double, 3> hi) {
  std::array<int, 3> n{};
  for (int a = 0; a < 3; ++a) n[a] = std::max(1, static_cast<int>(std::ceil((hi[a] - lo[a]) / 0.2 - 1e-9)));
  return gen::hex_box({lo, hi, n});
}

TEST(Gate, ToolInTheMiddleIsClear) {
  const Clearance c = clearance(box(), block({1.2, 1.4, 1.2}, {2.8, 2.6, 2.8}));
  EXPECT_TRUE(c.tool_box_inside);
  EXPECT_NEAR(c.offset_reach, 0.1, 1e-12);
  EXPECT_TRUE(c.clear) << c.detail;
  EXPECT_TRUE(c.offset_clear) << c.detail;
  EXPECT_EQ(c.boundary_cells, 4u * 4 * 4 - 2 * 2 * 2);
  EXPECT_EQ(c.met_by_tool, 0u);
  EXPECT_EQ(c.met_by_offset, 0u);
}

TEST(Gate, ToolInABoundaryCellIsNotClear) {
  // Inside the box, but reaching into the outer layer of cells (x < 1), without touching the
  // boundary itself: part 2 cannot take it (the removal reaches the boundary).
  const Clearance c = clearance(box(), block({0.6, 1.4, 1.2}, {2.8, 2.6, 2.8}));
  EXPECT_TRUE(c.tool_box_inside);
  EXPECT_FALSE(c.clear);
  EXPECT_FALSE(c.offset_clear);
  EXPECT_GT(c.met_by_tool, 0u);
}

TEST(Gate, ToolTouchingTheBoundaryIsNotClear) {
  EXPECT_FALSE(clearance(box(), block({0.0, 1.4, 1.2}, {2.8, 2.6, 2.8})).clear);
}

TEST(Gate, ToolLeavingTheTargetIsNotInside) {
  const Clearance c = clearance(box(), block({2.0, 2.0, 2.0}, {4.6, 2.6, 2.8}));
  EXPECT_FALSE(c.tool_box_inside);
  EXPECT_FALSE(c.clear);
}

TEST(Gate, TheReachOfSPrimeCounts) {
  // The tool is clear of the boundary layer (x < 1) by 0.05, but S' may reach 0.1 beyond it.
  const Clearance c = clearance(box(), block({1.05, 1.4, 1.2}, {2.85, 2.6, 2.8}));
  EXPECT_TRUE(c.tool_box_inside);
  EXPECT_TRUE(c.clear) << c.detail;
  EXPECT_FALSE(c.offset_clear) << c.detail;
  EXPECT_GT(c.met_by_offset, 0u);
  // Coarser tool cells reach further: one tet with sides 1 (at its corner (1.5, 1.5, 1.5)) and
  // sqrt(2); every node has a side 1, so d_m = 1 and S' may reach 0.5 beyond its box.
  MeshArrays tet;
  tet.points = {{1.5, 1.5, 1.5}, {2.5, 1.5, 1.5}, {1.5, 2.5, 1.5}, {1.5, 1.5, 2.5}};
  tet.add_cell(CellType::tetrahedron, {0, 1, 2, 3});
  EXPECT_NEAR(clearance(box(), tet).offset_reach, 0.5, 1e-12);
  EXPECT_TRUE(clearance(box(), tet).clear);
  EXPECT_FALSE(clearance(box(), tet).offset_clear);  // 1.5 - 0.5 = 1: the closed boxes meet
  for (auto& p : tet.points)
    for (double& x : p) x = 2 + 0.9 * (x - 2);  // sides 0.9: from 1.55 - 0.45 = 1.1 to 2.45 + 0.45
  EXPECT_TRUE(clearance(box(), tet).offset_clear);
}

TEST(Gate, BoxesAreClosed) {
  // A tool whose box ends exactly on x = 1 meets the boundary layer's boxes; so does S' when
  // the grown box does.
  EXPECT_FALSE(clearance(box(), block({1.0, 1.4, 1.2}, {2.4, 2.6, 2.8})).clear);
  EXPECT_FALSE(clearance(box(), block({1.1, 1.4, 1.2}, {2.5, 2.6, 2.8})).offset_clear);
  EXPECT_TRUE(clearance(box(), block({1.1000001, 1.4, 1.2}, {2.5000001, 2.6, 2.8})).offset_clear);
}

}  // namespace
}  // namespace nhmd::corpus
