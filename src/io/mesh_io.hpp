// Reading and writing meshes, format chosen by file extension:
//   .vtk (legacy 4.2 written; 4.2 and 5.1 read), .vtu, .msh (2.2, 4.0 and 4.1 read, MSH 1 refused; 4.1 or 2.2 written),
//   .mesh (MEDIT; versions 1-4 read, 2 written), .node .ele .face (TetGen, tetgen.cpp), .e .exo (Exodus II, exodus.cpp), .cgns (cgns.cpp), .off .obj .stl .ply (surfaces; see read_surface below).
// Readers return cells in file order with the internal node order (mesh/cell_type.hpp) and
// keep physical/elementary tags and MEDIT references as cell data, and the file's own node and
// cell numbering as MeshArrays::file_ids (mesh/file_ids.hpp; README "How messages name cells
// and nodes"): MSH tags, MEDIT's 1-based per-section indices, VTK ids. Bad input throws
// InputError naming the file and the line or byte offset. Writers write atomically.
// FILE.EXT.gz (EXT a format parsed from bytes) is inflated in memory first (zlib_util.hpp:
// gunzip, with its ratio guard against decompression bombs).
// Second-order cells (MSH, VTK, VTU, TetGen) are read as their linear corner cells with
// ReadOptions::linear and refused without it (io/high_order.hpp); the other formats hold none.
#pragma once
#include <string>

#include "io/high_order.hpp"
#include "mesh/mesh_arrays.hpp"

namespace nhmd::io {

struct WriteOptions {
  bool binary = false;            // VTK/VTU/MSH/STL/PLY: binary instead of ASCII
  std::string msh_version = "4.1";  // "4.1" or "2.2"
  /// As ReadOptions::format: the format of a path without a known extension, and of "-".
  std::string format{};
};

/// `report` (optional) receives what --linear changed. The format is the path's extension; a
/// path without a known extension takes options.format (an InputError names the path if there
/// is none); "-" reads stdin (messages name it "<stdin>") in a format parsed from bytes (vtk vtu
/// msh mesh off obj stl ply; the others are a UsageError: Exodus and CGNS need a seekable file,
/// TetGen a set of named files).
[[nodiscard]] MeshArrays read_mesh(const std::string& path, const ReadOptions& options = {}, ReadReport* report = nullptr);
/// The format as read_mesh chooses it; "-" writes stdout (the whole output is made in memory
/// first, so a refused mesh writes nothing), in the same formats as stdin.
void write_mesh(const std::string& path, const MeshArrays& mesh, const WriteOptions& options = {});

/// The format write_mesh(path, ..., options) writes: the path's known extension, else
/// options.format (a UsageError names the path if there is neither).
[[nodiscard]] std::string write_format(const std::string& path, const WriteOptions& options);
/// True if write_mesh has a binary form of the format (vtk vtu msh stl ply).
[[nodiscard]] bool has_binary_form(const std::string& format);

/// The format names --format accepts (the known extensions without "gz").
[[nodiscard]] bool is_format_name(const std::string& name);

/// True if the extension names a format nhmd reads.
[[nodiscard]] bool is_supported_extension(const std::string& ext);

// Per-format entry points (used by read_mesh/write_mesh; callable directly for tests).
// `name` is the file name used in error messages; `data` the whole file content.
[[nodiscard]] MeshArrays parse_vtk(std::string_view data, const std::string& name, const ReadOptions& options = {},
                                   ReadReport* report = nullptr);
void format_vtk(std::ostream& out, const MeshArrays& mesh, bool binary);
[[nodiscard]] MeshArrays parse_vtu(std::string_view data, const std::string& name, const ReadOptions& options = {},
                                   ReadReport* report = nullptr);
void format_vtu(std::ostream& out, const MeshArrays& mesh, bool binary);
[[nodiscard]] MeshArrays parse_msh(std::string_view data, const std::string& name, const ReadOptions& options = {},
                                   ReadReport* report = nullptr);
void format_msh(std::ostream& out, const MeshArrays& mesh, const std::string& version, bool binary);
[[nodiscard]] MeshArrays parse_medit(std::string_view data, const std::string& name);
void format_medit(std::ostream& out, const MeshArrays& mesh);
/// Surfaces (OFF, OBJ, STL ASCII/binary, PLY ASCII/binary), parsed and written by nhmd
/// (surface_io.cpp, one file per format; OpenMesh 9 rounds every coordinate to float, so it
/// is only the tests' independent reader). Triangles and quads are kept; a polygon with more than four
/// sides is fanned from its first vertex if strictly convex in its plane, else ear-clipped,
/// and rejected (InputError) if degenerate or self-intersecting. Non-manifold and repeated-
/// vertex faces are kept as in the file; STL vertices are merged by exact coordinates.
/// Writing: bit-exact coordinates except binary STL (float by definition); STL splits quads
/// into (0 1 2), (0 2 3); 3D cells are refused (UsageError), lines only go to OBJ.
[[nodiscard]] MeshArrays read_surface(const std::string& path);
/// Exodus II through libexodusii (netCDF): blocks, side and node sets, the last time step's
/// variables; what is kept and how is in exodus.cpp's header and the README's format table.
[[nodiscard]] MeshArrays read_exodus(const std::string& path);
void write_exodus(const std::string& path, const MeshArrays& mesh);
/// CGNS through libcgns 3.4 (HDF5/ADF): unstructured and structured zones, boundary conditions,
/// Vertex and CellCenter solutions; what is kept and how is in cgns.cpp's header and the README.
[[nodiscard]] MeshArrays read_cgns(const std::string& path);
void write_cgns(const std::string& path, const MeshArrays& mesh);
void write_surface(const std::string& path, const MeshArrays& mesh, bool binary);
/// TetGen's .node/.ele/.face (tetgen.cpp): `path` is any of FILE.node, FILE.ele, FILE.face and
/// names the set; what is kept and how is in tetgen.cpp's header and the README's format table.
[[nodiscard]] MeshArrays read_tetgen(const std::string& path, const ReadOptions& options = {},
                                     ReadReport* report = nullptr);
void write_tetgen(const std::string& path, const MeshArrays& mesh);

}  // namespace nhmd::io
