// Whole-mesh passes of NHMD: boundary faces, unique edges and faces, and the surface and
// non-manifold counts. Each visits the nodes once, in id order; at node v it groups the edges
// or faces whose lowest node is v (every entity is seen at exactly one node) by their sorted
// node ids, a sort of a few dozen keys, and decides from the group's size and its lowest
// (cell, local) occurrence. The answers are marked in a transient bitmap (8 bits per cell for
// faces, 16 for edges: 1 or 2 bytes per cell, freed on return) and read out in cell order, so
// each result stays ascending as before. Work: O(nnz * entities per cell) plus the sorts,
// against one query per entity (each a walk of its nodes' cells) before.
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <vector>

#include "mesh/cell_lookup.hpp"
#include "mesh/nhmd.hpp"

namespace nhmd {

namespace {

// A face's node set as one 128-bit key: its size and its nodes other than the lowest, sorted
// (a degenerate face may repeat the lowest); equal keys <=> same node set. Sorting plain
// integers is what makes the per-node sorts cheap; a group's lowest id is taken by a scan.
using Key128 = unsigned __int128;
Key128 face_key(std::uint8_t size, index_t a, index_t b, index_t c) {
  return (Key128(size) << 96) | (Key128(a) << 64) | (Key128(b) << 32) | Key128(c);
}
struct FaceKey {
  Key128 key;
  FaceId face;
  bool operator<(const FaceKey& o) const { return key < o.key; }
  [[nodiscard]] bool same(const FaceKey& o) const { return key == o.key; }
};
struct EdgeKey {
  index_t other;
  EdgeId edge;
  bool operator<(const EdgeKey& o) const { return other < o.other; }
  [[nodiscard]] bool same(const EdgeKey& o) const { return other == o.other; }
};
template <class Key>
auto lowest_id(const Key* first, const Key* last) {
  if constexpr (std::is_same_v<Key, FaceKey>) {
    FaceId m = first->face;
    for (const Key* k = first + 1; k != last; ++k) m = std::min(m, k->face);
    return m;
  } else {
    EdgeId m = first->edge;
    for (const Key* k = first + 1; k != last; ++k) m = std::min(m, k->edge);
    return m;
  }
}

// Bits per cell of the transient result bitmap: local index < stride.
template <unsigned Stride>
class CellBits {
 public:
  explicit CellBits(std::size_t cells) : words_((cells * Stride + 63) / 64, 0) {}
  void set(index_t cell, unsigned local) {
    const std::size_t i = static_cast<std::size_t>(cell) * Stride + local;
    words_[i >> 6] |= std::uint64_t{1} << (i & 63);
  }
  template <class Id>
  [[nodiscard]] std::vector<Id> ids() const {
    std::vector<Id> out;
    for (std::size_t w = 0; w < words_.size(); ++w)
      for (std::uint64_t bits = words_[w]; bits != 0; bits &= bits - 1) {
        const std::size_t i = w * 64 + static_cast<unsigned>(std::countr_zero(bits));
        out.push_back({CellId(static_cast<index_t>(i / Stride)), static_cast<std::uint8_t>(i % Stride)});
      }
    return out;
  }

