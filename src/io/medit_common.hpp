// Internal to the MEDIT .mesh reader and writer (medit.cpp, medit_write.cpp): the element
// keywords and MEDIT's node order. MEDIT's prism has its first triangle (0,1,2) facing away from
// (3,4,5) (Mmg's MMG5_idir_pr lists face {0,1,2} as outward; meshio maps MEDIT prisms to VTK
// wedges unchanged), i.e. it is VTK's wedge order: {0,2,1,3,5,4} of ours, its own inverse.
// Hexahedra, pyramids, tetrahedra and the 2D/1D cells use the internal (Gmsh) order unchanged
// (Gmsh's MEDIT writer writes its hexahedra and tetrahedra as they are).
#pragma once
#include <array>
#include <cstdint>
#include <string_view>

#include "mesh/cell_type.hpp"

namespace nhmd::io::medit {

struct ElementKeyword {
  std::string_view keyword;
  CellType type;
};

/// The element sections, in the order the writer emits them.
inline constexpr std::array<ElementKeyword, 7> element_keywords = {{
    {"Edges", CellType::line},
    {"Triangles", CellType::triangle},
    {"Quadrilaterals", CellType::quadrilateral},
    {"Tetrahedra", CellType::tetrahedron},
    {"Pyramids", CellType::pyramid},
    {"Prisms", CellType::prism},
    {"Hexahedra", CellType::hexahedron},
}};

/// File node i of a cell is internal node node_order(type)[i] (and, being an involution for
/// every type, the other way round).
[[nodiscard]] constexpr std::array<std::uint8_t, 8> node_order(CellType t) {
  if (t == CellType::prism) return {0, 2, 1, 3, 5, 4, 6, 7};
  return {0, 1, 2, 3, 4, 5, 6, 7};
}

}  // namespace nhmd::io::medit
