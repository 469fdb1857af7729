#include "mesh/cell_type.hpp"

namespace nhmd {

std::optional<CellType> cell_type_from_name(std::string_view s) {
  for (CellType t : all_cell_types)
    if (name(t) == s) return t;
  if (s == "tetrahedron") return CellType::tetrahedron;
  if (s == "prism") return CellType::prism;
  if (s == "quadrilateral") return CellType::quadrilateral;
  return std::nullopt;
}

std::optional<CellType> cell_type_from_vtk(int id) {
  for (CellType t : all_cell_types)
    if (vtk_type_id(t) == id) return t;
  return std::nullopt;
}

std::optional<CellType> cell_type_from_gmsh(int id) {
  for (CellType t : all_cell_types)
    if (gmsh_type_id(t) == id) return t;
  return std::nullopt;
}

}  // namespace nhmd
