#include "io/mesh_io.hpp"

#include <fmt/format.h>

#include "io/file_util.hpp"
#include "io/surface_common.hpp"
#include "io/zlib_util.hpp"

namespace nhmd::io {

bool is_supported_extension(const std::string& ext) {
  return ext == "vtk" || ext == "vtu" || ext == "msh" || ext == "mesh" || ext == "off" || ext == "obj" ||
         ext == "stl" || ext == "ply" || ext == "e" || ext == "exo" || ext == "cgns" || ext == "node" || ext == "ele" || ext == "face" || ext == "gz";
}

namespace {

// FILE.EXT.gz: the formats parsed from bytes, inflated in memory (zlib_util.hpp's bomb guard).
MeshArrays read_gzipped(const std::string& path, const ReadOptions& options, ReadReport* report) {
  const std::string inner = extension_of(path.substr(0, path.size() - 3));
  const bool bytes = inner == "vtk" || inner == "vtu" || inner == "msh" || inner == "mesh" || inner == "off" ||
                     inner == "obj" || inner == "stl" || inner == "ply";
  if (!bytes)
    throw InputError(fmt::format("{}: gzip-compressed '.{}' is not read (known: .vtk.gz .vtu.gz .msh.gz .mesh.gz .off.gz "
                                 ".obj.gz .stl.gz .ply.gz); decompress it first",
                                 path, inner));
  const std::string data = gunzip(read_file_bytes(path), path);
  if (inner == "vtk") return parse_vtk(data, path, options, report);
  if (inner == "vtu") return parse_vtu(data, path, options, report);
  if (inner == "msh") return parse_msh(data, path, options, report);
  if (inner == "mesh") return parse_medit(data, path);
  if (inner == "off") return surface::parse_off(data, path);
  if (inner == "obj") return surface::parse_obj(data, path);
  if (inner == "stl") return surface::parse_stl(data, path);
  return surface::parse_ply(data, path);
}

}  // namespace

MeshArrays read_mesh(const std::string& path, const ReadOptions& options, ReadReport* report) {
  if (report != nullptr) *report = {};
  const std::string ext = extension_of(path);
  MeshArrays m;
  if (ext == "gz") {
    m = read_gzipped(path, options, report);
    validate_arrays(m, path);
    return m;
  }
  if (ext == "off" || ext == "obj" || ext == "stl" || ext == "ply") {
    m = read_surface(path);
  } else if (ext == "e" || ext == "exo") {
    m = read_exodus(path);
  } else if (ext == "cgns") {
    m = read_cgns(path);
  } else if (ext == "node" || ext == "ele" || ext == "face") {
    m = read_tetgen(path, options, report);
  } else if (ext == "vtk" || ext == "vtu" || ext == "msh" || ext == "mesh") {
    const std::string data = read_file_bytes(path);
    if (ext == "vtk") m = parse_vtk(data, path, options, report);
    else if (ext == "vtu") m = parse_vtu(data, path, options, report);
    else if (ext == "msh") m = parse_msh(data, path, options, report);
    else m = parse_medit(data, path);
  } else {
    throw InputError(fmt::format("{}: unknown mesh format '.{}' (known: .vtk .vtu .msh .mesh .e .exo .cgns .node .ele .face .off .obj .stl .ply)",
                                 path, ext));
  }
  validate_arrays(m, path);
  return m;
}

void write_mesh(const std::string& path, const MeshArrays& mesh, const WriteOptions& options) {
  const std::string ext = extension_of(path);
  validate_arrays(mesh, "mesh to write to " + path);
  if (ext == "off" || ext == "obj" || ext == "stl" || ext == "ply") {
    write_surface(path, mesh, options.binary);
    return;
  }
  if (ext == "e" || ext == "exo") {
    write_exodus(path, mesh);
    return;
  }
  if (ext == "cgns") {
    write_cgns(path, mesh);
    return;
  }
  if (ext == "node" || ext == "ele" || ext == "face") {
    write_tetgen(path, mesh);
    return;
  }
  if (ext != "vtk" && ext != "vtu" && ext != "msh" && ext != "mesh")
    throw UsageError(fmt::format("{}: unknown output format '.{}' (known: .vtk .vtu .msh .mesh .e .exo .cgns .node .ele .face .off .obj .stl .ply)",
                                 path, ext));
  write_file_atomically(path, [&](std::ostream& out) {
    if (ext == "vtk") format_vtk(out, mesh, options.binary);
    else if (ext == "vtu") format_vtu(out, mesh, options.binary);
    else if (ext == "msh") format_msh(out, mesh, options.msh_version, options.binary);
    else format_medit(out, mesh);
  });
}

}  // namespace nhmd::io
