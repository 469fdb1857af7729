// Internal to the MEDIT .mesh reader and writer (medit.cpp, medit_write.cpp): the element
// keywords, in the order the writer emits them. MEDIT's node order is the internal (Gmsh) one
// for every type, the prism included: Mmg reads MSH prisms (type 6) into the same structure as
// MEDIT Prisms without reordering, meshio 5.0 maps MEDIT Prisms to its wedge unchanged (and
// its wedge is Gmsh's prism, see meshio/_vtk_common.py), and Gmsh's MEDIT writer copies its
// tetrahedra and hexahedra as they are. The tests check positive volumes through meshio.
#pragma once
#include <array>
#include <string_view>

#include "mesh/cell_type.hpp"

namespace nhmd::io::medit {

struct ElementKeyword {
  std::string_view keyword;
  CellType type;
};

inline constexpr std::array<ElementKeyword, 7> element_keywords = {{
    {"Edges", CellType::line},
    {"Triangles", CellType::triangle},
    {"Quadrilaterals", CellType::quadrilateral},
    {"Tetrahedra", CellType::tetrahedron},
    {"Pyramids", CellType::pyramid},
    {"Prisms", CellType::prism},
    {"Hexahedra", CellType::hexahedron},
}};

/// The comment line the writer puts after the header when the element references are the cell
/// data "origin" (an insertion's output, which has neither "medit:ref" nor "gmsh:physical"); the
/// reader, finding it, keeps the references as "origin" instead of "medit:ref", so that
/// `nhmd check OUT.mesh --target T --tool S` judges the filled gap as it does for other formats.
inline constexpr std::string_view origin_marker = "# nhmd: the element references are the cell data \"origin\"";

}  // namespace nhmd::io::medit
