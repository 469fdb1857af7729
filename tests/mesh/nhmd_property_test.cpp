// RapidCheck properties of the NHMD structure over random hybrid meshes of all seven types
// (generators/arbitrary.hpp): the paper's arrays and every query against the naive map-based
// oracle of naive_topology.hpp. RapidCheck prints the seed and the shrunk mesh on failure.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>

#include "generators/arbitrary.hpp"
#include "generators/box.hpp"
#include "generators/random_hybrid.hpp"
#include "mesh/nhmd.hpp"
#include "naive_topology.hpp"

namespace nhmd {
namespace {

using testing::NaiveTopology;

template <class T>
std::vector<T> vec(std::span<const T> s) { return {s.begin(), s.end()}; }

// The paper's arrays: CI by type (stable), CJ a stable permutation sorted by node, CK its
// offsets, Algorithm 1 inverting the layout, the map back to input order.
void check_arrays(const MeshArrays& input, const Nhmd& m, const NaiveTopology& naive) {
  RC_ASSERT(m.num_nodes() == input.num_points());
  RC_ASSERT(m.num_cells() == input.num_cells());
  RC_ASSERT(m.nnz() == input.connectivity.size());
  RC_ASSERT(vec(std::span<const index_t>(m.num_elements())) ==
            std::vector<index_t>(naive.num_elements.begin(), naive.num_elements.end()));
  RC_ASSERT(vec(m.ci()) == naive.ci);
  RC_ASSERT(vec(m.cj()) == naive.cj);
  RC_ASSERT(vec(m.ck()) == naive.ck);
  RC_ASSERT(m.topology_integers() == 2 * m.nnz() + m.num_nodes() + 7);
  // CJ is a permutation of [0, nnz), sorted by node, ascending within a node.
  std::vector<index_t> sorted = vec(m.cj());
  std::sort(sorted.begin(), sorted.end());
  for (index_t k = 0; k < sorted.size(); ++k) RC_ASSERT(sorted[k] == k);
  for (std::size_t i = 1; i < m.cj().size(); ++i) {
    const index_t a = m.cj()[i - 1], b = m.cj()[i];
    RC_ASSERT((m.ci()[a] < m.ci()[b] || (m.ci()[a] == m.ci()[b] && a < b)));
  }
  for (index_t v = 0; v < m.num_nodes(); ++v)
    for (index_t k = m.cells_begin(NodeId(v)); k < m.cells_end(NodeId(v)); ++k) RC_ASSERT(m.ci()[m.cj()[k]] == v);
  for (index_t k = 0; k < m.nnz(); ++k) RC_ASSERT(m.cell_of_entry(k) == naive.entry_cell[k]);
  for (index_t c = 0; c < m.num_cells(); ++c) {
    const CellId id(c);
    RC_ASSERT(m.input_cell(id) == naive.to_input[c]);
    RC_ASSERT(m.from_input(m.input_cell(id)) == id);
    RC_ASSERT(m.type(id) == input.cell_types[m.input_cell(id)]);
    const auto in = input.cell(m.input_cell(id));
    RC_ASSERT(vec(m.nodes(id)) == std::vector<index_t>(in.begin(), in.end()));
    for (int i = 0; i < num_nodes(m.type(id)); ++i) RC_ASSERT(m.node(id, i).value == in[i]);
    // Algorithm 1 on the cell's own entries.
    for (index_t k = m.first_entry(id); k < m.first_entry(id) + num_nodes(m.type(id)); ++k)
      RC_ASSERT(m.cell_of_entry(k) == id);
  }
  for (index_t v = 0; v < m.num_nodes(); ++v) RC_ASSERT(m.point(NodeId(v)) == input.points[v]);
}

void check_queries(const Nhmd& m, const NaiveTopology& naive) {
  for (index_t v = 0; v < m.num_nodes(); ++v) {
    RC_ASSERT(m.cells_around_node(NodeId(v)) == naive.node_cells[v]);
    RC_ASSERT(m.is_isolated(NodeId(v)) == naive.node_cells[v].empty());
    RC_ASSERT(m.nodes_around_node(NodeId(v)) == naive.nodes_around_node(NodeId(v)));
  }
  std::vector<EdgeId> occ;
  std::vector<FaceId> across;
  for (index_t c = 0; c < m.num_cells(); ++c) {
    const CellId id(c);
    const auto& d = descriptor(m.type(id));
    for (int e = 0; e < d.num_edges; ++e) {
      const EdgeId eid{id, static_cast<std::uint8_t>(e)};
      const auto [a, b] = m.edge_nodes(eid);
      RC_ASSERT(NaiveTopology::EdgeKey(std::minmax(a.value, b.value)) == naive.edge_key(eid));
      RC_ASSERT(a.value == naive.cells[c][d.edges[e][0]]);
      m.edge_occurrences(a, b, occ);
      RC_ASSERT(occ == naive.edges.at(naive.edge_key(eid)));
      m.edge_occurrences(b, a, occ);
      RC_ASSERT(occ == naive.edges.at(naive.edge_key(eid)));
      const int le = m.local_edge(id, a, b);
      RC_ASSERT(le >= 0 && le <= e);
      RC_ASSERT(naive.edge_key({id, static_cast<std::uint8_t>(le)}) == naive.edge_key(eid));
      RC_ASSERT(m.cells_around_edge(eid) == naive.cells_around_edge(eid));
      std::vector<CellId> around;
      m.cells_around_edge(b, a, around);
      RC_ASSERT(around == naive.cells_around_edge(eid));
      RC_ASSERT(m.faces_around_edge(eid) == naive.faces_around_edge(eid));
      RC_ASSERT(m.is_canonical(eid) == (naive.edges.at(naive.edge_key(eid)).front() == eid));
    }
    if (d.dimension < 2) continue;
    for (int f = 0; f < d.num_faces; ++f) {
      const FaceId fid{id, static_cast<std::uint8_t>(f)};
      const auto fn = m.face_nodes(fid);
      RC_ASSERT(vec(fn.view()) == naive.face_cycle(fid));
      m.faces_across(fid, across);
      RC_ASSERT(across == naive.faces_across(fid));
      RC_ASSERT(m.faces_across(fid) == across);
    }
  }
  RC_ASSERT(m.isolated_nodes() == naive.isolated_nodes());
  RC_ASSERT(m.boundary_faces() == naive.boundary_faces());
  RC_ASSERT(m.unique_edges() == naive.unique_edges());
  RC_ASSERT(m.unique_faces() == naive.unique_faces());
  for (FaceId f : m.unique_faces()) RC_ASSERT(m.is_canonical(f));
  RC_ASSERT(m.boundary_edges() == naive.boundary_edges());
  RC_ASSERT(m.non_manifold_edges() == naive.non_manifold_edges());
  RC_ASSERT(m.non_manifold_faces() == naive.non_manifold_faces());
  RC_ASSERT(m.non_manifold_nodes() == naive.non_manifold_nodes());
}

void check_all(const MeshArrays& input) {
  const Nhmd m(input);
  const NaiveTopology naive(input);
  check_arrays(input, m, naive);
  check_queries(m, naive);
}

RC_GTEST_PROP(NhmdProperty, RandomHybridMeshesMatchTheNaiveOracle, ()) {
  const MeshArrays input = *gen::arbitrary_hybrid({.nodes = 40, .isolated = 3, .cells = 40});
  RC_CLASSIFY(input.num_cells() > 20, "more than 20 cells");
  check_all(input);
}

RC_GTEST_PROP(NhmdProperty, DenseSharingMatchesTheNaiveOracle, ()) {
  // A small pool and many glued cells: non-manifold edges, faces and nodes are common.
  const MeshArrays input =
      *gen::arbitrary_hybrid({.nodes = 12, .isolated = 1, .cells = 30, .on_face = 0.8, .duplicate = 0.2});
  const Nhmd m(input);
  RC_CLASSIFY(!m.non_manifold_faces().empty(), "non-manifold face");
  RC_CLASSIFY(!m.non_manifold_edges().empty(), "non-manifold edge");
  check_all(input);
}

RC_GTEST_PROP(NhmdProperty, DegenerateCellsMatchTheNaiveOracle, ()) {
  const MeshArrays input = *gen::arbitrary_hybrid({.nodes = 16, .isolated = 2, .cells = 24, .degenerate = true});
  check_all(input);
}

RC_GTEST_PROP(NhmdProperty, SurfaceOnlyMeshesMatchTheNaiveOracle, ()) {
  const MeshArrays input = *gen::arbitrary_hybrid(
      {.nodes = 30, .isolated = 2, .cells = 40, .on_face = 0.9, .types = {false, false, false, false, true, true, true}});
  check_all(input);
}

RC_GTEST_PROP(NhmdProperty, ShuffledHexBoxes, ()) {
  const int nx = *rc::gen::inRange(1, 5), ny = *rc::gen::inRange(1, 4), nz = *rc::gen::inRange(1, 4);
  const auto seed = *rc::gen::arbitrary<std::uint64_t>();
  const bool renumber = *rc::gen::arbitrary<bool>();
  const MeshArrays input = gen::shuffle_mesh(gen::hex_box({.cells = {nx, ny, nz}}), seed, renumber);
  check_all(input);
  const Nhmd m(input);
  const std::size_t cells = static_cast<std::size_t>(nx) * ny * nz;
  const std::size_t outer = 2u * (nx * ny + ny * nz + nz * nx);
  RC_ASSERT(m.boundary_faces().size() == outer);
  RC_ASSERT(m.unique_faces().size() == (6 * cells + outer) / 2);
  RC_ASSERT(m.unique_edges().size() ==
            static_cast<std::size_t>(nx * (ny + 1) * (nz + 1) + (nx + 1) * ny * (nz + 1) + (nx + 1) * (ny + 1) * nz));
  RC_ASSERT(m.non_manifold_faces().empty());
  RC_ASSERT(m.non_manifold_nodes().empty());
  RC_ASSERT(m.isolated_nodes().empty());
}

TEST(NhmdProperty, GeneratorIsDeterministic) {
  const gen::RandomHybridSpec spec{};
  const MeshArrays a = gen::random_hybrid(42, spec), b = gen::random_hybrid(42, spec);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.connectivity, b.connectivity);
  EXPECT_EQ(a.cell_types, b.cell_types);
  const MeshArrays c = gen::random_hybrid(43, spec);
  EXPECT_NE(a.connectivity, c.connectivity);
}

TEST(NhmdProperty, GeneratorCoversEveryTypeAndIsolatedNodes) {
  // Over a few seeds the generator makes every type, shared faces and isolated nodes.
  std::array<std::size_t, 7> seen{};
  std::size_t isolated = 0, shared = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const MeshArrays a = gen::random_hybrid(seed, {});
    for (std::size_t i = 0; i < 7; ++i) seen[i] += a.count_by_type()[i];
    const Nhmd m(a);
    isolated += m.isolated_nodes().size();
    for (FaceId f : m.unique_faces()) shared += !m.faces_across(f).empty();
  }
  for (std::size_t i = 0; i < 7; ++i) EXPECT_GT(seen[i], 0u) << name(all_cell_types[i]);
  EXPECT_GE(isolated, 20u * 2);
  EXPECT_GT(shared, 20u);
}

}  // namespace
}  // namespace nhmd
