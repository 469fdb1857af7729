// The queries beyond node->cells (issue 21: edge->cells, edge->(cell, local edge), face->cells
// across, node->nodes, and the whole-mesh passes) against the brute-force answers of
// naive_topology.hpp on structured hex, tet, prism and hybrid (pyramid, tet, prism, hex)
// boxes, ordered and shuffled, and on small meshes with non-manifold edges and faces.
// Each case is checked query by query, so a failure names the case, the query and the entity.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "generators/box.hpp"
#include "generators/random_hybrid.hpp"
#include "mesh/nhmd.hpp"
#include "naive_topology.hpp"

namespace nhmd {
namespace {

using testing::NaiveTopology;

void expect_queries_match(const MeshArrays& input, const std::string& name) {
  SCOPED_TRACE(name);
  const Nhmd m(input);
  const NaiveTopology naive(input);
  ASSERT_EQ(m.topology_integers(), 2 * m.nnz() + m.num_nodes() + 7);
  std::vector<EdgeId> occ;
  std::vector<CellId> cells;
  std::vector<NodeId> nodes;
  std::vector<FaceId> across;
  for (index_t v = 0; v < m.num_nodes(); ++v) {
    m.nodes_around_node(NodeId(v), nodes);
    ASSERT_EQ(nodes, naive.nodes_around_node(NodeId(v))) << "node->nodes of node " << v;
  }
  int mismatches = 0;
  for (index_t c = 0; c < m.num_cells() && mismatches < 5; ++c) {
    const CellId id(c);
    const auto& d = descriptor(m.type(id));
    for (int e = 0; e < d.num_edges; ++e) {
      const EdgeId eid{id, static_cast<std::uint8_t>(e)};
      const auto [a, b] = m.edge_nodes(eid);
      const auto& expected = naive.edges.at(naive.edge_key(eid));
      m.edge_occurrences(a, b, occ);
      EXPECT_EQ(occ, expected) << "edge occurrences of cell " << c << " edge " << e;
      m.edge_occurrences(b, a, occ);
      EXPECT_EQ(occ, expected) << "edge occurrences (reversed) of cell " << c << " edge " << e;
      m.cells_around_edge(a, b, cells);
      EXPECT_EQ(cells, naive.cells_around_edge(eid)) << "edge->cells of cell " << c << " edge " << e;
      EXPECT_EQ(m.is_canonical(eid), expected.front() == eid);
      mismatches += occ != expected;
    }
    if (d.dimension < 2) continue;
    for (int f = 0; f < d.num_faces; ++f) {
      const FaceId fid{id, static_cast<std::uint8_t>(f)};
      m.faces_across(fid, across);
      EXPECT_EQ(across, naive.faces_across(fid)) << "faces across cell " << c << " face " << f;
      mismatches += across != naive.faces_across(fid);
    }
  }
  EXPECT_EQ(m.boundary_faces(), naive.boundary_faces());
  EXPECT_EQ(m.unique_edges(), naive.unique_edges());
  EXPECT_EQ(m.unique_faces(), naive.unique_faces());
  EXPECT_EQ(m.boundary_edges(), naive.boundary_edges());
  EXPECT_EQ(m.non_manifold_edges(), naive.non_manifold_edges());
  EXPECT_EQ(m.non_manifold_faces(), naive.non_manifold_faces());
  EXPECT_EQ(m.non_manifold_nodes(), naive.non_manifold_nodes());
}

void expect_ordered_and_shuffled(const MeshArrays& input, const std::string& name) {
  expect_queries_match(input, name + "/ordered");
  expect_queries_match(gen::shuffle_mesh(input, 0x21, false), name + "/cells shuffled");
  expect_queries_match(gen::shuffle_mesh(input, 0x2121, true), name + "/cells and nodes shuffled");
}

TEST(NhmdQueries, HexBox) {
  expect_ordered_and_shuffled(gen::hex_box({.cells = {4, 3, 2}}), "hex_box 4x3x2");
}

TEST(NhmdQueries, TetBoxes) {
  expect_ordered_and_shuffled(gen::tet_box({.cells = {3, 3, 2}}, 5), "tet_box 5-split");
  expect_ordered_and_shuffled(gen::tet_box({.cells = {3, 2, 2}}, 6), "tet_box 6-split");
}

TEST(NhmdQueries, PrismBox) {
  expect_ordered_and_shuffled(gen::prism_box({.cells = {3, 3, 2}}), "prism_box");
}

TEST(NhmdQueries, HybridBoxWithPyramids) {
  const MeshArrays h = gen::hybrid_box({.cells = {6, 3, 3}, .seed = 7});
  const auto count = h.count_by_type();
  ASSERT_GT(count[static_cast<int>(CellType::pyramid)], 0u);
  ASSERT_GT(count[static_cast<int>(CellType::tetrahedron)], 0u);
  ASSERT_GT(count[static_cast<int>(CellType::prism)], 0u);
  ASSERT_GT(count[static_cast<int>(CellType::hexahedron)], 0u);
  expect_ordered_and_shuffled(h, "hybrid_box");
}

// A volume mesh with its boundary quads and some lines (what a Gmsh file carries), so that
// every query also meets cells of other dimensions around the same nodes.
TEST(NhmdQueries, MixedDimensions) {
  MeshArrays m = gen::hex_box({.cells = {2, 2, 1}});
  const Nhmd volume(m);
  for (FaceId f : volume.boundary_faces()) {
    const LocalNodes fn = volume.face_nodes(f);
    m.add_cell(CellType::quadrilateral, {fn.nodes[0].value, fn.nodes[1].value, fn.nodes[2].value, fn.nodes[3].value});
  }
  m.add_cell(CellType::line, {0, 1});
  m.add_cell(CellType::line, {1, 2});
  m.add_cell(CellType::triangle, {0, 1, 3});
  expect_ordered_and_shuffled(m, "hex box with boundary quads, lines and a triangle");
}

MeshArrays points(std::size_t n) {
  MeshArrays m;
  for (std::size_t i = 0; i < n; ++i) m.points.push_back({static_cast<double>(i), static_cast<double>(i % 3), 0});
  return m;
}

// Non-manifold entities: three tets and a pyramid on one triangle (a face of three volumes
// and more), three quads and a triangle on one edge, a duplicated hex (each of its faces held
// twice, every edge shared by both copies), and a degenerate prism that repeats a node.
TEST(NhmdQueries, NonManifoldEdgesAndFaces) {
  MeshArrays m = points(24);
  m.add_cell(CellType::tetrahedron, {0, 1, 2, 3});
  m.add_cell(CellType::tetrahedron, {0, 2, 1, 4});
  m.add_cell(CellType::tetrahedron, {0, 1, 2, 5});
  m.add_cell(CellType::pyramid, {1, 6, 7, 2, 0});
  m.add_cell(CellType::quadrilateral, {8, 9, 10, 11});
  m.add_cell(CellType::quadrilateral, {9, 8, 12, 13});
  m.add_cell(CellType::quadrilateral, {8, 9, 14, 15});
  m.add_cell(CellType::triangle, {8, 9, 16});
  for (int copy = 0; copy < 2; ++copy) m.add_cell(CellType::hexahedron, {16, 17, 18, 19, 20, 21, 22, 23});
  m.add_cell(CellType::prism, {0, 1, 2, 3, 3, 5});
  m.add_cell(CellType::line, {8, 9});
  expect_ordered_and_shuffled(m, "non-manifold");
  const Nhmd nh(m);
  EXPECT_FALSE(nh.non_manifold_faces().empty());
  EXPECT_FALSE(nh.non_manifold_edges().empty());
}

// Random hybrid meshes of all seven types with shared and duplicated faces (the generator of
// the property tests, fixed seeds here so that a failure is reproduced by its name).
TEST(NhmdQueries, RandomHybridSeeds) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed)
    expect_queries_match(gen::random_hybrid(seed, {}), "random_hybrid seed " + std::to_string(seed));
}

}  // namespace
}  // namespace nhmd
