// The paper's Figure 2 example, value for value (converted from 1-based to 0-based).
// Quad (6 7 3 5), triangle (7 2 3), line (2 1); node V4 is isolated.
#include <gtest/gtest.h>

#include <vector>

#include "mesh/nhmd.hpp"

namespace nhmd {
namespace {

MeshArrays figure2() {
  MeshArrays m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {9, 9, 0}, {2, 2, 0}, {1, 3, 0}, {1, 1, 0}};
  // Given out of type order on purpose: line, quad, triangle.
  m.add_cell(CellType::line, {1, 0});
  m.add_cell(CellType::quadrilateral, {5, 6, 2, 4});
  m.add_cell(CellType::triangle, {6, 1, 2});
  return m;
}

std::vector<index_t> vec(std::span<const index_t> s) { return {s.begin(), s.end()}; }

TEST(Figure2, ArraysMatchThePaper) {
  const Nhmd m(figure2());
  std::vector<index_t> ne(m.num_elements().begin(), m.num_elements().end());
  EXPECT_EQ(ne, (std::vector<index_t>{0, 0, 0, 0, 1, 1, 1}));
  // Paper (1-based): CI = [6 7 3 5 7 2 3 2 1], CJ = [9 6 8 3 7 4 1 2 5], CK = [1 2 4 6 6 7 8].
  EXPECT_EQ(vec(m.ci()), (std::vector<index_t>{5, 6, 2, 4, 6, 1, 2, 1, 0}));
  EXPECT_EQ(vec(m.cj()), (std::vector<index_t>{8, 5, 7, 2, 6, 3, 0, 1, 4}));
  EXPECT_EQ(vec(m.ck()), (std::vector<index_t>{0, 1, 3, 5, 5, 6, 7}));
  EXPECT_EQ(m.topology_integers(), 2 * 9 + 7 + 7u);
}

TEST(Figure2, IsolatedNodeV4) {
  const Nhmd m(figure2());
  // CK[4] = CK[5] in the paper's 1-based form: V4 (0-based 3) has no cell.
  EXPECT_EQ(m.ck()[3], m.ck()[4]);
  ASSERT_EQ(m.isolated_nodes().size(), 1u);
  EXPECT_EQ(m.isolated_nodes()[0], NodeId(3));
}

TEST(Figure2, NodeV3AppearsTwice) {
  const Nhmd m(figure2());
  const NodeId v3(2);
  EXPECT_EQ(m.valence(v3), 2u);
  // CJ[CK[3]] = 3 and CJ[CK[3]+1] = 7 (1-based): entries 2 and 6, in the quad and the triangle.
  EXPECT_EQ(m.cj()[m.ck()[2]], 2u);
  EXPECT_EQ(m.cj()[m.ck()[2] + 1], 6u);
  EXPECT_EQ(m.cell_of_entry(2), CellId(0));
  EXPECT_EQ(m.cell_of_entry(6), CellId(1));
  EXPECT_EQ(m.type(CellId(0)), CellType::quadrilateral);
  EXPECT_EQ(m.type(CellId(1)), CellType::triangle);
  EXPECT_EQ(m.type(CellId(2)), CellType::line);
}

TEST(Figure2, EdgeE6IsTheSecondEdgeOfTheTriangle) {
  const Nhmd m(figure2());
  const EdgeId e6{CellId(1), 1};  // the triangle is the first (and only) one: NHMD cell 1
  auto [a, b] = m.edge_nodes(e6);
  EXPECT_EQ(a, NodeId(1));  // V2
  EXPECT_EQ(b, NodeId(2));  // V3
}

TEST(Figure2, InputOrderIsKept) {
  const Nhmd m(figure2());
  // Input order was line, quad, triangle; NHMD order is quad, triangle, line.
  EXPECT_EQ(m.input_cell(CellId(0)), 1u);
  EXPECT_EQ(m.input_cell(CellId(1)), 2u);
  EXPECT_EQ(m.input_cell(CellId(2)), 0u);
  for (index_t c = 0; c < 3; ++c) EXPECT_EQ(m.input_cell(m.from_input(c)), c);
}

TEST(Figure2, SharedEdgeOfQuadAndTriangle) {
  const Nhmd m(figure2());
  // Quad (5 6 2 4) and triangle (6 1 2) share the edge {6, 2} (paper's e2/e7, V7-V3).
  std::vector<EdgeId> occ;
  m.edge_occurrences(NodeId(6), NodeId(2), occ);
  ASSERT_EQ(occ.size(), 2u);
  EXPECT_EQ(occ[0].cell, CellId(0));
  EXPECT_EQ(occ[1].cell, CellId(1));
  EXPECT_TRUE(m.is_canonical(occ[0]));
  EXPECT_FALSE(m.is_canonical(occ[1]));
  // The paper counts eight edges per parent (4 + 3 + 1); e2 and e7 are one edge: 7 distinct.
  EXPECT_EQ(m.unique_edges().size(), 7u);
  EXPECT_EQ(m.boundary_edges().size(), 5u);
}

}  // namespace
}  // namespace nhmd
