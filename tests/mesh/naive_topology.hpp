// The naive oracle for the NHMD properties: every query recomputed from the input MeshArrays
// with std::map keyed by sorted node tuples, in terms of the NHMD ids the structure should
// assign (cells stably sorted by type). Slow and obvious on purpose; shares no code with
// src/mesh except the descriptor tables.
#pragma once
#include <map>
#include <set>
#include <vector>

#include "mesh/mesh_arrays.hpp"
#include "mesh/nhmd.hpp"

namespace nhmd::testing {

struct NaiveTopology {
  explicit NaiveTopology(const MeshArrays& m);

  std::vector<index_t> to_input;     // expected NHMD id -> input cell
  std::vector<index_t> from_input;   // input cell -> expected NHMD id
  std::vector<CellType> types;       // by NHMD id
  std::vector<std::vector<index_t>> cells;  // nodes by NHMD id
  std::vector<index_t> ci, cj, ck;
  std::array<index_t, 7> num_elements{};
  std::vector<CellId> entry_cell;    // CI entry -> cell
  std::vector<std::vector<CellId>> node_cells;  // node -> distinct cells, ascending

  using EdgeKey = std::pair<index_t, index_t>;  // sorted
  using FaceKey = std::vector<index_t>;         // sorted node multiset
  std::map<EdgeKey, std::vector<EdgeId>> edges;         // all occurrences, ascending
  std::map<FaceKey, std::vector<FaceId>> faces2, faces3;  // faces of 2D / 3D cells

  [[nodiscard]] EdgeKey edge_key(EdgeId e) const;
  [[nodiscard]] FaceKey face_key(FaceId f) const;
  [[nodiscard]] std::vector<NodeId> face_cycle(FaceId f) const;

  [[nodiscard]] std::vector<CellId> cells_around_edge(EdgeId e) const;
  [[nodiscard]] std::vector<FaceId> faces_around_edge(EdgeId e) const;
  [[nodiscard]] std::vector<FaceId> faces_across(FaceId f) const;
  [[nodiscard]] std::vector<FaceId> boundary_faces() const;
  [[nodiscard]] std::vector<EdgeId> unique_edges() const;
  [[nodiscard]] std::vector<FaceId> unique_faces() const;
  [[nodiscard]] std::vector<NodeId> isolated_nodes() const;
  /// Distinct nodes m != n such that {n, m} is an edge of some cell, ascending.
  [[nodiscard]] std::vector<NodeId> nodes_around_node(NodeId n) const;
  [[nodiscard]] std::vector<EdgeId> boundary_edges() const;
  [[nodiscard]] std::vector<EdgeId> non_manifold_edges() const;
  [[nodiscard]] std::vector<FaceId> non_manifold_faces() const;
  [[nodiscard]] std::vector<NodeId> non_manifold_nodes() const;
  /// The 2D occurrences of an edge key (empty if none).
  [[nodiscard]] std::vector<EdgeId> surface_occurrences(const EdgeKey& k) const;
};

}  // namespace nhmd::testing
