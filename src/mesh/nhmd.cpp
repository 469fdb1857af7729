#include "mesh/nhmd.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <numeric>
#include <tuple>
#include <utility>

#include "mesh/cell_lookup.hpp"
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

// Calls f(CellId, local edge) for every occurrence of edge {a, b}, ascending. loc maps a CI
// entry to its EntryLocation (a shift on single-type meshes of 2^s nodes, else Algorithm 1).
template <class Locate, class F>
void Nhmd::edge_occurrences_with(Locate loc, NodeId a, NodeId b, F& f) const {
  const index_t* const cj = cj_.data();
  const index_t* pa = cj + cells_begin(a);
  const index_t* ea = cj + cells_end(a);
  // The entries of one cell are consecutive in a node's run; a second one means the cell
  // repeats the node (degenerate). Its edges are then collected and emitted in local order.
  std::array<std::uint8_t, 64> found{};
  auto emit_sorted = [&](index_t cell, int nf) {
    std::sort(found.begin(), found.begin() + nf);
    for (int i = 0; i < nf; ++i) f(CellId(cell), found[i]);
  };
  if (a == b) {  // {a, a}: only a degenerate cell has it, between two of a's positions
    while (pa != ea) {
      const EntryLocation l = loc(*pa);
      const index_t row_end = l.first + nodes_per_type_[l.type];
      const index_t* run = pa + 1;
      while (run != ea && *run < row_end) ++run;
      int nf = 0;
      const auto& lk = lookup::of(l.type);
      for (const index_t* p = pa; p != run; ++p)
        for (const index_t* q = p + 1; q != run; ++q)
          if (const std::uint8_t le = lk.edge_of_pair[*p - l.first][*q - l.first]; le != lookup::none)
            found[nf++] = le;
      emit_sorted(l.cell, nf);
      pa = run;
    }
    return;
  }
  // The shorter run is walked cell by cell (loc per entry); the other is only compared with
  // each cell's CI row [first, row_end), never located: its entries ascend too.
  const index_t* pb = cj + cells_begin(b);
  const index_t* eb = cj + cells_end(b);
  if (ea - pa > eb - pb) {
    std::swap(pa, pb);
    std::swap(ea, eb);
  }
  while (pa != ea) {
    const EntryLocation l = loc(*pa);
    const index_t row_end = l.first + nodes_per_type_[l.type];
    const index_t* ra = pa + 1;
    while (ra != ea && *ra < row_end) ++ra;
    while (pb != eb && *pb < l.first) ++pb;
    if (pb == eb) return;
    if (*pb < row_end) {
      const auto& lk = lookup::of(l.type);
      const index_t* rb = pb + 1;
      while (rb != eb && *rb < row_end) ++rb;
      if (ra == pa + 1 && rb == pb + 1) [[likely]] {
        if (const std::uint8_t le = lk.edge_of_pair[*pa - l.first][*pb - l.first]; le != lookup::none)
          f(CellId(l.cell), le);
      } else {
        int nf = 0;
        for (const index_t* p = pa; p != ra; ++p)
          for (const index_t* q = pb; q != rb; ++q)
            if (const std::uint8_t le = lk.edge_of_pair[*p - l.first][*q - l.first]; le != lookup::none)
              found[nf++] = le;
        emit_sorted(l.cell, nf);
      }
      pb = rb;
    }
    pa = ra;
  }
}

template <class F>
void Nhmd::for_each_edge_occurrence(NodeId a, NodeId b, F&& f) const {
  if (only_shift_ >= 0) {
    const auto s = static_cast<unsigned>(only_shift_);
    const int t = only_type_;
    edge_occurrences_with([s, t](index_t k) { return EntryLocation{k >> s, t, (k >> s) << s}; }, a, b, f);
  } else {
    edge_occurrences_with([this](index_t k) { return locate(k); }, a, b, f);
  }
}

void Nhmd::edge_occurrences(NodeId a, NodeId b, std::vector<EdgeId>& out) const {
  out.clear();
  for_each_edge_occurrence(a, b, [&out](CellId c, std::uint8_t le) { out.push_back({c, le}); });
}

void Nhmd::cells_around_edge(NodeId a, NodeId b, std::vector<CellId>& out) const {
  out.clear();
  for_each_edge_occurrence(a, b, [&out](CellId c, std::uint8_t) {
    if (out.empty() || out.back() != c) out.push_back(c);
  });
}

std::vector<CellId> Nhmd::cells_around_edge(EdgeId e) const {
  auto [a, b] = edge_nodes(e);
  std::vector<CellId> out;
  cells_around_edge(a, b, out);
  return out;
}

