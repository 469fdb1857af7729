// Minimal cases the NHMD properties found (shrunk by RapidCheck), kept as unit tests with the
// values worked out by hand. Named after what they broke.
#include <gtest/gtest.h>

#include <vector>

#include "mesh/nhmd.hpp"

namespace nhmd {
namespace {

MeshArrays points(std::size_t n) {
  MeshArrays m;
  for (std::size_t i = 0; i < n; ++i) m.points.push_back({static_cast<double>(i), 0, 0});
  return m;
}

// Two copies of a tet and a prism whose top triangle is a face of the tet: the face {2,4,5}
// is held by three volumes, so its nodes are non-manifold (they were not reported).
TEST(NhmdRegression, NodesOfAFaceSharedByThreeVolumesAreNonManifold) {
  MeshArrays a = points(7);
  a.add_cell(CellType::tetrahedron, {5, 4, 6, 2});
  a.add_cell(CellType::tetrahedron, {5, 4, 6, 2});
  a.add_cell(CellType::prism, {0, 1, 3, 4, 2, 5});
  const Nhmd m(a);
  ASSERT_EQ(m.non_manifold_faces().size(), 1u);
  const FaceId f = m.non_manifold_faces()[0];
  // NHMD order puts the prism first (cell 0); its top triangle (local face 1) is (4 2 5).
  EXPECT_EQ(f, (FaceId{CellId(0), 1}));
  EXPECT_EQ(m.faces_across(f).size(), 2u);
  EXPECT_EQ(m.non_manifold_nodes(), (std::vector<NodeId>{NodeId(2), NodeId(4), NodeId(5)}));
}

// A tet that repeats node 1 three times holds the edge {1,1} three times (local edges 1, 4
// and 5) and {0,1} three times; only the first of each was found.
TEST(NhmdRegression, DegenerateCellHoldsAnEdgeSeveralTimes) {
  MeshArrays a = points(2);
  a.add_cell(CellType::tetrahedron, {0, 1, 1, 1});
  const Nhmd m(a);
  std::vector<EdgeId> occ;
  m.edge_occurrences(NodeId(1), NodeId(1), occ);
  const CellId c(0);
  EXPECT_EQ(occ, (std::vector<EdgeId>{{c, 1}, {c, 4}, {c, 5}}));
  m.edge_occurrences(NodeId(0), NodeId(1), occ);
  EXPECT_EQ(occ, (std::vector<EdgeId>{{c, 0}, {c, 2}, {c, 3}}));
  EXPECT_EQ(m.cells_around_edge({c, 0}), std::vector<CellId>{c});
  // Every face of the tet has {0,1} or {1,1} as a side; each face is listed once.
  EXPECT_EQ(m.faces_around_edge({c, 0}).size(), 3u);
  EXPECT_EQ(m.faces_around_edge({c, 1}).size(), 4u);
  EXPECT_EQ(m.unique_edges().size(), 2u);
}

}  // namespace
}  // namespace nhmd
