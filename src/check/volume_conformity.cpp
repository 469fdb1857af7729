#include "check/volume_conformity.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "geometry/predicates.hpp"

namespace nhmd::check {

namespace {

struct FaceUse {
  std::array<index_t, 4> key;  // sorted node ids, invalid_index padding for triangles
  index_t cell;
  std::uint8_t local;
  std::uint8_t size;
  std::array<index_t, 4> nodes;  // as listed by the cell (outward for a positive cell)
  bool operator<(const FaceUse& o) const {
    return std::tie(key, cell, local) < std::tie(o.key, o.cell, o.local);
  }
};

// The node after the smallest one, going around the face as listed: two faces with the same
// node set are listed in opposite orders iff one's successor is the other's predecessor.
index_t successor_of_min(const FaceUse& f) {
  const auto m = std::min_element(f.nodes.begin(), f.nodes.begin() + f.size) - f.nodes.begin();
  return f.nodes[(m + 1) % f.size];
}
index_t predecessor_of_min(const FaceUse& f) {
  const auto m = std::min_element(f.nodes.begin(), f.nodes.begin() + f.size) - f.nodes.begin();
  return f.nodes[(m + f.size - 1) % f.size];
}

// The apex of the cell's cone over its faces: the centroid of its nodes (summed in node order,
// then divided, as the overlap oracle's rule states it), or for a tet the node opposite face f.
geo::Point3 cone_apex(const MeshArrays& m, index_t c, int f) {
  const auto n = m.cell(c);
  if (m.cell_types[c] == CellType::tetrahedron) {
    const auto& lf = descriptor(CellType::tetrahedron).faces[f];
    for (int k = 0; k < 4; ++k)
      if (k != lf.nodes[0] && k != lf.nodes[1] && k != lf.nodes[2]) return m.points[n[k]];
  }
  double g[3] = {0, 0, 0};
  for (index_t v : n)
    for (int k = 0; k < 3; ++k) g[k] += m.points[v][k];
  for (double& x : g) x /= static_cast<double>(n.size());
  return {g[0], g[1], g[2]};
}

// Two cells on the two sides of their common face fold over it where the cones of one of its
// triangles (the face split on the diagonal through its smallest node id) from both apexes lie
// on the same side: then the cells' interiors meet (a warped face seen from behind).
bool cones_fold(const MeshArrays& m, const FaceUse& a, const FaceUse& b) {
  const geo::Point3 ga = cone_apex(m, a.cell, a.local), gb = cone_apex(m, b.cell, b.local);
  auto fold = [&](index_t u, index_t v, index_t w) {
    const int sa = geo::orient3d(m.points[u], m.points[v], m.points[w], ga);
    const int sb = geo::orient3d(m.points[u], m.points[v], m.points[w], gb);
    return sa != 0 && sa == sb;
  };
  const auto& q = a.nodes;
  if (a.size == 3) return fold(q[0], q[1], q[2]);
  const int k = static_cast<int>(std::min_element(q.begin(), q.begin() + 4) - q.begin());
  return fold(q[k], q[(k + 1) % 4], q[(k + 2) % 4]) || fold(q[k], q[(k + 2) % 4], q[(k + 3) % 4]);
}

}  // namespace

void check_volume_conformity(const MeshArrays& m, InputCheck& out) {
  std::vector<FaceUse> faces;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const CellType t = m.cell_types[c];
    if (dimension(t) != 3) continue;
    const auto& d = descriptor(t);
    const auto nodes = m.cell(c);
    for (int f = 0; f < d.num_faces; ++f) {
      FaceUse u{};
      u.cell = static_cast<index_t>(c);
      u.local = static_cast<std::uint8_t>(f);
      u.size = d.faces[f].size;
      u.key.fill(invalid_index);
      u.nodes.fill(invalid_index);
      for (int k = 0; k < u.size; ++k) u.key[k] = u.nodes[k] = nodes[d.faces[f].nodes[k]];
      std::sort(u.key.begin(), u.key.end());
      faces.push_back(u);
    }
  }
  std::sort(faces.begin(), faces.end());
  auto is_triangle_face = [&](std::array<index_t, 4> key) {
    std::sort(key.begin(), key.end());
    FaceUse probe{};
    probe.key = key;
    probe.cell = 0;
    probe.local = 0;
    const auto it = std::lower_bound(faces.begin(), faces.end(), probe);
    return it != faces.end() && it->key == key ? it : faces.end();
  };
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    const FaceUse& a = faces[i];
    const std::string nodes = m.node_list(std::span<const index_t>(a.nodes.data(), a.size));
    if (j - i > 2) {
      InputProblem p{ProblemKind::face_shared_by_more_than_two, {}, fmt::format("face (nodes {}) is a face of {} cells", nodes, j - i)};
      for (std::size_t k = i; k < j; ++k) p.cells.push_back(faces[k].cell);
      out.add(std::move(p));
    } else if (j - i == 2 && successor_of_min(a) != predecessor_of_min(faces[i + 1])) {
      out.add({ProblemKind::face_same_orientation, {a.cell, faces[i + 1].cell},
               fmt::format("both cells list their common face (nodes {}) in the same order: they lie on the same side of it", nodes)});
    } else if (j - i == 2 && cones_fold(m, a, faces[i + 1])) {
      out.add({ProblemKind::cells_fold_over_face, {a.cell, faces[i + 1].cell},
               fmt::format("the cells fold over their common face (nodes {}): their cones over one of its triangles lie "
                           "on the same side of it, so their interiors meet",
                           nodes)});
    }
    if (a.size == 4) {
      // Either diagonal's triangles met by triangle faces of other cells: the quad is matched
      // by the wrong node set.
      const auto& q = a.nodes;
      const std::array<std::array<index_t, 4>, 4> tris = {{{q[0], q[1], q[2], invalid_index},
                                                           {q[0], q[2], q[3], invalid_index},
                                                           {q[1], q[2], q[3], invalid_index},
                                                           {q[1], q[3], q[0], invalid_index}}};
      for (const auto& t : tris) {
        const auto it = is_triangle_face(t);
        if (it == faces.end()) continue;
        out.add({ProblemKind::quad_met_by_triangles, {a.cell, it->cell},
                 fmt::format("quad face (nodes {}) of the first cell is met by a triangle face (nodes {}) of the second",
                             nodes, m.node_list(std::span<const index_t>(t.data(), 3)))});
        break;
      }
    }
    i = j;
  }
}

}  // namespace nhmd::check
