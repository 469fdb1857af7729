// NHMD: the paper's compact non-manifold hybrid mesh data structure (section 2).
//
//   Num_Elements[7]  cells per type, in the paper's type order (cell_type.hpp)
//   CI[nnz]          all cells' nodes, cells sorted by type (stable), i.e. the rows of C
//   CJ[nnz]          positions in CI sorted by node (stable): the rows of C^T
//   CK[N]            first CJ position of each node (the end of node N-1 is nnz)
//   x, y, z[N]       coordinates
// Topology storage is exactly 2*nnz + N + 7 integers. Cell ids here are NHMD ids (sorted by
// type); input_cell() maps back to the order the cells were given in, for output (no map is
// stored when the input is already sorted by type: the map is then the identity).
// Edges and faces are not stored: EdgeId/FaceId = (parent cell, local index).
// Every query below runs in time independent of the mesh size (it depends on node valence).
#pragma once
#include <algorithm>
#include <array>
#include <cstddef>
#include <iterator>
#include <span>
#include <vector>

#include "mesh/big_array.hpp"
#include "mesh/cell_type.hpp"
#include "mesh/divide.hpp"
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
  /// Large meshes are built on two threads (the result does not depend on it: both counting
  /// sorts are stable by construction, see nhmd_build.cpp).
  explicit Nhmd(const MeshArrays& mesh);
  /// How many Nhmd(const MeshArrays&) builds this process has started (all threads): lets a
  /// caller count the builds a computation makes (insert_mesh reports its own).
  [[nodiscard]] static std::size_t builds();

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
  /// / nodes_per_type[t], the division done exactly as a multiply and a shift (divide.hpp) in
  /// the 32-bit build.
  [[nodiscard]] CellId cell_in_block(index_t k, int t) const {
    const index_t r = k - entry_begin_[t];
#if defined(NHMD_INDEX64)
    return CellId(cell_begin_[t] + r / nodes_per_type_[t]);
#else
    return CellId(cell_begin_[t] + divider_[t](r));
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
  [[nodiscard]] index_t input_cell(CellId c) const {
    return identity_order_ ? c.value : to_input_[c.value];
  }
  [[nodiscard]] CellId from_input(index_t input_cell) const {
    return CellId(identity_order_ ? input_cell : from_input_[input_cell]);
  }
  /// True if the input cells were already sorted by type (NHMD ids = input positions).
  [[nodiscard]] bool input_order_is_identity() const { return identity_order_; }
  [[nodiscard]] std::array<double, 3> point(NodeId n) const { return {x_[n.value], y_[n.value], z_[n.value]}; }

  // --- node -> cells --------------------------------------------------------------------------
  /// The cells around node n in ascending id order (CJ is stable), as CJ positions [b, e).
  [[nodiscard]] index_t cells_begin(NodeId n) const { return ck_[n.value]; }
  [[nodiscard]] index_t cells_end(NodeId n) const {
    return n.value + 1 < ck_.size() ? ck_[n.value + 1] : static_cast<index_t>(cj_.size());
  }
  [[nodiscard]] std::size_t valence(NodeId n) const { return cells_end(n) - cells_begin(n); }
  /// Calls f(CellId) for the cell of each of node n's CJ entries, ascending (the same cells as
  /// node_cells(n)). On a mesh of one 2^s-node cell type (hex only: 8) a counted loop of
  /// entry >> s, which the compiler vectorises like VTK's raw-link loop; otherwise Algorithm 1
  /// (cell_of_entry) per entry.
  template <class F>
  [[gnu::always_inline]] inline void for_each_node_cell(NodeId n, F&& f) const {
    // Read before the branch (on every path), so that a loop of queries can keep them in
    // registers (a load on one branch only was reloaded per query).
    const index_t* const ck = ck_.data();
    const index_t* const cj = cj_.data();
    const auto s = static_cast<unsigned>(only_shift_);
    if (n.value < shift_nodes_) [[likely]] {
      // One cell type of 2^s nodes (hex-only: 8), and not the last node (whose end is nnz,
      // not CK[n+1]): one compare decides both, and the run is counted like VTK's
      // GetCells/GetNcells loop, cell = entry >> s.
      const index_t b = ck[n.value];
      const std::size_t count = ck[n.value + 1] - b;
      const index_t* const p = cj + b;
      for (std::size_t j = 0; j < count; ++j) f(CellId(p[j] >> s));
      return;
    }
    // Every other node (other meshes, the last node): Algorithm 1 per entry. Inline and
    // without a call, so that a loop of queries keeps its values in registers around the
    // shift path (the block-run mapping inlined here spilled the query loop's values, and an
    // out-of-line chunk call left one reload per query); mixed meshes pay the per-entry lookup.
    const index_t e = cells_end(n);
    for (index_t k = cells_begin(n); k < e; ++k) f(cell_of_entry(cj[k]));
  }
  /// Lazy range over node n's CJ entries [cells_begin(n), cells_end(n)): each step yields the
  /// cell of one entry by Algorithm 1 (cell_in_block, the block stepping forward), in ascending
  /// order, without an output vector. One cell per occurrence of n, like VTK's raw links: a
  /// degenerate cell that repeats n appears once per repetition (cells_around_node drops them).
  class NodeCells;
  [[nodiscard]] NodeCells node_cells(NodeId n) const;
  /// Cells around node n, ascending, appended to out (cleared first).
  void cells_around_node(NodeId n, std::vector<CellId>& out) const;
  [[nodiscard]] std::vector<CellId> cells_around_node(NodeId n) const;
  /// The distinct nodes joined to n by an edge of some cell (n itself excluded, also where a
  /// degenerate cell has an edge {n, n}), ascending, into out (cleared first). Reads, per cell
  /// of n, only the rows' entries at the positions next to n's (cell_lookup.hpp neighbours).
  void nodes_around_node(NodeId n, std::vector<NodeId>& out) const;
  [[nodiscard]] std::vector<NodeId> nodes_around_node(NodeId n) const;
  [[nodiscard]] bool is_isolated(NodeId n) const { return cells_begin(n) == cells_end(n); }
  [[nodiscard]] std::vector<NodeId> isolated_nodes() const;

  // --- edges --------------------------------------------------------------------------------
  [[nodiscard]] std::array<NodeId, 2> edge_nodes(EdgeId e) const;
  /// Local index of edge {a, b} in cell c, or -1 if it is not one of c's edges.
  [[nodiscard]] int local_edge(CellId c, NodeId a, NodeId b) const;
  /// All (cell, local edge) pairs whose edge is {a, b}, ascending (a degenerate cell that
  /// repeats a node may contribute two). Their cells are the cells around the edge. Intersects
  /// the CJ runs of a and b (both ascend by cell) and reads the local edge from the two nodes'
  /// local positions (CJ entry minus the cell's first entry, cell_lookup.hpp): no cell row is
  /// read. Time O(valence(a) + valence(b)).
  void edge_occurrences(NodeId a, NodeId b, std::vector<EdgeId>& out) const;
  /// The distinct cells that have {a, b} as an edge, ascending, into out (cleared first).
  void cells_around_edge(NodeId a, NodeId b, std::vector<CellId>& out) const;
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
  /// surface cells (duplicates). Intersects the CJ runs of f's nodes and finds the local face
  /// from their local positions (cell_lookup.hpp); only f's own row is read.
  void faces_across(FaceId f, std::vector<FaceId>& out) const;
  [[nodiscard]] std::vector<FaceId> faces_across(FaceId f) const;
  /// Faces of 3D cells matched by no other 3D cell.
  [[nodiscard]] std::vector<FaceId> boundary_faces() const;
  [[nodiscard]] bool is_canonical(FaceId f) const;
  /// Each distinct face once: faces of 3D cells and the 2D cells themselves.
  [[nodiscard]] std::vector<FaceId> unique_faces() const;

  // Whole-mesh passes (boundary_faces, unique_edges, unique_faces, boundary_edges and the
  // non-manifold ones) visit each node once and group the entities whose lowest node it is
  // (nhmd_passes.cpp): O(nnz) work plus small per-node sorts. Each uses a transient bitmap of
  // 8 (faces) or 16 (edges) bits per cell while it runs, freed before it returns; nothing is
  // added to the structure.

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
  // Where CI entry k lies: its cell, the cell's type and first CI entry (k - first is the
  // node's local position). Hex-only meshes (only_shift_) need no block lookup.
  struct EntryLocation {
    index_t cell;
    int type;
    index_t first;
  };
  [[nodiscard]] EntryLocation locate(index_t k) const {
    const int t = block_of_entry(k);
    const index_t c = cell_in_block(k, t).value;
    return {c, t, entry_begin_[t] + (c - cell_begin_[t]) * nodes_per_type_[t]};
  }
  template <class F>
  void for_each_edge_occurrence(NodeId a, NodeId b, F&& f) const;
  template <class Locate, class F>
  void edge_occurrences_with(Locate loc, NodeId a, NodeId b, F& f) const;
  template <class Locate>
  bool faces_across_with(Locate loc, FaceId f, int dim, std::vector<FaceId>& out) const;
  void same_faces(FaceId f, int dim, std::vector<FaceId>& out) const;
  void prefetch_rows(index_t b, index_t e) const;
  template <class G>
  void for_each_face_group(unsigned dims, G&& group) const;
  template <class G>
  void for_each_edge_group(unsigned dims, G&& group) const;

  std::array<index_t, 7> num_elements_{};
  big_vector<index_t> ci_, cj_, ck_;
  big_vector<double> x_, y_, z_;
  // Derived block boundaries (not part of the paper's storage count: 30 small integers).
  std::array<index_t, 8> cell_begin_{};
  std::array<index_t, 8> entry_begin_{};
  std::array<index_t, 7> nodes_per_type_{};
  std::array<Divider, 7> divider_{};  // exact division by nodes_per_type (divide.hpp)
  // log2(nodes per cell) of the one non-empty type block if a power of two, else -1: the
  // block then starts at entry 0 and cell 0 (every block before it is empty), so its cells
  // are entry >> shift.
  int only_shift_ = -1;
  // The type of the one non-empty block, or -1 (several or none).
  int only_type_ = -1;
  // only_shift_ >= 0: N - 1 (the nodes for_each_node_cell maps by the shift with CK[n + 1] as
  // the end; the last node ends at nnz), else 0.
  index_t shift_nodes_ = 0;

  // Output-order maps (not topology); empty when the input order is the identity.
  big_vector<index_t> to_input_, from_input_;
  bool identity_order_ = true;
};

