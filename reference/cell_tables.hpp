// The oracles' own cell tables (faces, edges, corner tets), written independently of
// src/mesh/cell_type.hpp so that a wrong table there is caught. Node order: Gmsh's (nhmd's
// internal order); faces are listed with outward normals (right-hand rule) for a positive cell.
#pragma once
#include <array>
#include <cstdint>
#include <span>

#include "mesh/cell_type.hpp"
#include "mesh/index.hpp"

namespace nhmd::ref {

struct RefFace {
  std::uint8_t size;                 // 3 or 4
  std::array<std::uint8_t, 4> n;     // local nodes, outward
};
/// A corner tet: corner c and three neighbours with det(a-c, b-c, d-c) > 0 for a valid cell.
using CornerTet = std::array<std::uint8_t, 4>;

struct RefCell {
  int dim;
  int nodes;
  std::span<const RefFace> faces;                  // 3D: bounding faces; 2D: the cell itself
  std::span<const std::array<std::uint8_t, 2>> edges;
  std::span<const CornerTet> corners;              // 3D only
  double jacobian_scale;                           // makes the ideal cell's scaled Jacobian 1
};

namespace tables {
inline constexpr RefFace hex_faces[] = {{4, {0, 3, 2, 1}}, {4, {4, 5, 6, 7}}, {4, {0, 1, 5, 4}},
                                        {4, {1, 2, 6, 5}}, {4, {2, 3, 7, 6}}, {4, {3, 0, 4, 7}}};
inline constexpr RefFace prism_faces[] = {
    {3, {0, 2, 1, 0}}, {3, {3, 4, 5, 0}}, {4, {0, 1, 4, 3}}, {4, {1, 2, 5, 4}}, {4, {2, 0, 3, 5}}};
inline constexpr RefFace pyramid_faces[] = {
    {4, {0, 3, 2, 1}}, {3, {0, 1, 4, 0}}, {3, {1, 2, 4, 0}}, {3, {2, 3, 4, 0}}, {3, {3, 0, 4, 0}}};
inline constexpr RefFace tet_faces[] = {{3, {0, 2, 1, 0}}, {3, {0, 1, 3, 0}}, {3, {1, 2, 3, 0}},
                                        {3, {2, 0, 3, 0}}};
inline constexpr RefFace quad_faces[] = {{4, {0, 1, 2, 3}}};
inline constexpr RefFace tri_faces[] = {{3, {0, 1, 2, 0}}};

inline constexpr std::array<std::uint8_t, 2> hex_edges[] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                                            {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
inline constexpr std::array<std::uint8_t, 2> prism_edges[] = {{0, 1}, {1, 2}, {2, 0}, {3, 4}, {4, 5},
                                                              {5, 3}, {0, 3}, {1, 4}, {2, 5}};
inline constexpr std::array<std::uint8_t, 2> pyramid_edges[] = {{0, 1}, {1, 2}, {2, 3}, {3, 0},
                                                                {0, 4}, {1, 4}, {2, 4}, {3, 4}};
inline constexpr std::array<std::uint8_t, 2> tet_edges[] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
inline constexpr std::array<std::uint8_t, 2> quad_edges[] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
inline constexpr std::array<std::uint8_t, 2> tri_edges[] = {{0, 1}, {1, 2}, {2, 0}};
inline constexpr std::array<std::uint8_t, 2> line_edges[] = {{0, 1}};

// Corner tets: at every corner its three edge neighbours, ordered so the unit cell is positive.
inline constexpr CornerTet hex_corners[] = {{0, 1, 3, 4}, {1, 2, 0, 5}, {2, 3, 1, 6}, {3, 0, 2, 7},
                                            {4, 7, 5, 0}, {5, 4, 6, 1}, {6, 5, 7, 2}, {7, 6, 4, 3}};
inline constexpr CornerTet prism_corners[] = {{0, 1, 2, 3}, {1, 2, 0, 4}, {2, 0, 1, 5},
                                              {3, 5, 4, 0}, {4, 3, 5, 1}, {5, 4, 3, 2}};
// Pyramid: the four base corners with the apex; they are the tets of both base diagonals.
inline constexpr CornerTet pyramid_corners[] = {{0, 1, 3, 4}, {1, 2, 0, 4}, {2, 3, 1, 4}, {3, 0, 2, 4}};
inline constexpr CornerTet tet_corners[] = {{0, 1, 2, 3}, {1, 2, 0, 3}, {2, 0, 1, 3}, {3, 0, 2, 1}};
}  // namespace tables

/// The table of a cell type (lines: one edge, no faces).
[[nodiscard]] inline RefCell ref_cell(CellType t) {
  using namespace tables;
  switch (t) {
    case CellType::hexahedron: return {3, 8, hex_faces, hex_edges, hex_corners, 1.0};
    case CellType::prism: return {3, 6, prism_faces, prism_edges, prism_corners, 1.1547005383792515};
    case CellType::pyramid: return {3, 5, pyramid_faces, pyramid_edges, pyramid_corners, 1.4142135623730951};
    case CellType::tetrahedron: return {3, 4, tet_faces, tet_edges, tet_corners, 1.4142135623730951};
    case CellType::quadrilateral: return {2, 4, quad_faces, quad_edges, {}, 1.0};
    case CellType::triangle: return {2, 3, tri_faces, tri_edges, {}, 1.0};
    case CellType::line: return {1, 2, {}, line_edges, {}, 1.0};
  }
  return {0, 0, {}, {}, {}, 1.0};
}

/// The two triangles of a quad (a,b,c,d) split along the diagonal through its smallest node id,
/// so that two cells sharing the quad split it the same way. Returns local positions 0..3.
/// This restates nhmd's one quad-split rule (src/mesh/cell_type.hpp quad_split) on its own: the
/// oracle does not call src/.
[[nodiscard]] inline std::array<std::array<std::uint8_t, 3>, 2> quad_split(const std::array<index_t, 4>& ids) {
  std::uint8_t m = 0;
  for (std::uint8_t i = 1; i < 4; ++i)
    if (ids[i] < ids[m]) m = i;
  const auto at = [&](int k) { return static_cast<std::uint8_t>((m + k) % 4); };
  return {{{at(0), at(1), at(2)}, {at(0), at(2), at(3)}}};
}

}  // namespace nhmd::ref
