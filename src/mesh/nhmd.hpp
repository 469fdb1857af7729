// NHMD: the paper's compact non-manifold hybrid mesh data structure (section 2).
//
//   Num_Elements[7]  cells per type, in the paper's type order (cell_type.hpp)
//   CI[nnz]          all cells' nodes, cells sorted by type (stable), i.e. the rows of C
//   CJ[nnz]          positions in CI sorted by node (stable): the rows of C^T
//   CK[N]            first CJ position of each node (the end of node N-1 is nnz)
//   x, y, z[N]       coordinates
// Topology storage is exactly 2*nnz + N + 7 integers. Cell ids here are NHMD ids (sorted by
// type); input_cell() maps back to the order the cells were given in, for output.
// Edges and faces are not stored: EdgeId/FaceId = (parent cell, local index).
// Every query below runs in time independent of the mesh size (it depends on node valence).
#pragma once
#include <array>
#include <span>
#include <vector>

#include "mesh/cell_type.hpp"
#include "mesh/index.hpp"
#include "mesh/mesh_arrays.hpp"

namespace nhmd {

/// Up to 4 node ids of a face or 2 of an edge, as stored in the parent cell's order.
struct LocalNodes {
  std::uint8_t size = 0;
  std::array<NodeId, 4> nodes{};
  [[nodiscard]] std::span<const NodeId> view() const { return {nodes.data(), size}; }
};

class Nhmd {
 public:
  Nhmd() = default;
  /// Builds the structure from cells in any order. Throws InputError on inconsistent arrays.
  explicit Nhmd(const MeshArrays& mesh);

  // --- the paper's arrays -------------------------------------------------------------------
  [[nodiscard]] std::span<const index_t, 7> num_elements() const { return num_elements_; }
  [[nodiscard]] std::span<const index_t> ci() const { return ci_; }
  [[nodiscard]] std::span<const index_t> cj() const { return cj_; }
  [[nodiscard]] std::span<const index_t> ck() const { return ck_; }
  [[nodiscard]] std::span<const double> x() const { return x_; }
  [[nodiscard]] std::span<const double> y() const { return y_; }
  [[nodiscard]] std::span<const double> z() const { return z_; }
  /// Integers of topology storage: 2*nnz + N + 7 (the paper's formula, measured on the arrays).
  [[nodiscard]] std::size_t topology_integers() const { return ci_.size() + cj_.size() + ck_.size() + 7; }
  [[nodiscard]] std::size_t topology_bytes() const { return topology_integers() * sizeof(index_t); }

  [[nodiscard]] std::size_t num_nodes() const { return x_.size(); }
  [[nodiscard]] std::size_t num_cells() const { return cell_begin_[7]; }
  [[nodiscard]] std::size_t nnz() const { return ci_.size(); }

  // --- cells ------------------------------------------------------------------------------
  /// Algorithm 1: the cell that owns CI entry k (0 <= k < nnz), by a branch-free lookup over
  /// the block boundaries instead of the paper's while loop.
  [[nodiscard]] CellId cell_of_entry(index_t k) const {
    int t = 0;
    for (int b = 1; b < 7; ++b) t += static_cast<int>(k >= entry_begin_[b]);
    return cell_in_block(k, t);
  }
  /// The cell of CI entry k, known to lie in type block t: cell_begin[t] + (k - entry_begin[t])
  /// / nodes_per_type[t], the division done as a multiply by a 64-bit reciprocal (exact for
  /// every 32-bit quotient: the error n/2^64 stays below 1/d) in the 32-bit build.
  [[nodiscard]] CellId cell_in_block(index_t k, int t) const {
    const index_t r = k - entry_begin_[t];
#if defined(NHMD_INDEX64)
    return CellId(cell_begin_[t] + r / nodes_per_type_[t]);
#else
    const auto q = static_cast<index_t>((static_cast<unsigned __int128>(r) * reciprocal_[t]) >> 64);
    return CellId(cell_begin_[t] + q);
#endif
  }
  /// Type block of CI entry k (the first half of Algorithm 1).
  [[nodiscard]] int block_of_entry(index_t k) const {
    int t = 0;
    for (int b = 1; b < 7; ++b) t += static_cast<int>(k >= entry_begin_[b]);
    return t;
  }
  [[nodiscard]] CellType type(CellId c) const {
    int t = 0;
    for (int b = 1; b < 7; ++b) t += static_cast<int>(c.value >= cell_begin_[b]);
    return static_cast<CellType>(t);
  }
  /// First CI entry of cell c.
  [[nodiscard]] index_t first_entry(CellId c) const {
    const int t = static_cast<int>(type(c));
    return entry_begin_[t] + (c.value - cell_begin_[t]) * nodes_per_type_[t];
  }
  [[nodiscard]] std::span<const index_t> nodes(CellId c) const {
    return {ci_.data() + first_entry(c), static_cast<std::size_t>(nhmd::num_nodes(type(c)))};
  }
  [[nodiscard]] NodeId node(CellId c, int local) const { return NodeId(ci_[first_entry(c) + local]); }
  /// First NHMD cell id of each type (8 entries, the last is num_cells()).
  [[nodiscard]] std::span<const index_t, 8> cell_begin() const { return cell_begin_; }
  /// The position of cell c in the input MeshArrays, and the inverse map.
  [[nodiscard]] index_t input_cell(CellId c) const { return to_input_[c.value]; }
  [[nodiscard]] CellId from_input(index_t input_cell) const { return CellId(from_input_[input_cell]); }
  [[nodiscard]] std::array<double, 3> point(NodeId n) const { return {x_[n.value], y_[n.value], z_[n.value]}; }