class Nhmd::NodeCells {
 public:
  class iterator {
   public:
    using value_type = CellId;
    using difference_type = std::ptrdiff_t;
    using iterator_category = std::forward_iterator_tag;
    iterator() = default;
    [[nodiscard]] CellId operator*() const { return m_->cell_in_block(*p_, t_); }
    iterator& operator++() {
      // Entries ascend, so the type block only steps forward (entry_begin_[7] = nnz stops it).
      if (++p_ != end_ && *p_ >= block_end_) {
        while (*p_ >= block_end_) block_end_ = m_->entry_begin_[++t_ + 1];
      }
      return *this;
    }
    iterator operator++(int) {
      iterator old = *this;
      ++*this;
      return old;
    }
    friend bool operator==(const iterator& a, const iterator& b) { return a.p_ == b.p_; }

   private:
    friend class NodeCells;
    iterator(const Nhmd* m, const index_t* p, const index_t* end) : m_(m), p_(p), end_(end) {
      if (p_ != end_) {
        t_ = m_->block_of_entry(*p_);
        block_end_ = m_->entry_begin_[t_ + 1];
      }
    }
    const Nhmd* m_ = nullptr;
    const index_t* p_ = nullptr;
    const index_t* end_ = nullptr;
    int t_ = 0;
    index_t block_end_ = 0;
  };
  [[nodiscard]] iterator begin() const { return {m_, b_, e_}; }
  [[nodiscard]] iterator end() const { return {m_, e_, e_}; }
  [[nodiscard]] std::size_t size() const { return static_cast<std::size_t>(e_ - b_); }
  [[nodiscard]] bool empty() const { return b_ == e_; }

 private:
  friend class Nhmd;
  NodeCells(const Nhmd* m, const index_t* b, const index_t* e) : m_(m), b_(b), e_(e) {}
  const Nhmd* m_;
  const index_t* b_;
  const index_t* e_;
};

inline Nhmd::NodeCells Nhmd::node_cells(NodeId n) const {
  return {this, cj_.data() + cells_begin(n), cj_.data() + cells_end(n)};
}

}  // namespace nhmd
