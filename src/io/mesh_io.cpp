#include "io/mesh_io.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <sstream>

#include "io/file_util.hpp"
#include "io/surface_common.hpp"
#include "io/zlib_util.hpp"

namespace nhmd::io {

namespace {

constexpr const char* known_extensions = ".vtk .vtu .msh .mesh .e .exo .cgns .node .ele .face .off .obj .stl .ply";
constexpr const char* stdin_name = "<stdin>";

bool is_surface(const std::string& f) { return f == "off" || f == "obj" || f == "stl" || f == "ply"; }
// Formats parsed from and written to bytes in memory (so: stdin, stdout and .gz too).
bool is_byte_format(const std::string& f) {
  return f == "vtk" || f == "vtu" || f == "msh" || f == "mesh" || is_surface(f);
}
bool is_tetgen(const std::string& f) { return f == "node" || f == "ele" || f == "face"; }

// The format of `path`: its extension where nhmd knows it, else `format` (--format); "-" is
// stdin or stdout and always takes `format`.
std::string format_of(const std::string& path, const std::string& format, bool reading) {
  const std::string ext = path == "-" ? "" : extension_of(path);
  if (path != "-" && is_supported_extension(ext)) return ext;
  if (!format.empty()) {
    if (!is_format_name(format))
      throw UsageError(fmt::format("unknown --format '{}' (known: vtk vtu msh mesh e exo cgns node ele face off obj stl ply)",
                                   format));
    if (is_tetgen(format) && path != "-")
      throw UsageError(fmt::format("{}: --format {}: a TetGen mesh is a set of files named by their extensions "
                                   "(FILE.node, FILE.ele, FILE.face); name one of them",
                                   path, format));
    return format;
  }
  if (path == "-")
    throw UsageError(fmt::format("'-' ({}) needs the format: give --format NAME (vtk vtu msh mesh off obj stl ply)",
                                 reading ? "stdin" : "stdout"));
  const std::string what = ext.empty() ? "has no extension" : fmt::format("has the unknown extension '.{}'", ext);
  const std::string message = fmt::format("{}: {}: name its format with --format NAME (known: {})", path, what, known_extensions);
  if (reading) throw InputError(message);
  throw UsageError(message);
}

MeshArrays parse_bytes(const std::string& format, std::string_view data, const std::string& name,
                       const ReadOptions& options, ReadReport* report) {
  if (format == "vtk") return parse_vtk(data, name, options, report);
  if (format == "vtu") return parse_vtu(data, name, options, report);
  if (format == "msh") return parse_msh(data, name, options, report);
  if (format == "mesh") return parse_medit(data, name);
  if (format == "off") return surface::parse_off(data, name);
  if (format == "obj") return surface::parse_obj(data, name);
  if (format == "stl") return surface::parse_stl(data, name);
  return surface::parse_ply(data, name);
}

void format_bytes(std::ostream& out, const std::string& format, const MeshArrays& mesh, const WriteOptions& options) {
  if (format == "vtk") format_vtk(out, mesh, options.binary);
  else if (format == "vtu") format_vtu(out, mesh, options.binary);
  else if (format == "msh") format_msh(out, mesh, options.msh_version, options.binary);
  else if (format == "mesh") format_medit(out, mesh);
  else if (format == "off") surface::format_off(out, mesh);
  else if (format == "obj") surface::format_obj(out, mesh);
  else if (format == "stl") surface::format_stl(out, mesh, options.binary);
  else surface::format_ply(out, mesh, options.binary);
}

std::string read_stdin() {
  std::string data;
  char buf[1 << 16];
  for (;;) {
    const std::size_t n = std::fread(buf, 1, sizeof buf, stdin);
    data.append(buf, n);
    if (n < sizeof buf) break;
  }
  if (std::ferror(stdin)) throw InputError(fmt::format("{}: read error", stdin_name));
  return data;
}

// FILE.EXT.gz: the formats parsed from bytes, inflated in memory (zlib_util.hpp's bomb guard).
MeshArrays read_gzipped(const std::string& path, const ReadOptions& options, ReadReport* report) {
  const std::string inner = extension_of(path.substr(0, path.size() - 3));
  if (!is_byte_format(inner))
    throw InputError(fmt::format("{}: gzip-compressed '.{}' is not read (known: .vtk.gz .vtu.gz .msh.gz .mesh.gz .off.gz "
                                 ".obj.gz .stl.gz .ply.gz); decompress it first",
                                 path, inner));
  const std::string data = gunzip(read_file_bytes(path), path);
  return parse_bytes(inner, data, path, options, report);
}

}  // namespace

bool is_supported_extension(const std::string& ext) { return is_format_name(ext) || ext == "gz"; }

bool is_format_name(const std::string& name) {
  return is_byte_format(name) || name == "e" || name == "exo" || name == "cgns" || is_tetgen(name);
}

MeshArrays read_mesh(const std::string& path, const ReadOptions& options, ReadReport* report) {
  if (report != nullptr) *report = {};
  const std::string format = format_of(path, options.format, true);
  MeshArrays m;
  if (path == "-") {
    if (!is_byte_format(format))
      throw UsageError(fmt::format("'-' (stdin) cannot be read as '{}': {}; give a file name", format,
                                   is_tetgen(format) ? "a TetGen mesh is a set of named files"
                                                     : "Exodus II and CGNS are read through libraries that need a seekable file"));
    m = parse_bytes(format, read_stdin(), stdin_name, options, report);
    validate_arrays(m, stdin_name);
    return m;
  }
  if (format == "gz") {
    m = read_gzipped(path, options, report);
  } else if (format == "e" || format == "exo") {
    m = read_exodus(path);
  } else if (format == "cgns") {
    m = read_cgns(path);
  } else if (is_tetgen(format)) {
    m = read_tetgen(path, options, report);
  } else {
    m = parse_bytes(format, read_file_bytes(path), path, options, report);
  }
  validate_arrays(m, path);
  return m;
}

std::string write_format(const std::string& path, const WriteOptions& options) {
  return format_of(path, options.format, false);
}

bool has_binary_form(const std::string& format) {
  return format == "vtk" || format == "vtu" || format == "msh" || format == "stl" || format == "ply";
}

void write_mesh(const std::string& path, const MeshArrays& mesh, const WriteOptions& options) {
  const std::string format = format_of(path, options.format, false);
  validate_arrays(mesh, "mesh to write to " + path);
  if (format == "gz") throw UsageError(fmt::format("{}: gzip-compressed output is not written", path));
  if (path == "-") {
    if (!is_byte_format(format))
      throw UsageError(fmt::format("'-' (stdout) cannot take '{}': {}; give a file name", format,
                                   is_tetgen(format) ? "a TetGen mesh is a set of named files"
                                                     : "Exodus II and CGNS are written through libraries that need a seekable file"));
    if (is_surface(format)) surface::require_surface(mesh, "-", format == "obj");
    std::ostringstream out;  // all in memory first: a refusal writes nothing
    format_bytes(out, format, mesh, options);
    const std::string bytes = std::move(out).str();
    if (std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size() || std::fflush(stdout) != 0)
      throw InputError("-: writing to stdout failed");
    return;
  }
  if (is_surface(format)) {
    surface::require_surface(mesh, path, format == "obj");
    write_file_atomically(path, [&](std::ostream& out) { format_bytes(out, format, mesh, options); });
    return;
  }
  if (format == "e" || format == "exo") {
    write_exodus(path, mesh);
    return;
  }
  if (format == "cgns") {
    write_cgns(path, mesh);
    return;
  }
  if (is_tetgen(format)) {
    write_tetgen(path, mesh);
    return;
  }
  write_file_atomically(path, [&](std::ostream& out) { format_bytes(out, format, mesh, options); });
}

}  // namespace nhmd::io
