// vtk_annotated.hpp: the ASCII writers (the general ones, vtu.cpp and vtk_legacy.cpp, hold
// MeshArrays, which has no vertex cells or field data).
#include "io/vtk_annotated.hpp"

#include <fmt/format.h>

#include <array>
#include <ostream>
#include <stdexcept>

#include "io/file_util.hpp"
#include "io/vtk_cells.hpp"
#include "io/vtk_xml.hpp"
#include "mesh/error.hpp"

namespace nhmd::io {
namespace {

void check_lengths(const AnnotatedVtk& v) {
  validate_arrays(v.mesh, "annotated VTK mesh");
  for (const auto& [k, a] : v.cell_data)
    if (a.size() != v.num_cells())
      throw std::invalid_argument(fmt::format("cell data '{}': {} values for {} cells", k, a.size(), v.num_cells()));
  for (const auto& [k, a] : v.point_data)
    if (a.size() != v.mesh.num_points())
      throw std::invalid_argument(fmt::format("point data '{}': {} values for {} points", k, a.size(), v.mesh.num_points()));
  for (index_t n : v.vertices)
    if (n >= v.mesh.num_points()) throw std::invalid_argument(fmt::format("vertex of node {}: no such point", n));
}

// Calls f(vtk_type, nodes in VTK order, count) for every cell, the vertices last.
template <class F>
void for_each_cell(const AnnotatedVtk& v, F&& f) {
  std::array<index_t, 8> nodes{};
  for (std::size_t c = 0; c < v.mesh.num_cells(); ++c) {
    const int k = vtk_cell_nodes(v.mesh, c, nodes);
    f(vtk_type_id(v.mesh.cell_types[c]), nodes.data(), k);
  }
  for (index_t n : v.vertices) f(vtk_vertex_id, &n, 1);
}

void int_array(std::ostream& out, std::string_view name, const std::vector<std::int64_t>& values, const char* indent) {
  out << indent << "<DataArray type=\"Int64\" Name=\"" << xml_escape(name) << "\" format=\"ascii\">\n";
  for (std::int64_t x : values) out << indent << "  " << x << '\n';
  out << indent << "</DataArray>\n";
}

void format_xml(std::ostream& out, const AnnotatedVtk& v) {
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n  <UnstructuredGrid>\n";
  if (!v.field_data.empty()) {
    out << "    <FieldData>\n";
    for (const auto& [k, x] : v.field_data)
      out << "      <DataArray type=\"Int64\" Name=\"" << xml_escape(k) << "\" NumberOfTuples=\"1\" format=\"ascii\">\n"
          << "        " << x << "\n      </DataArray>\n";
    out << "    </FieldData>\n";
  }
  out << "    <Piece NumberOfPoints=\"" << v.mesh.num_points() << "\" NumberOfCells=\"" << v.num_cells() << "\">\n";
  if (!v.point_data.empty()) {
    out << "      <PointData>\n";
    for (const auto& [k, a] : v.point_data) int_array(out, k, a, "        ");
    out << "      </PointData>\n";
  }
  if (!v.cell_data.empty()) {
    out << "      <CellData>\n";
    for (const auto& [k, a] : v.cell_data) int_array(out, k, a, "        ");
    out << "      </CellData>\n";
  }
  out << "      <Points>\n        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& p : v.mesh.points)
    out << "          " << format_double(p[0]) << ' ' << format_double(p[1]) << ' ' << format_double(p[2]) << '\n';
  out << "        </DataArray>\n      </Points>\n      <Cells>\n";
  std::vector<std::int64_t> offsets, types;
  out << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  std::int64_t end = 0;
  for_each_cell(v, [&](int type, const index_t* n, int k) {
    out << "         ";
    for (int i = 0; i < k; ++i) out << ' ' << n[i];
    out << '\n';
    offsets.push_back(end += k);
    types.push_back(type);
  });
  out << "        </DataArray>\n";
  int_array(out, "offsets", offsets, "        ");
  out << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::int64_t t : types) out << "          " << t << '\n';
  out << "        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
}

void format_legacy(std::ostream& out, const AnnotatedVtk& v) {
  out << "# vtk DataFile Version 4.2\nnhmd\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  out << "POINTS " << v.mesh.num_points() << " double\n";
  for (const auto& p : v.mesh.points)
    out << format_double(p[0]) << ' ' << format_double(p[1]) << ' ' << format_double(p[2]) << '\n';
  out << "CELLS " << v.num_cells() << ' ' << v.num_cells() + v.mesh.connectivity.size() + v.vertices.size() << '\n';
  std::vector<int> types;
  for_each_cell(v, [&](int type, const index_t* n, int k) {
    out << k;
    for (int i = 0; i < k; ++i) out << ' ' << n[i];
    out << '\n';
    types.push_back(type);
  });
  out << "CELL_TYPES " << v.num_cells() << '\n';
  for (int t : types) out << t << '\n';
  // The dataset's field data after CELL_TYPES, where VTK reads it too: meshio 5.0 files a FIELD
  // right after DATASET under the dataset's own keys, not its field_data.
  if (!v.field_data.empty()) {
    out << "FIELD FieldData " << v.field_data.size() << '\n';
    for (const auto& [k, x] : v.field_data) out << vtk_encode_name(k) << " 1 1 long\n" << x << '\n';
  }
  auto arrays = [&](const char* section, std::size_t n, const std::map<std::string, std::vector<std::int64_t>>& data) {
    if (data.empty()) return;
    out << section << ' ' << n << '\n';
    for (const auto& [k, a] : data) {
      out << "SCALARS " << vtk_encode_name(k) << " long 1\nLOOKUP_TABLE default\n";
      for (std::int64_t x : a) out << x << '\n';
    }
  };
  arrays("CELL_DATA", v.num_cells(), v.cell_data);
  arrays("POINT_DATA", v.mesh.num_points(), v.point_data);
}
}  // namespace

void write_annotated_vtk(const std::string& path, const AnnotatedVtk& v) {
  const std::string ext = extension_of(path);
  if (ext != "vtu" && ext != "vtk")
    throw UsageError(fmt::format("{}: unsupported format '.{}' for vertex cells and field data (known: .vtu .vtk)", path, ext));
  check_lengths(v);
  write_file_atomically(path, [&](std::ostream& out) { ext == "vtu" ? format_xml(out, v) : format_legacy(out, v); });
}

}  // namespace nhmd::io