void Nhmd::nodes_around_node(NodeId n, std::vector<NodeId>& out) const {
  out.clear();
  const index_t* const ci = ci_.data();
  auto gather = [&](auto loc) {
    for (index_t k = cells_begin(n), e = cells_end(n); k < e; ++k) {
      const index_t entry = cj_[k];
      const EntryLocation l = loc(entry);
      for (unsigned nb = lookup::of(l.type).neighbours[entry - l.first]; nb != 0; nb &= nb - 1) {
        const index_t m = ci[l.first + static_cast<unsigned>(__builtin_ctz(nb))];
        if (m != n.value) out.push_back(NodeId(m));
      }
    }
  };
  if (only_shift_ >= 0) {
    const auto s = static_cast<unsigned>(only_shift_);
    const int t = only_type_;
    gather([s, t](index_t k) { return EntryLocation{k >> s, t, (k >> s) << s}; });
  } else {
    gather([this](index_t k) { return locate(k); });
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

std::vector<NodeId> Nhmd::nodes_around_node(NodeId n) const {
  std::vector<NodeId> out;
  nodes_around_node(n, out);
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

LocalNodes Nhmd::face_nodes(FaceId f) const {
  const auto& d = descriptor(type(f.cell));
  const auto& lf = d.faces[f.local];
  const index_t b = first_entry(f.cell);
  LocalNodes out;
  out.size = lf.size;
  for (int i = 0; i < lf.size; ++i) out.nodes[i] = NodeId(ci_[b + lf.nodes[i]]);
  return out;
}

// Faces with f's node set among the cells holding all of f's nodes; dim < 0: cells of
// dimension 2 or 3, else that dimension only. Fast path (faces_across_with): the CJ runs of
// f's nodes intersected by cell; the local face from the bits of the nodes' local positions.
// A query face that repeats a node, or a candidate cell that repeats one of its nodes, is
// decided by comparing node sets (the path that also defines the answer).
template <class Locate>
bool Nhmd::faces_across_with(Locate loc, FaceId f, int dim, std::vector<FaceId>& out) const {
  const LocalNodes fn = face_nodes(f);
  const int size = fn.size;
  for (int i = 0; i < size; ++i)
    for (int j = i + 1; j < size; ++j)
      if (fn.nodes[i] == fn.nodes[j]) return false;  // degenerate face: the node-set path
  const index_t* const cj = cj_.data();
  std::array<const index_t*, 4> p{}, e{};
  int pivot = 0;
  for (int i = 0; i < size; ++i) {
    p[i] = cj + cells_begin(fn.nodes[i]);
    e[i] = cj + cells_end(fn.nodes[i]);
    if (e[i] - p[i] < e[pivot] - p[pivot]) pivot = i;
  }
  std::swap(p[0], p[pivot]);
  std::swap(e[0], e[pivot]);
  while (p[0] != e[0]) {
    const EntryLocation l = loc(*p[0]);
    const index_t row_end = l.first + nodes_per_type_[l.type];
    const index_t* run = p[0] + 1;
    while (run != e[0] && *run < row_end) ++run;
    bool repeated = run != p[0] + 1;
    const int d = descriptor(static_cast<CellType>(l.type)).dimension;
    bool holds_all = dim >= 0 ? d == dim : d >= 2;
    unsigned mask = 1u << (*p[0] - l.first);
    for (int i = 1; i < size && holds_all; ++i) {
      while (p[i] != e[i] && *p[i] < l.first) ++p[i];
      if (p[i] == e[i]) return true;  // no later cell holds node i
      if (*p[i] >= row_end) {
        holds_all = false;
        break;
      }
      mask |= 1u << (*p[i] - l.first);
      repeated |= p[i] + 1 != e[i] && p[i][1] < row_end;
    }
    p[0] = run;
    if (!holds_all) continue;
    const CellId c(l.cell);
    if (!repeated) [[likely]] {
      const std::uint8_t lf = lookup::of(l.type).face_of_mask[mask];
      if (lf != lookup::none && FaceId{c, lf} != f) out.push_back({c, lf});
      continue;
    }
    const auto& dc = descriptor(static_cast<CellType>(l.type));
    for (int lf = 0; lf < dc.num_faces; ++lf) {
      const FaceId g{c, static_cast<std::uint8_t>(lf)};
      if (g != f && dc.faces[lf].size == size && same_node_set(fn, face_nodes(g))) out.push_back(g);
    }
  }
  return true;
}

void Nhmd::same_faces(FaceId f, int dim, std::vector<FaceId>& out) const {
  out.clear();
  bool done;
  if (only_shift_ >= 0) {
    const auto s = static_cast<unsigned>(only_shift_);
    const int t = only_type_;
    done = faces_across_with([s, t](index_t k) { return EntryLocation{k >> s, t, (k >> s) << s}; }, f, dim, out);
  } else {
    done = faces_across_with([this](index_t k) { return locate(k); }, f, dim, out);
  }
  if (done) return;
  // f repeats a node: compare node sets over the cells around its least-valent node.
  out.clear();
  const LocalNodes fn = face_nodes(f);
  NodeId pivot = fn.nodes[0];
  for (int i = 1; i < fn.size; ++i)
    if (valence(fn.nodes[i]) < valence(pivot)) pivot = fn.nodes[i];
  CellId last;
  for (index_t k = cells_begin(pivot), e = cells_end(pivot); k < e; ++k) {
    const CellId c = cell_of_entry(cj_[k]);
    if (c == last) continue;
    last = c;
    const auto& d = descriptor(type(c));
    if (dim >= 0 ? d.dimension != dim : d.dimension < 2) continue;
    for (int lf = 0; lf < d.num_faces; ++lf) {
      const FaceId g{c, static_cast<std::uint8_t>(lf)};
      if (g == f || d.faces[lf].size != fn.size) continue;
      if (same_node_set(fn, face_nodes(g))) out.push_back(g);
    }
  }
}

void Nhmd::faces_across(FaceId f, std::vector<FaceId>& out) const {
  same_faces(f, nhmd::dimension(type(f.cell)), out);
}

std::vector<FaceId> Nhmd::faces_across(FaceId f) const {
  std::vector<FaceId> out;
  faces_across(f, out);
  return out;
}

bool Nhmd::is_canonical(FaceId f) const {
  std::vector<FaceId> same;
  same_faces(f, -1, same);
  return same.empty() || f < same.front();
}

}  // namespace nhmd
