#include "io/vtk_cells.hpp"

#include <fmt/format.h>

#include "mesh/error.hpp"

namespace nhmd::io {

std::string_view vtk_cell_type_name(std::int64_t id) {
  switch (id) {
    case 0: return "empty cell";
    case 1: return "vertex";
    case 2: return "poly-vertex";
    case 3: return "line";
    case 4: return "poly-line";
    case 5: return "triangle";
    case 6: return "triangle strip";
    case 7: return "polygon";
    case 8: return "pixel";
    case 9: return "quad";
    case 10: return "tetra";
    case 11: return "voxel";
    case 12: return "hexahedron";
    case 13: return "wedge";
    case 14: return "pyramid";
    case 15: return "pentagonal prism";
    case 16: return "hexagonal prism";
    case 21: return "quadratic edge";
    case 22: return "quadratic triangle";
    case 23: return "quadratic quad";
    case 24: return "quadratic tetra";
    case 25: return "quadratic hexahedron";
    case 26: return "quadratic wedge";
    case 27: return "quadratic pyramid";
    case 28: return "biquadratic quad";
    case 29: return "triquadratic hexahedron";
    case 30: return "quadratic-linear quad";
    case 31: return "quadratic-linear wedge";
    case 32: return "biquadratic-quadratic wedge";
    case 33: return "biquadratic-quadratic hexahedron";
    case 34: return "biquadratic triangle";
    case 35: return "cubic line";
    case 36: return "quadratic polygon";
    case 41: return "convex point set";
    case 42: return "polyhedron";
    default: break;
  }
  if (id >= 51 && id <= 59) return "parametric (non-linear) cell";
  if (id >= 60 && id <= 67) return "higher-order cell";
  if (id >= 68 && id <= 80) return "Lagrange/Bezier (non-linear) cell";
  return "unknown";
}

int vtk_cell_node_count(std::int64_t id) {
  switch (id) {
    case 1: return 1;
    case 8: return 4;
    case 11: return 8;
    default: break;
  }
  for (CellType t : all_cell_types)
    if (vtk_type_id(t) == id) return num_nodes(t);
  return -1;
}

std::optional<VtkHighOrder> vtk_high_order(std::int64_t id) {
  // VTK's vtkCellType.h and the cells' documentation: corners first, in the linear order.
  switch (id) {
    case 21: return VtkHighOrder{3, 3};    // quadratic edge
    case 22: return VtkHighOrder{6, 5};    // quadratic triangle
    case 23: return VtkHighOrder{8, 9};    // quadratic quad
    case 24: return VtkHighOrder{10, 10};  // quadratic tetra
    case 25: return VtkHighOrder{20, 12};  // quadratic hexahedron
    case 26: return VtkHighOrder{15, 13};  // quadratic wedge
    case 27: return VtkHighOrder{13, 14};  // quadratic pyramid
    case 28: return VtkHighOrder{9, 9};    // biquadratic quad
    case 29: return VtkHighOrder{27, 12};  // triquadratic hexahedron
    case 30: return VtkHighOrder{6, 9};    // quadratic-linear quad
    case 31: return VtkHighOrder{12, 13};  // quadratic-linear wedge
    case 32: return VtkHighOrder{18, 13};  // biquadratic-quadratic wedge
    case 33: return VtkHighOrder{24, 12};  // biquadratic-quadratic hexahedron
    case 34: return VtkHighOrder{7, 5};    // biquadratic triangle
    default: return std::nullopt;
  }
}

int vtk_file_node_count(std::int64_t id, bool linear) {
  const int n = vtk_cell_node_count(id);
  if (n >= 0 || !linear) return n;
  if (const auto ho = vtk_high_order(id)) return ho->nodes;
  return -1;
}

void check_vtk_cell_type(std::int64_t id, const std::string& where, bool linear) {
  if (vtk_cell_node_count(id) >= 0) return;
  if (const auto ho = vtk_high_order(id)) {
    if (linear) return;
    throw InputError(where + fmt::format("VTK cell type {} ({}) is second order: {}", id, vtk_cell_type_name(id),
                                         linear_option_hint));
  }
  if (vtk_cell_node_count(id) < 0)
    throw InputError(where + fmt::format("VTK cell type {} ({}) is not supported: nhmd reads the linear types line 3, "
                                         "triangle 5, quad 9, tetra 10, hexahedron 12, wedge 13, pyramid 14 (pixel 8 "
                                         "and voxel 11 are converted, vertex 1 is dropped, the second-order 21-34 with --linear)",
                                         id, vtk_cell_type_name(id)));
}

bool append_vtk_cell(MeshArrays& m, std::int64_t vtk_type, std::span<const index_t> n, const std::string& where,
                     Linearizer* linearizer) {
  const bool linear = linearizer != nullptr && linearizer->enabled();
  check_vtk_cell_type(vtk_type, where, linear);
  const int want = vtk_file_node_count(vtk_type, linear);
  if (static_cast<int>(n.size()) != want)
    throw InputError(where + fmt::format("VTK {} cell must have {} nodes, has {}", vtk_cell_type_name(vtk_type), want,
                                         n.size()));
  if (const auto ho = vtk_high_order(vtk_type)) {  // check_vtk_cell_type allowed it: --linear
    const auto corners = static_cast<std::size_t>(vtk_cell_node_count(ho->linear));
    // The second-order wedges list their corners in our (Gmsh's) order, not vtkWedge's (header).
    if (ho->linear == 13) m.add_cell(CellType::prism, n.first(corners));
    else append_vtk_cell(m, ho->linear, n.first(corners), where);
    linearizer->add(n.subspan(corners));
    return true;
  }
  switch (vtk_type) {
    case 1: return false;
    case 8: m.add_cell(CellType::quadrilateral, {n[0], n[1], n[3], n[2]}); return true;
    case 11: m.add_cell(CellType::hexahedron, {n[0], n[1], n[3], n[2], n[4], n[5], n[7], n[6]}); return true;
    case 13: {
      std::array<index_t, 6> g{};
      for (int i = 0; i < 6; ++i) g[i] = n[prism_vtk_permutation[i]];
      m.add_cell(CellType::prism, g);
      return true;
    }
    default: break;
  }
  m.add_cell(*cell_type_from_vtk(static_cast<int>(vtk_type)), n);
  return true;
}

int vtk_cell_nodes(const MeshArrays& m, std::size_t c, std::array<index_t, 8>& out) {
  const auto nodes = m.cell(c);
  const int k = static_cast<int>(nodes.size());
  for (int i = 0; i < k; ++i)
    out[i] = m.cell_types[c] == CellType::prism ? nodes[prism_vtk_permutation[i]] : nodes[i];
  return k;
}

std::string vtk_encode_name(std::string_view name) {
  std::string s;
  for (char ch : name) {
    const auto u = static_cast<unsigned char>(ch);
    if (u <= 0x20 || u == '%' || u == 0x7f) s += fmt::format("%{:02X}", u);
    else s += ch;
  }
  if (s.empty()) s = "unnamed";
  return s;
}

std::string vtk_decode_name(std::string_view t) {
  auto hex = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  std::string s;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] == '%' && i + 2 < t.size() && hex(t[i + 1]) >= 0 && hex(t[i + 2]) >= 0) {
      s += static_cast<char>(hex(t[i + 1]) * 16 + hex(t[i + 2]));
      i += 2;
    } else {
      s += t[i];
    }
  }
  return s;
}

void set_vtk_file_ids(MeshArrays& m, const std::vector<bool>& kept, const std::string& format) {
  std::vector<std::int64_t> ids;
  ids.reserve(m.num_cells());
  for (std::size_t i = 0; i < kept.size(); ++i)
    if (kept[i]) ids.push_back(static_cast<std::int64_t>(i));
  m.file_ids.format = format;
  m.file_ids.cells_are = format == "VTU" ? "VTU's 0-based cell ids (over all Pieces)" : "VTK's 0-based cell ids";
  m.file_ids.nodes_are = format == "VTU" ? "VTU's 0-based point ids (over all Pieces)" : "VTK's 0-based point ids";
  m.file_ids.cells = Numbering::from_ids("cell", std::move(ids));
  m.file_ids.nodes = Numbering::offset("point", 0, m.points.size());
}

}  // namespace nhmd::io
