#include "mesh/nhmd.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <numeric>
#include <tuple>
#include <utility>

#include "mesh/error.hpp"

namespace nhmd {

namespace {
template <std::size_t N>
std::array<index_t, N> sorted_ids(const LocalNodes& f) {
  std::array<index_t, N> s{};
  for (std::size_t i = 0; i < N; ++i) s[i] = i < f.size ? f.nodes[i].value : invalid_index;
  std::sort(s.begin(), s.end());
  return s;
}
bool same_node_set(const LocalNodes& a, const LocalNodes& b) {
  return a.size == b.size && sorted_ids<4>(a) == sorted_ids<4>(b);
}
}  // namespace

void Nhmd::cells_around_node(NodeId n, std::vector<CellId>& out) const {
  const index_t b = cells_begin(n), e = cells_end(n);
  out.resize(e - b);
  if (b == e) return;
  // A node's CJ entries ascend, so their type blocks never go back: one lookup, then a
  // forward step where a block ends (entry_begin_[7] = nnz stops it). The block's constants
  // live in locals: stores into `out` could otherwise alias them and force reloads.
  int t = block_of_entry(cj_[b]);
  index_t block_end = entry_begin_[t + 1];
  const index_t* cj = cj_.data();
  CellId* o = out.data();
  std::size_t m = 0;
  for (index_t k = b; k < e; ++k) {
    const index_t entry = cj[k];
    while (entry >= block_end) block_end = entry_begin_[++t + 1];
    const CellId c = cell_in_block(entry, t);
    if (m == 0 || o[m - 1] != c) o[m++] = c;  // a degenerate cell may repeat a node
  }
  out.resize(m);
}

std::vector<CellId> Nhmd::cells_around_node(NodeId n) const {
  std::vector<CellId> out;
  cells_around_node(n, out);
  return out;
}

std::vector<NodeId> Nhmd::isolated_nodes() const {
  std::vector<NodeId> out;
  for (index_t i = 0; i < num_nodes(); ++i)
    if (is_isolated(NodeId(i))) out.push_back(NodeId(i));
  return out;
}

std::array<NodeId, 2> Nhmd::edge_nodes(EdgeId e) const {
  const auto& d = descriptor(type(e.cell));
  const index_t b = first_entry(e.cell);
  return {NodeId(ci_[b + d.edges[e.local][0]]), NodeId(ci_[b + d.edges[e.local][1]])};
}

int Nhmd::local_edge(CellId c, NodeId a, NodeId b) const {
  const auto& d = descriptor(type(c));
  const index_t f = first_entry(c);
  for (int i = 0; i < d.num_edges; ++i) {
    const index_t p = ci_[f + d.edges[i][0]], q = ci_[f + d.edges[i][1]];
    if ((p == a.value && q == b.value) || (p == b.value && q == a.value)) return i;
  }
  return -1;
}

void Nhmd::edge_occurrences(NodeId a, NodeId b, std::vector<EdgeId>& out) const {
  out.clear();
  const NodeId pivot = valence(a) <= valence(b) ? a : b;
  CellId last;
  const index_t kb = cells_begin(pivot), ke = cells_end(pivot);
  int t = kb < ke ? block_of_entry(cj_[kb]) : 0;  // ascending entries: the block only steps forward
  for (index_t k = kb; k < ke; ++k) {
    const index_t entry = cj_[k];
    while (entry >= entry_begin_[t + 1]) ++t;
    const CellId c = cell_in_block(entry, t);
    if (c == last) continue;
    last = c;
    // Every local edge on {a, b}: a degenerate cell (repeated node) may hold the edge twice.
    const auto& d = descriptor(static_cast<CellType>(t));
    const index_t f = entry_begin_[t] + (c.value - cell_begin_[t]) * nodes_per_type_[t];
    for (int i = 0; i < d.num_edges; ++i) {
      const index_t p = ci_[f + d.edges[i][0]], q = ci_[f + d.edges[i][1]];
      if ((p == a.value && q == b.value) || (p == b.value && q == a.value))
        out.push_back({c, static_cast<std::uint8_t>(i)});
    }
  }
}

std::vector<CellId> Nhmd::cells_around_edge(EdgeId e) const {
  auto [a, b] = edge_nodes(e);
  std::vector<EdgeId> occ;
  edge_occurrences(a, b, occ);
  std::vector<CellId> out;
  for (auto& o : occ)
    if (out.empty() || out.back() != o.cell) out.push_back(o.cell);
  return out;
}

std::vector<FaceId> Nhmd::faces_around_edge(EdgeId e) const {
  auto [a, b] = edge_nodes(e);
  std::vector<EdgeId> occ;
  edge_occurrences(a, b, occ);
  std::vector<FaceId> out;
  for (auto& o : occ) {
    const auto& d = descriptor(type(o.cell));
    for (int i = 0; i < d.faces_per_edge; ++i) out.push_back({o.cell, d.edge_faces[o.local][i]});
  }
  // A degenerate cell holding the edge twice would list a face twice.
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool Nhmd::is_canonical(EdgeId e) const {
  auto [a, b] = edge_nodes(e);
  std::vector<EdgeId> occ;
  edge_occurrences(a, b, occ);
  return !occ.empty() && occ.front() == e;
}

std::vector<EdgeId> Nhmd::unique_edges() const {
  std::vector<EdgeId> out;
  std::vector<EdgeId> occ;
  for (index_t c = 0; c < num_cells(); ++c) {
    const auto& d = descriptor(type(CellId(c)));
    for (int i = 0; i < d.num_edges; ++i) {
      const EdgeId e{CellId(c), static_cast<std::uint8_t>(i)};
      auto [a, b] = edge_nodes(e);
      edge_occurrences(a, b, occ);
      if (!occ.empty() && occ.front() == e) out.push_back(e);
    }
  }
  return out;
}

LocalNodes Nhmd::face_nodes(FaceId f) const {
  const auto& d = descriptor(type(f.cell));
  const auto& lf = d.faces[f.local];
  const index_t b = first_entry(f.cell);
  LocalNodes out;
  out.size = lf.size;
  for (int i = 0; i < lf.size; ++i) out.nodes[i] = NodeId(ci_[b + lf.nodes[i]]);
  return out;
}

namespace {
// Faces with f's node set among the cells around f's least-valent node; `dim` < 0: any of 2D/3D.
template <class Self>
void same_faces(const Self& m, FaceId f, int dim, std::vector<FaceId>& out) {
  out.clear();
  const LocalNodes fn = m.face_nodes(f);
  NodeId pivot = fn.nodes[0];
  for (int i = 1; i < fn.size; ++i)
    if (m.valence(fn.nodes[i]) < m.valence(pivot)) pivot = fn.nodes[i];
  CellId last;
  for (index_t k = m.cells_begin(pivot), e = m.cells_end(pivot); k < e; ++k) {
    const CellId c = m.cell_of_entry(m.cj()[k]);
    if (c == last) continue;
    last = c;
    const auto& d = descriptor(m.type(c));
    if (dim >= 0 ? d.dimension != dim : d.dimension < 2) continue;
    // Most cells around the pivot miss another node of f: skip them before comparing faces.
    const auto cn = m.nodes(c);
    bool holds_all = true;
    for (int i = 0; i < fn.size && holds_all; ++i)
      holds_all = std::find(cn.begin(), cn.end(), fn.nodes[i].value) != cn.end();
    if (!holds_all) continue;
    for (int lf = 0; lf < d.num_faces; ++lf) {
      const FaceId g{c, static_cast<std::uint8_t>(lf)};
      if (g == f || d.faces[lf].size != fn.size) continue;
      if (same_node_set(fn, m.face_nodes(g))) out.push_back(g);
    }
  }
}
}  // namespace

void Nhmd::faces_across(FaceId f, std::vector<FaceId>& out) const {
  same_faces(*this, f, nhmd::dimension(type(f.cell)), out);
}

std::vector<FaceId> Nhmd::faces_across(FaceId f) const {
  std::vector<FaceId> out;
  faces_across(f, out);
  return out;
}

std::vector<FaceId> Nhmd::boundary_faces() const {
  std::vector<FaceId> out, across;
  for (index_t c = cell_begin_[0]; c < cell_begin_[4]; ++c) {  // the 3D blocks
    const auto& d = descriptor(type(CellId(c)));
    for (int lf = 0; lf < d.num_faces; ++lf) {
      const FaceId f{CellId(c), static_cast<std::uint8_t>(lf)};
      faces_across(f, across);
      if (across.empty()) out.push_back(f);
    }
  }
  return out;
}

bool Nhmd::is_canonical(FaceId f) const {
  std::vector<FaceId> same;
  same_faces(*this, f, -1, same);
  return same.empty() || f < same.front();
}

std::vector<FaceId> Nhmd::unique_faces() const {
  std::vector<FaceId> out, same;
  for (index_t c = 0; c < cell_begin_[6]; ++c) {  // 3D and 2D blocks
    const auto& d = descriptor(type(CellId(c)));
    for (int lf = 0; lf < d.num_faces; ++lf) {
      const FaceId f{CellId(c), static_cast<std::uint8_t>(lf)};
      same_faces(*this, f, -1, same);
      if (same.empty() || f < same.front()) out.push_back(f);
    }
  }
  return out;
}

namespace {
// 2D-cell occurrences of edge e.
void surface_occurrences(const Nhmd& m, EdgeId e, std::vector<EdgeId>& occ) {
  auto [a, b] = m.edge_nodes(e);
  m.edge_occurrences(a, b, occ);
  std::erase_if(occ, [&](EdgeId o) { return nhmd::dimension(m.type(o.cell)) != 2; });
}
template <class Pred>
std::vector<EdgeId> surface_edges_where(const Nhmd& m, Pred keep) {
  std::vector<EdgeId> out, occ;
  for (index_t c = m.cell_begin()[4]; c < m.cell_begin()[6]; ++c) {
    const auto& d = descriptor(m.type(CellId(c)));
    for (int i = 0; i < d.num_edges; ++i) {
      const EdgeId e{CellId(c), static_cast<std::uint8_t>(i)};
      surface_occurrences(m, e, occ);
      if (occ.front() == e && keep(occ.size())) out.push_back(e);
    }
  }
  return out;
}
}  // namespace

std::vector<EdgeId> Nhmd::boundary_edges() const {
  return surface_edges_where(*this, [](std::size_t n) { return n == 1; });
}

std::vector<EdgeId> Nhmd::non_manifold_edges() const {
  return surface_edges_where(*this, [](std::size_t n) { return n >= 3; });
}

std::vector<FaceId> Nhmd::non_manifold_faces() const {
  std::vector<FaceId> out, across;
  for (index_t c = cell_begin_[0]; c < cell_begin_[4]; ++c) {
    const auto& d = descriptor(type(CellId(c)));
    for (int lf = 0; lf < d.num_faces; ++lf) {
      const FaceId f{CellId(c), static_cast<std::uint8_t>(lf)};
      faces_across(f, across);
      if (across.size() >= 2 && f < across.front()) out.push_back(f);
    }
  }
  return out;
}

std::vector<NodeId> Nhmd::non_manifold_nodes() const {
  // Per node, only its own star is looked at: the (dim-1)-entities through n of its top cells
  // (edges {n, m} for surfaces, faces containing n for volumes) are keyed by their sorted node
  // ids; cells whose keys are equal are joined, and a key held three or more times (counted
  // by occurrence, so a degenerate cell can hold one twice) is non-manifold.
  struct Key {
    std::uint8_t size;
    std::array<index_t, 4> ids;
    int cell;  // index in `top`
    bool operator<(const Key& o) const { return std::tie(size, ids) < std::tie(o.size, o.ids); }
    bool same(const Key& o) const { return size == o.size && ids == o.ids; }
  };
  std::vector<NodeId> out;
  std::vector<CellId> around, top;
  std::vector<int> parent;
  std::vector<Key> keys;
  for (index_t v = 0; v < num_nodes(); ++v) {
    const NodeId n(v);
    cells_around_node(n, around);
    int dim = 0;
    for (CellId c : around) dim = std::max(dim, nhmd::dimension(type(c)));
    if (dim < 2) continue;
    top.clear();
    for (CellId c : around)
      if (nhmd::dimension(type(c)) == dim) top.push_back(c);
    keys.clear();
    for (std::size_t i = 0; i < top.size(); ++i) {
      const auto& d = descriptor(type(top[i]));
      if (dim == 2) {
        for (int le = 0; le < d.num_edges; ++le) {
          auto [a, b] = edge_nodes({top[i], static_cast<std::uint8_t>(le)});
          if (a != n && b != n) continue;
          keys.push_back({2, {a == n ? b.value : a.value, invalid_index, invalid_index, invalid_index}, static_cast<int>(i)});
        }
      } else {
        for (int lf = 0; lf < d.num_faces; ++lf) {
          const LocalNodes fn = face_nodes({top[i], static_cast<std::uint8_t>(lf)});
          if (std::find(fn.nodes.begin(), fn.nodes.begin() + fn.size, n) == fn.nodes.begin() + fn.size) continue;
          keys.push_back({fn.size, sorted_ids<4>(fn), static_cast<int>(i)});
        }
      }
    }
    std::sort(keys.begin(), keys.end());
    parent.resize(top.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int i) {
      while (parent[i] != i) i = parent[i] = parent[parent[i]];
      return i;
    };
    bool bad = false;
    for (std::size_t g = 0; g < keys.size();) {
      std::size_t h = g + 1;
      while (h < keys.size() && keys[h].same(keys[g])) {
        parent[find(keys[h].cell)] = find(keys[g].cell);
        ++h;
      }
      if (h - g >= 3) bad = true;
      g = h;
    }
    int roots = 0;
    for (std::size_t i = 0; i < top.size(); ++i) roots += find(static_cast<int>(i)) == static_cast<int>(i);
    if (bad || roots > 1) out.push_back(n);
  }
  return out;
}

}  // namespace nhmd