 private:
  std::vector<std::uint64_t> words_;
};

// Calls group(first, last) for each run of equal keys (in no particular order within a run).
template <class Key, class G>
void for_each_run(std::vector<Key>& keys, G& group) {
  std::sort(keys.begin(), keys.end());
  for (std::size_t g = 0; g < keys.size();) {
    std::size_t h = g + 1;
    while (h < keys.size() && keys[h].same(keys[g])) ++h;
    group(keys.data() + g, keys.data() + h);
    g = h;
  }
}

constexpr unsigned dims_bit(int d) { return 1u << d; }

}  // namespace

// The passes walk the nodes in id order, so CJ is read in order but each node's cells' CI rows
// are wherever the cells are (everywhere, when the node numbering does not follow the cells).
// Before node v's entries [b, e) are used, the rows of the entries kPrefetchAhead positions
// further on are requested, so that their misses overlap with v's work.
inline constexpr index_t kPrefetchAhead = 96;
void Nhmd::prefetch_rows(index_t b, index_t e) const {
  const index_t end = std::min<index_t>(e + kPrefetchAhead, static_cast<index_t>(cj_.size()));
  for (index_t k = b + kPrefetchAhead; k < end; ++k) __builtin_prefetch(ci_.data() + cj_[k]);
}

// Groups of equal faces (node sets) among the faces of the cells whose dimension is in `dims`
// (bits 1 << d), each group once: group(const FaceKey* first, const FaceKey* last).
template <class G>
void Nhmd::for_each_face_group(unsigned dims, G&& group) const {
  std::vector<FaceKey> keys;
  const index_t* const ci = ci_.data();
  for (index_t v = 0; v < num_nodes(); ++v) {
    keys.clear();
    const index_t e = cells_end(NodeId(v));
    prefetch_rows(cells_begin(NodeId(v)), e);
    for (index_t k = cells_begin(NodeId(v)); k < e;) {
      const EntryLocation l = locate(cj_[k]);
      const index_t row_end = l.first + nodes_per_type_[l.type];
      const auto& lk = lookup::of(l.type);
      unsigned faces = 0;  // the faces through v's positions in this cell (several if degenerate)
      for (; k < e && cj_[k] < row_end; ++k) faces |= lk.faces_at[cj_[k] - l.first];
      const auto& d = descriptor(static_cast<CellType>(l.type));
      if ((dims & dims_bit(d.dimension)) == 0) continue;
      for (; faces != 0; faces &= faces - 1) {
        const int lf = std::countr_zero(faces);
        const LocalFace& f = d.faces[lf];
        std::array<index_t, 4> ids{invalid_index, invalid_index, invalid_index, invalid_index};
        bool lowest = true;
        for (int i = 0; i < f.size; ++i) {
          ids[i] = ci[l.first + f.nodes[i]];
          lowest &= ids[i] >= v;
        }
        if (!lowest) continue;  // seen at its lowest node
        for (int i = 1; i < f.size; ++i)  // insertion sort of 3 or 4 ids; then ids[0] == v
          for (int j = i; j > 0 && ids[j] < ids[j - 1]; --j) std::swap(ids[j], ids[j - 1]);
        keys.push_back({face_key(f.size, ids[1], ids[2], ids[3]), {CellId(l.cell), static_cast<std::uint8_t>(lf)}});
      }
    }
    for_each_run(keys, group);
  }
}

// Groups of equal edges (node pairs) among the edges of the cells whose dimension is in `dims`.
template <class G>
void Nhmd::for_each_edge_group(unsigned dims, G&& group) const {
  std::vector<EdgeKey> keys;
  const index_t* const ci = ci_.data();
  for (index_t v = 0; v < num_nodes(); ++v) {
    keys.clear();
    const index_t e = cells_end(NodeId(v));
    prefetch_rows(cells_begin(NodeId(v)), e);
    for (index_t k = cells_begin(NodeId(v)); k < e;) {
      const EntryLocation l = locate(cj_[k]);
      const index_t row_end = l.first + nodes_per_type_[l.type];
      const auto& lk = lookup::of(l.type);
      unsigned edges = 0;
      for (; k < e && cj_[k] < row_end; ++k) edges |= lk.edges_at[cj_[k] - l.first];
      const auto& d = descriptor(static_cast<CellType>(l.type));
      if ((dims & dims_bit(d.dimension)) == 0) continue;
      for (; edges != 0; edges &= edges - 1) {
        const int le = std::countr_zero(edges);
        const index_t p = ci[l.first + d.edges[le][0]], q = ci[l.first + d.edges[le][1]];
        if (p < v || q < v) continue;  // seen at its lowest node
        keys.push_back({p == v ? q : p, {CellId(l.cell), static_cast<std::uint8_t>(le)}});
      }
    }
    for_each_run(keys, group);
  }
}

std::vector<FaceId> Nhmd::boundary_faces() const {
  CellBits<8> bits(num_cells());
  for_each_face_group(dims_bit(3), [&](const FaceKey* f, const FaceKey* l) {
    if (l - f == 1) bits.set(f->face.cell.value, f->face.local);
  });
  return bits.ids<FaceId>();
}

std::vector<FaceId> Nhmd::non_manifold_faces() const {
  CellBits<8> bits(num_cells());
  for_each_face_group(dims_bit(3), [&](const FaceKey* f, const FaceKey* l) {
    if (l - f >= 3) {
      const FaceId m = lowest_id(f, l);
      bits.set(m.cell.value, m.local);
    }
  });
  return bits.ids<FaceId>();
}

std::vector<FaceId> Nhmd::unique_faces() const {
  CellBits<8> bits(num_cells());
  for_each_face_group(dims_bit(2) | dims_bit(3), [&](const FaceKey* f, const FaceKey* l) {
    const FaceId m = lowest_id(f, l);
    bits.set(m.cell.value, m.local);
  });
  return bits.ids<FaceId>();
}

std::vector<EdgeId> Nhmd::unique_edges() const {
  CellBits<16> bits(num_cells());
  for_each_edge_group(dims_bit(1) | dims_bit(2) | dims_bit(3), [&](const EdgeKey* f, const EdgeKey* l) {
    const EdgeId m = lowest_id(f, l);
    bits.set(m.cell.value, m.local);
  });
  return bits.ids<EdgeId>();
}

std::vector<EdgeId> Nhmd::boundary_edges() const {
  CellBits<16> bits(num_cells());
  for_each_edge_group(dims_bit(2), [&](const EdgeKey* f, const EdgeKey* l) {
    if (l - f == 1) bits.set(f->edge.cell.value, f->edge.local);
  });
  return bits.ids<EdgeId>();
}

std::vector<EdgeId> Nhmd::non_manifold_edges() const {
  CellBits<16> bits(num_cells());
  for_each_edge_group(dims_bit(2), [&](const EdgeKey* f, const EdgeKey* l) {
    if (l - f >= 3) {
      const EdgeId m = lowest_id(f, l);
      bits.set(m.cell.value, m.local);
    }
  });
  return bits.ids<EdgeId>();
}

std::vector<NodeId> Nhmd::non_manifold_nodes() const {
  // Per node, only its own star is looked at: the (dim-1)-entities through n of its top cells
  // (edges {n, m} for surfaces, faces containing n for volumes) are keyed by their sorted node
  // ids; cells whose keys are equal are joined, and a key held three or more times (counted
  // by occurrence, so a degenerate cell can hold one twice) is non-manifold.
  struct StarCell {
    EntryLocation at;
    unsigned entities;  // the local edges (dim 2) or faces (dim 3) through n's positions
    int dim;
  };
  struct Key {  // the entity's nodes other than n (face_key), and the cell's index in the star
    Key128 key;
    int cell;
    bool operator<(const Key& o) const { return key < o.key; }
    [[nodiscard]] bool same(const Key& o) const { return key == o.key; }
  };
  struct Slot {
    Key128 key = 0;
    int cell = 0;
    int count = 0;
  };
  std::vector<Slot> table;
  std::vector<NodeId> out;
  std::vector<StarCell> star;
  std::vector<int> parent;
  std::vector<Key> keys;
  const index_t* const ci = ci_.data();
  for (index_t v = 0; v < num_nodes(); ++v) {
    const index_t e = cells_end(NodeId(v));
    prefetch_rows(cells_begin(NodeId(v)), e);
    star.clear();
    int dim = 0;
    for (index_t k = cells_begin(NodeId(v)); k < e;) {
      const EntryLocation l = locate(cj_[k]);
      const index_t row_end = l.first + nodes_per_type_[l.type];
      const auto& lk = lookup::of(l.type);
      unsigned edges = 0, faces = 0;
      for (; k < e && cj_[k] < row_end; ++k) {
        edges |= lk.edges_at[cj_[k] - l.first];
        faces |= lk.faces_at[cj_[k] - l.first];
      }
      const int d = descriptor(static_cast<CellType>(l.type)).dimension;
      dim = std::max(dim, d);
      star.push_back({l, d == 2 ? edges : faces, d});
    }
    if (dim < 2) continue;
    keys.clear();
    int top = 0;
    for (const StarCell& s : star) {
      if (s.dim != dim) continue;
      const auto& d = descriptor(static_cast<CellType>(s.at.type));
      for (unsigned bits = s.entities; bits != 0; bits &= bits - 1) {
        const int local = std::countr_zero(bits);
        Key key{0, top};
        if (dim == 2) {
          const index_t a = ci[s.at.first + d.edges[local][0]], b = ci[s.at.first + d.edges[local][1]];
          key.key = face_key(2, a == v ? b : a, 0, 0);
        } else {
          // Every face here holds n: one occurrence of n is dropped, the rest sorted; with the
          // size they decide the node set.
          const LocalFace& f = d.faces[local];
          std::array<index_t, 3> ids{invalid_index, invalid_index, invalid_index};
          int m = 0;
          bool dropped = false;
          for (int i = 0; i < f.size; ++i) {
            const index_t x = ci[s.at.first + f.nodes[i]];
            if (x == v && !dropped) {
              dropped = true;
              continue;
            }
            ids[m++] = x;
          }
          for (int i = 1; i < m; ++i)
            for (int j = i; j > 0 && ids[j] < ids[j - 1]; --j) std::swap(ids[j], ids[j - 1]);
          key.key = face_key(f.size, ids[0], ids[1], ids[2]);
        }
        keys.push_back(key);
      }
      ++top;
    }
    parent.resize(static_cast<std::size_t>(top));
    for (int i = 0; i < top; ++i) parent[static_cast<std::size_t>(i)] = i;
    auto find = [&](int i) {
      while (parent[i] != i) i = parent[i] = parent[parent[i]];
      return i;
    };
    // Equal keys found by a small open-addressing table (a sort of the keys cost twice as
    // much): each slot keeps a key's first cell and how often the key occurred.
    std::size_t slots = 16;
    while (slots < 2 * keys.size()) slots *= 2;
    table.assign(slots, Slot{});
    bool bad = false;
    for (const Key& k : keys) {
      const auto h = static_cast<std::uint64_t>(k.key) ^ static_cast<std::uint64_t>(k.key >> 64);
      std::size_t i = (h * 0x9E3779B97F4A7C15ULL) >> 40 & (slots - 1);
      while (table[i].count != 0 && table[i].key != k.key) i = (i + 1) & (slots - 1);
      Slot& slot = table[i];
      if (slot.count++ == 0) {
        slot.key = k.key;
        slot.cell = k.cell;
      } else {
        parent[find(k.cell)] = find(slot.cell);
        bad |= slot.count >= 3;
      }
    }
    int roots = 0;
    for (int i = 0; i < top; ++i) roots += find(i) == i;
    if (bad || roots > 1) out.push_back(NodeId(v));
  }
  return out;
}

}  // namespace nhmd