  // --- node -> cells --------------------------------------------------------------------------
  /// The cells around node n in ascending id order (CJ is stable), as CJ positions [b, e).
  [[nodiscard]] index_t cells_begin(NodeId n) const { return ck_[n.value]; }
  [[nodiscard]] index_t cells_end(NodeId n) const {
    return n.value + 1 < ck_.size() ? ck_[n.value + 1] : static_cast<index_t>(cj_.size());
  }
  [[nodiscard]] std::size_t valence(NodeId n) const { return cells_end(n) - cells_begin(n); }
  /// Cells around node n, ascending, appended to out (cleared first).
  void cells_around_node(NodeId n, std::vector<CellId>& out) const;
  [[nodiscard]] std::vector<CellId> cells_around_node(NodeId n) const;
  [[nodiscard]] bool is_isolated(NodeId n) const { return cells_begin(n) == cells_end(n); }
  [[nodiscard]] std::vector<NodeId> isolated_nodes() const;

  // --- edges --------------------------------------------------------------------------------
  [[nodiscard]] std::array<NodeId, 2> edge_nodes(EdgeId e) const;
  /// Local index of edge {a, b} in cell c, or -1 if it is not one of c's edges.
  [[nodiscard]] int local_edge(CellId c, NodeId a, NodeId b) const;
  /// All (cell, local edge) pairs whose edge is {a, b}, ascending (a degenerate cell that
  /// repeats a node may contribute two). Their cells are the cells around the edge.
  void edge_occurrences(NodeId a, NodeId b, std::vector<EdgeId>& out) const;
  /// The distinct cells that have e's node pair as an edge, ascending.
  [[nodiscard]] std::vector<CellId> cells_around_edge(EdgeId e) const;
  /// Faces (of 2D and 3D cells) that have e's node pair as a side, each (cell, local face)
  /// once, ascending.
  [[nodiscard]] std::vector<FaceId> faces_around_edge(EdgeId e) const;
  /// True if e is the canonical representative of its edge (lowest cell id, then lowest local).
  [[nodiscard]] bool is_canonical(EdgeId e) const;
  /// Each distinct edge once (its canonical representative).
  [[nodiscard]] std::vector<EdgeId> unique_edges() const;

  // --- faces --------------------------------------------------------------------------------
  /// Nodes of a face, oriented as in the parent cell (outward for a positive 3D cell).
  [[nodiscard]] LocalNodes face_nodes(FaceId f) const;
  /// All (cell, local face) pairs with the same node set as f, f itself excluded, ascending:
  /// the cell(s) across f. Only cells of the same dimension as f's parent are considered, so
  /// a volume face is matched by volume cells (several if non-manifold) and a surface cell by
  /// surface cells (duplicates).
  void faces_across(FaceId f, std::vector<FaceId>& out) const;
  [[nodiscard]] std::vector<FaceId> faces_across(FaceId f) const;
  /// Faces of 3D cells matched by no other 3D cell.
  [[nodiscard]] std::vector<FaceId> boundary_faces() const;
  [[nodiscard]] bool is_canonical(FaceId f) const;
  /// Each distinct face once: faces of 3D cells and the 2D cells themselves.
  [[nodiscard]] std::vector<FaceId> unique_faces() const;

  // --- surface (2D cells) topology ------------------------------------------------------------
  // Counts below are of occurrences, i.e. (2D cell, local edge) or (3D cell, local face)
  // pairs; each result is the first such occurrence (lowest cell id, then local index).
  /// Edges that occur exactly once among the 2D cells (lines and 3D cells are ignored).
  [[nodiscard]] std::vector<EdgeId> boundary_edges() const;
  /// Edges that occur three or more times among the 2D cells.
  [[nodiscard]] std::vector<EdgeId> non_manifold_edges() const;
  /// Faces (node sets) that occur three or more times among the faces of 3D cells.
  [[nodiscard]] std::vector<FaceId> non_manifold_faces() const;
  /// Nodes, ascending, whose cells of the highest dimension D >= 2 around them do not form one
  /// connected fan (joined through the shared edges {n, m} for D = 2, the shared faces that
  /// contain n for D = 3), or that lie on a non-manifold edge (D = 2) or face (D = 3).
  [[nodiscard]] std::vector<NodeId> non_manifold_nodes() const;

 private:
  std::array<index_t, 7> num_elements_{};
  std::vector<index_t> ci_, cj_, ck_;
  std::vector<double> x_, y_, z_;
  // Derived block boundaries (not part of the paper's storage count: 30 small integers).
  std::array<index_t, 8> cell_begin_{};
  std::array<index_t, 8> entry_begin_{};
  std::array<index_t, 7> nodes_per_type_{};
  std::array<std::uint64_t, 7> reciprocal_{};  // floor((2^64-1) / nodes_per_type) + 1
  std::vector<index_t> to_input_, from_input_;  // output-order maps (not topology)
};

}  // namespace nhmd
