// The warped-quad tests' fixture (issue 11), shared by the src tests (tests/insert) and the
// oracle tests (tests/reference): one hex whose top quad is warped, numbered so that either
// diagonal is the smallest-id split.
#pragma once
#include <array>
#include <span>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::test {

/// The unit cube with top corner 6 raised to z = 1.25: the top quad (4 5 6 7) is warped, its
/// diagonal 4-6 triangulation lies above the 5-7 one. `lower_split`: node ids permuted so that
/// the top quad's smallest id is at corner 5, and the split is along 5-7 (the lower one).
inline MeshArrays twisted_hex(bool lower_split) {
  const std::array<double, 3> corner[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0},    {0, 1, 0},
                                           {0, 0, 1}, {1, 0, 1}, {1, 1, 1.25}, {0, 1, 1}};
  const std::array<index_t, 8> perm = lower_split ? std::array<index_t, 8>{4, 5, 6, 7, 3, 0, 1, 2}
                                                  : std::array<index_t, 8>{0, 1, 2, 3, 4, 5, 6, 7};
  MeshArrays m;
  m.points.resize(8);
  for (int k = 0; k < 8; ++k) m.points[perm[k]] = corner[k];
  m.add_cell(CellType::hexahedron, std::span<const index_t>(perm.data(), 8));
  return m;
}

/// The same hex's six faces as a closed shell of quads (outward, as the hex lists them): a
/// closed-shell tool whose top quad is warped.
inline MeshArrays twisted_quad_shell(bool lower_split) {
  const MeshArrays hex = twisted_hex(lower_split);
  MeshArrays m;
  m.points = hex.points;
  const auto n = hex.cell(0);
  const CellDescriptor& d = descriptor(CellType::hexahedron);
  for (int f = 0; f < d.num_faces; ++f)
    m.add_cell(CellType::quadrilateral,
               {n[d.faces[f].nodes[0]], n[d.faces[f].nodes[1]], n[d.faces[f].nodes[2]], n[d.faces[f].nodes[3]]});
  return m;
}

}  // namespace nhmd::test
