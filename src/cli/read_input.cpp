#include "cli/read_input.hpp"

#include <fmt/format.h>

#include <cstdio>

#include "mesh/error.hpp"

namespace nhmd::cli {

io::ReadOptions& read_options() {
  static io::ReadOptions options;
  return options;
}

void add_read_options(CLI::App& app) {
  app.add_flag("--linear", read_options().linear,
               "Read second-order cells (tri6, quad8/9, tet10, hex20/27, wedge15/18, pyramid13/14, line3; MSH, VTK, "
               "VTU) as the linear cells of their corner nodes, dropping their other nodes");
  app.add_option("--format", read_options().format,
                 "Format of the files named without a known extension, and of '-' (stdin; stdout for convert's OUT): "
                 "vtk vtu msh mesh off obj stl ply (also e exo cgns for named files)")
      ->check(CLI::IsMember({"vtk", "vtu", "msh", "mesh", "off", "obj", "stl", "ply", "e", "exo", "cgns"}));
}

MeshArrays read_input(const std::string& path) {
  static bool stdin_read = false;
  if (path == "-") {
    if (stdin_read) throw UsageError("'-' (stdin) is named twice: it can be read once");
    stdin_read = true;
  }
  io::ReadReport report;
  MeshArrays m = io::read_mesh(path, read_options(), &report);
  if (report.linearized_cells > 0)
    fmt::print(stderr, "nhmd: {}: --linear: {} second-order cells kept as their corners, {} nodes dropped\n", path,
               report.linearized_cells, report.dropped_nodes);
  return m;
}

}  // namespace nhmd::cli
