// The corner tets of the 3D cells, for the input check's messages and its coverage points:
// at each corner c its three edge neighbours (a, b, d) with det(a - c, b - c, d - c) > 0 for a
// positive cell, i.e. orient3d(c, a, b, d) = +1; for the pyramid the four base corners with
// the apex. Node order: nhmd's (mesh/cell_type.hpp).
#pragma once
#include <array>
#include <cstdint>
#include <span>

#include "geometry/predicates.hpp"
#include "mesh/cell_type.hpp"

namespace nhmd::check {

namespace detail {
inline constexpr std::array<std::uint8_t, 4> kHexCorners[] = {{0, 1, 3, 4}, {1, 2, 0, 5}, {2, 3, 1, 6},
                                                              {3, 0, 2, 7}, {4, 7, 5, 0}, {5, 4, 6, 1},
                                                              {6, 5, 7, 2}, {7, 6, 4, 3}};
inline constexpr std::array<std::uint8_t, 4> kPrismCorners[] = {{0, 1, 2, 3}, {1, 2, 0, 4}, {2, 0, 1, 5},
                                                                {3, 5, 4, 0}, {4, 3, 5, 1}, {5, 4, 3, 2}};
inline constexpr std::array<std::uint8_t, 4> kPyramidCorners[] = {{0, 1, 3, 4}, {1, 2, 0, 4}, {2, 3, 1, 4},
                                                                  {3, 0, 2, 4}};
inline constexpr std::array<std::uint8_t, 4> kTetCorners[] = {{0, 1, 2, 3}};
}  // namespace detail

[[nodiscard]] inline std::span<const std::array<std::uint8_t, 4>> corner_tets(CellType t) {
  switch (t) {
    case CellType::hexahedron: return detail::kHexCorners;
    case CellType::prism: return detail::kPrismCorners;
    case CellType::pyramid: return detail::kPyramidCorners;
    case CellType::tetrahedron: return detail::kTetCorners;
    default: return {};
  }
}

/// Exact orientation of each corner tet of a 3D cell (points `p` in node order), in table
/// order; returns how many were written (at most 8; 0 for 2D/1D cells).
[[nodiscard]] inline int corner_signs(CellType t, std::span<const geo::Vec3> p, std::array<int, 8>& signs) {
  int k = 0;
  for (const auto& c : corner_tets(t)) signs[k++] = geo::orient3d(p[c[0]], p[c[1]], p[c[2]], p[c[3]]);
  return k;
}

}  // namespace nhmd::check
