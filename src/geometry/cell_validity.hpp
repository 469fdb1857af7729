// Validity of one 3D cell from its node coordinates (nhmd's node order, cell_type.hpp).
// corner_validity: Verdict's rule, decided exactly: every corner tet (a corner and its three
// edge neighbours; for the pyramid the four base corners with the apex) must be positive.
// PLACEHOLDER: whole_cell_validity (the Jacobian determinant positive over the whole cell,
// issue 12) lands with the `validity` branch; until then callers use corner_validity.
#pragma once
#include <array>
#include <cstdint>
#include <span>

#include "geometry/predicates.hpp"
#include "geometry/vec3.hpp"
#include "mesh/cell_type.hpp"

namespace nhmd::geo {

enum class CellValidity : std::uint8_t { valid, invalid, undecided };

namespace detail {
// Corner tets (c; a, b, d): det(a - c, b - c, d - c) > 0 for a positive cell, i.e.
// orient3d(c, a, b, d) = +1 (predicates.hpp's convention).
inline constexpr std::array<std::uint8_t, 4> kHexCorners[] = {{0, 1, 3, 4}, {1, 2, 0, 5}, {2, 3, 1, 6},
                                                              {3, 0, 2, 7}, {4, 7, 5, 0}, {5, 4, 6, 1},
                                                              {6, 5, 7, 2}, {7, 6, 4, 3}};
inline constexpr std::array<std::uint8_t, 4> kPrismCorners[] = {{0, 1, 2, 3}, {1, 2, 0, 4}, {2, 0, 1, 5},
                                                                {3, 5, 4, 0}, {4, 3, 5, 1}, {5, 4, 3, 2}};
inline constexpr std::array<std::uint8_t, 4> kPyramidCorners[] = {{0, 1, 3, 4}, {1, 2, 0, 4}, {2, 3, 1, 4},
                                                                  {3, 0, 2, 4}};
inline constexpr std::array<std::uint8_t, 4> kTetCorners[] = {{0, 1, 2, 3}};

[[nodiscard]] inline std::span<const std::array<std::uint8_t, 4>> corner_tets(CellType t) {
  switch (t) {
    case CellType::hexahedron: return kHexCorners;
    case CellType::prism: return kPrismCorners;
    case CellType::pyramid: return kPyramidCorners;
    case CellType::tetrahedron: return kTetCorners;
    default: return {};
  }
}
}  // namespace detail

/// Exact orientation of each corner tet of a 3D cell, in the order of the tables above (one
/// for a tet). `p` holds the cell's num_nodes(t) points. Not for 2D/1D cells (empty result).
/// Returns how many corners were written to `signs` (at most 8).
[[nodiscard]] inline int corner_signs(CellType t, std::span<const Vec3> p, std::array<int, 8>& signs) {
  const auto corners = detail::corner_tets(t);
  int k = 0;
  for (const auto& c : corners) signs[k++] = orient3d(p[c[0]], p[c[1]], p[c[2]], p[c[3]]);
  return k;
}

/// Verdict's corner rule, exact: valid iff every corner tet is positive (a tet: its one sign).
/// Never `undecided`. 2D and 1D cells are `valid` (this is about 3D cells only).
[[nodiscard]] inline CellValidity corner_validity(CellType t, std::span<const Vec3> p) {
  std::array<int, 8> s{};
  const int n = corner_signs(t, p, s);
  for (int i = 0; i < n; ++i)
    if (s[i] <= 0) return CellValidity::invalid;
  return CellValidity::valid;
}

}  // namespace nhmd::geo
