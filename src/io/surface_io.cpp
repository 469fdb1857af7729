// Surface formats: OFF, OBJ, STL (ASCII and binary) and PLY (ASCII and binary, either byte
// order), read into and written from MeshArrays (triangles, quads; OBJ also lines). One file
// per format (off.cpp, obj.cpp, stl.cpp, ply.cpp), their shared helpers in surface_common.*,
// the triangulation of polygons with more than four sides in polygon_triangulate.*.
//
// Why nhmd parses and writes these itself instead of calling OpenMesh::IO (measured with
// OpenMesh 9.0, Debian 12): (1) every OpenMesh reader and writer goes through 32-bit floats,
// even with a double-precision point type (0.1 in an OFF, OBJ or PLY file reads back as
// 0.10000000149011612, and the writers print floats), so coordinates could never round-trip;
// (2) OpenMesh's importer splits the vertices of non-manifold faces and drops faces that
// repeat a vertex, while nhmd must keep non-manifold surfaces as they are (the paper inserts
// into non-manifold targets); (3) it reports errors without a place. OpenMesh stays the
// independent reader in the tests (tests/io/surface_*), which check counts and coordinates
// against it.
//
// Writing: text coordinates use the shortest decimal that reads back to the same double, so
// OFF, OBJ, ASCII STL and PLY (ASCII, or binary with double properties) round-trip bit for
// bit. Binary STL stores 32-bit floats by definition: coordinates are rounded to float there.
// STL holds triangles only: quads are written as the two triangles (0 1 2) and (0 2 3).
// Volume cells cannot be written to a surface format (UsageError); lines only to OBJ.
#include <fmt/format.h>

#include "io/file_util.hpp"
#include "io/mesh_io.hpp"
#include "io/surface_common.hpp"
#include "mesh/error.hpp"

namespace nhmd::io {

using namespace surface;

MeshArrays read_surface(const std::string& path) {
  const std::string ext = extension_of(path);
  const std::string data = read_file_bytes(path);
  MeshArrays m;
  if (ext == "off") m = parse_off(data, path);
  else if (ext == "obj") m = parse_obj(data, path);
  else if (ext == "stl") m = parse_stl(data, path);
  else if (ext == "ply") m = parse_ply(data, path);
  else throw InputError(fmt::format("{}: not a surface format (.off .obj .stl .ply)", path));
  validate_arrays(m, path);
  return m;
}

void write_surface(const std::string& path, const MeshArrays& mesh, bool binary) {
  const std::string ext = extension_of(path);
  if (ext != "off" && ext != "obj" && ext != "stl" && ext != "ply")
    throw UsageError(fmt::format("{}: not a surface format (.off .obj .stl .ply)", path));
  require_surface(mesh, path, ext == "obj");
  write_file_atomically(path, [&](std::ostream& out) {
    if (ext == "off") format_off(out, mesh);
    else if (ext == "obj") format_obj(out, mesh);
    else if (ext == "stl") format_stl(out, mesh, binary);
    else format_ply(out, mesh, binary);
  });
}

}  // namespace nhmd::io
