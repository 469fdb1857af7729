#include "reference/faces.hpp"

#include <algorithm>

namespace nhmd::ref {

std::array<index_t, 4> face_nodes(const MeshArrays& m, const FaceRef& f) {
  const RefFace& rf = ref_cell(m.cell_types[f.cell]).faces[f.local];
  const auto c = m.cell(f.cell);
  std::array<index_t, 4> n{c[rf.n[0]], c[rf.n[1]], c[rf.n[2]], invalid_index};
  if (rf.size == 4) n[3] = c[rf.n[3]];
  return n;
}

FaceGroups group_faces(const MeshArrays& m) {
  FaceGroups g;
  std::size_t total = 0;
  for (CellType t : m.cell_types) total += ref_cell(t).dim == 3 ? ref_cell(t).faces.size() : 0;
  g.faces.reserve(total);
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const RefCell rc = ref_cell(m.cell_types[c]);
    if (rc.dim != 3) continue;
    for (std::size_t l = 0; l < rc.faces.size(); ++l) {
      FaceRef f{{}, static_cast<index_t>(c), static_cast<std::uint8_t>(l), rc.faces[l].size};
      f.key = face_nodes(m, f);
      for (int i = 1; i < f.size; ++i)  // insertion sort of 3 or 4 ids
        for (int j = i; j > 0 && f.key[j] < f.key[j - 1]; --j) std::swap(f.key[j], f.key[j - 1]);
      g.faces.push_back(f);
    }
  }
  std::sort(g.faces.begin(), g.faces.end(), [](const FaceRef& a, const FaceRef& b) {
    return a.key != b.key ? a.key < b.key : a.cell != b.cell ? a.cell < b.cell : a.local < b.local;
  });
  for (std::size_t i = 0; i < g.faces.size(); ++i)
    if (i == 0 || g.faces[i].key != g.faces[i - 1].key) g.start.push_back(i);
  g.start.push_back(g.faces.size());
  return g;
}

bool opposite_orientation(const std::array<index_t, 4>& a, const std::array<index_t, 4>& b, int k) {
  int j = 0;
  while (j < k && b[j] != a[0]) ++j;
  if (j == k) return false;
  for (int i = 0; i < k; ++i)
    if (b[(j - i + k) % k] != a[i]) return false;
  return true;
}

std::vector<std::array<index_t, 4>> boundary_faces(const MeshArrays& m) {
  const FaceGroups g = group_faces(m);
  std::vector<std::array<index_t, 4>> out;
  for (std::size_t i = 0; i < g.num_groups(); ++i)
    if (g.start[i + 1] - g.start[i] == 1) out.push_back(face_nodes(m, g.faces[g.start[i]]));
  return out;
}

std::vector<std::array<index_t, 3>> triangulate(const std::vector<std::array<index_t, 4>>& faces) {
  std::vector<std::array<index_t, 3>> t;
  t.reserve(faces.size() * 2);
  for (const auto& f : faces) {
    if (f[3] == invalid_index) {
      t.push_back({f[0], f[1], f[2]});
      continue;
    }
    for (const auto& s : quad_split(f)) t.push_back({f[s[0]], f[s[1]], f[s[2]]});
  }
  return t;
}

std::vector<std::array<index_t, 2>> unique_edges(const MeshArrays& m) {
  // Sorted as one 128-bit-free integer key per edge when ids are 32-bit (the default build).
  std::vector<std::array<index_t, 2>> out;
  if constexpr (sizeof(index_t) == 4) {
    std::vector<std::uint64_t> e;
    e.reserve(m.connectivity.size() * 2);
    for (std::size_t c = 0; c < m.num_cells(); ++c) {
      const auto n = m.cell(c);
      for (const auto& le : ref_cell(m.cell_types[c]).edges) {
        const std::uint64_t a = n[le[0]], b = n[le[1]];
        e.push_back(a < b ? (a << 32) | b : (b << 32) | a);
      }
    }
    std::sort(e.begin(), e.end());
    e.erase(std::unique(e.begin(), e.end()), e.end());
    out.reserve(e.size());
    for (std::uint64_t k : e) out.push_back({static_cast<index_t>(k >> 32), static_cast<index_t>(k & 0xFFFFFFFFu)});
    return out;
  }
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const auto n = m.cell(c);
    for (const auto& le : ref_cell(m.cell_types[c]).edges) {
      index_t a = n[le[0]], b = n[le[1]];
      if (a > b) std::swap(a, b);
      out.push_back({a, b});
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace nhmd::ref
