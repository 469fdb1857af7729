// Small meshes made in the tests, each breaking one property (or none), for the oracle tests.
#pragma once
#include <map>

#include "generators/box.hpp"
#include "mesh/mesh_arrays.hpp"

namespace nhmd::test {

/// Builds a mesh from cells given by coordinates, merging equal coordinates into one node
/// (unless merge is false).
struct Builder {
  MeshArrays m;
  std::map<std::array<double, 3>, index_t> ids;
  bool merge = true;
  index_t node(const std::array<double, 3>& p) {
    if (merge) {
      auto [it, fresh] = ids.emplace(p, static_cast<index_t>(m.points.size()));
      if (fresh) m.points.push_back(p);
      return it->second;
    }
    m.points.push_back(p);
    return static_cast<index_t>(m.points.size() - 1);
  }
  void cell(CellType t, std::initializer_list<std::array<double, 3>> pts) {
    std::vector<index_t> n;
    for (const auto& p : pts) n.push_back(node(p));
    m.add_cell(t, n);
  }
  /// An axis-aligned positive hex [lo, hi].
  void hex(std::array<double, 3> a, std::array<double, 3> b) {
    cell(CellType::hexahedron, {{a[0], a[1], a[2]}, {b[0], a[1], a[2]}, {b[0], b[1], a[2]}, {a[0], b[1], a[2]},
                                {a[0], a[1], b[2]}, {b[0], a[1], b[2]}, {b[0], b[1], b[2]}, {a[0], b[1], b[2]}});
  }
};

inline MeshArrays unit_hex() {
  Builder b;
  b.hex({0, 0, 0}, {1, 1, 1});
  return b.m;
}

/// A valid hybrid box [0,3]x[0,1]x[0,1]: a hex; two prisms (unit [1,2] split along a
/// diagonal); unit [2,3] filled from its centre by five pyramids and two tets (the face x=3
/// split into two triangles, on the outer boundary).
inline MeshArrays hybrid_box() {
  Builder b;
  b.hex({0, 0, 0}, {1, 1, 1});
  // Unit [1,2]: two prisms split along the diagonal (1,0)-(2,1) in xy, extruded in z.
  b.cell(CellType::prism, {{1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 0, 1}, {2, 0, 1}, {2, 1, 1}});
  b.cell(CellType::prism, {{1, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 0, 1}, {2, 1, 1}, {1, 1, 1}});
  const std::array<double, 3> c{2.5, 0.5, 0.5};
  b.cell(CellType::tetrahedron, {{3, 0, 0}, {3, 0, 1}, {3, 1, 1}, c});
  b.cell(CellType::tetrahedron, {{3, 0, 0}, {3, 1, 1}, {3, 1, 0}, c});
  // Pyramids on the faces y=0, y=1, z=0, z=1 and x=2 (base ccw seen from the apex c).
  b.cell(CellType::pyramid, {{2, 0, 0}, {2, 0, 1}, {3, 0, 1}, {3, 0, 0}, c});
  b.cell(CellType::pyramid, {{2, 1, 0}, {3, 1, 0}, {3, 1, 1}, {2, 1, 1}, c});
  b.cell(CellType::pyramid, {{2, 0, 0}, {3, 0, 0}, {3, 1, 0}, {2, 1, 0}, c});
  b.cell(CellType::pyramid, {{2, 0, 1}, {2, 1, 1}, {3, 1, 1}, {3, 0, 1}, c});
  b.cell(CellType::pyramid, {{2, 0, 0}, {2, 1, 0}, {2, 1, 1}, {2, 0, 1}, c});
  return b.m;
}

}  // namespace nhmd::test
