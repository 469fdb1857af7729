// A VTU or legacy VTK file of what MeshArrays cannot hold: vertex cells (VTK_VERTEX) after the
// mesh's cells, integer point data and integer field data (one value per name). `nhmd check
// --violations` writes its offenders so (reference/check.hpp: violations_mesh): offending nodes
// as vertices, the meaning of its codes as field data ("oracle.validity" = 0). ASCII, written
// atomically. Legacy integer arrays are of type "long" (64-bit on Linux, as VTK reads them): meshio
// 5.0 does not know "vtktypeint64". nhmd's own readers drop the vertices and skip the field data
// (vtk_cells.hpp).
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::io {

struct AnnotatedVtk {
  MeshArrays mesh;                 // points and cells (its cell_data is not written: see cell_data)
  std::vector<index_t> vertices;   // one VTK_VERTEX cell per entry, after the mesh's cells
  /// Integer cell data: one value per cell of `mesh`, then one per vertex.
  std::map<std::string, std::vector<std::int64_t>> cell_data;
  std::map<std::string, std::vector<std::int64_t>> point_data;  // one value per point
  std::map<std::string, std::int64_t> field_data;                // dataset-level, one value each
  [[nodiscard]] std::size_t num_cells() const { return mesh.num_cells() + vertices.size(); }
};

/// Writes `v` to `path` (.vtu: VTK XML UnstructuredGrid 1.0; .vtk: legacy 4.2), ASCII, atomically.
/// UsageError for another extension; std::invalid_argument if an array has the wrong length.
void write_annotated_vtk(const std::string& path, const AnnotatedVtk& v);

}  // namespace nhmd::io
