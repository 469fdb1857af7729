// Reading and writing meshes, format chosen by file extension:
//   .vtk (legacy 4.2 written; 4.2 and 5.1 read), .vtu, .msh (2.2 and 4.1; 4.1 written),
//   .mesh (MEDIT; versions 1-4 read, 2 written), .off .obj .stl .ply (surfaces, via OpenMesh).
// Readers return cells in file order with the internal node order (mesh/cell_type.hpp) and
// keep physical/elementary tags and MEDIT references as cell data. Bad input throws
// InputError naming the file and the line or byte offset. Writers write atomically.
#pragma once
#include <string>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::io {

struct WriteOptions {
  bool binary = false;            // VTK/VTU/MSH/STL/PLY: binary instead of ASCII
  std::string msh_version = "4.1";  // "4.1" or "2.2"
};

[[nodiscard]] MeshArrays read_mesh(const std::string& path);
void write_mesh(const std::string& path, const MeshArrays& mesh, const WriteOptions& options = {});

/// True if the extension names a format nhmd reads.
[[nodiscard]] bool is_supported_extension(const std::string& ext);

// Per-format entry points (used by read_mesh/write_mesh; callable directly for tests).
// `name` is the file name used in error messages; `data` the whole file content.
[[nodiscard]] MeshArrays parse_vtk(std::string_view data, const std::string& name);
void format_vtk(std::ostream& out, const MeshArrays& mesh, bool binary);
[[nodiscard]] MeshArrays parse_vtu(std::string_view data, const std::string& name);
void format_vtu(std::ostream& out, const MeshArrays& mesh, bool binary);
[[nodiscard]] MeshArrays parse_msh(std::string_view data, const std::string& name);
void format_msh(std::ostream& out, const MeshArrays& mesh, const std::string& version, bool binary);
[[nodiscard]] MeshArrays parse_medit(std::string_view data, const std::string& name);
void format_medit(std::ostream& out, const MeshArrays& mesh);
/// Surfaces through OpenMesh (OFF, OBJ, STL, PLY). Polygons with more than four sides are
/// split into triangles (the rule is documented in openmesh_surface.cpp).
[[nodiscard]] MeshArrays read_surface(const std::string& path);
void write_surface(const std::string& path, const MeshArrays& mesh, bool binary);

}  // namespace nhmd::io
