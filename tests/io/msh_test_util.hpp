// Gmsh as an independent checker for the MSH/MEDIT tests (tests/io/msh_*, gmsh_*, medit_*):
// what Gmsh 4.8 counts when it reads a file, what `gmsh -check` says about element signs, and
// meshing small .geo files written by the tests.
#pragma once
#include <cstddef>
#include <string>

#include "io_test_util.hpp"

namespace nhmd::test {

/// What Gmsh reports after reading (Merge) a mesh file: the "N nodes" / "M elements" lines it
/// prints while reading MSH, and its mesh statistics Mesh.NbNodes, Mesh.NbTriangles, ...
/// (printed by a .geo script run with -parse_and_exit). Gmsh has no statistic for lines or
/// points: for an MSH file without point elements, lines = elements - the other six.
struct GmshCounts {
  int exit_code = -1;
  std::string output;          // everything gmsh printed, for failure messages
  std::size_t read_nodes = 0;     // "Info : N nodes" while reading (MSH only)
  std::size_t read_elements = 0;  // "Info : M elements" while reading (MSH only; includes points)
  std::size_t nodes = 0, triangles = 0, quads = 0, tets = 0, hexes = 0, prisms = 0, pyramids = 0;
  [[nodiscard]] std::size_t six_types() const { return triangles + quads + tets + hexes + prisms + pyramids; }
};
[[nodiscard]] GmshCounts gmsh_counts(const std::string& mesh_file, const TempDir& tmp);

/// `gmsh FILE -check`: how many elements Gmsh calls negative or zero volume.
struct GmshCheck {
  int exit_code = -1;
  std::string output;
  std::size_t negative = 0;  // "Element N has negative volume"
  std::size_t zero = 0;      // "Element N has zero volume"
  bool read_ok = false;      // Gmsh printed "Done reading"
};
[[nodiscard]] GmshCheck gmsh_check(const std::string& mesh_file);

/// Writes `geo` to tmp/name.geo and meshes it: `gmsh name.geo -3 <args> -o out`. Returns gmsh's
/// exit code and output.
CommandResult gmsh_mesh(const TempDir& tmp, const std::string& name, const std::string& geo,
                        const std::string& args, const std::string& out);

}  // namespace nhmd::test
