// Gmsh and meshio as independent checkers for the MSH/MEDIT tests (tests/io/msh_*, gmsh_*,
// medit_*): what Gmsh 4.8 counts when it reads files and what `gmsh -check` says about element
// signs (one gmsh run for many files: each run costs about a second here), and meshio's reading
// with volumes measured in meshio's own node order.
#pragma once
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "io_test_util.hpp"

namespace nhmd::test {

/// one_cell_of_each_type() plus four isolated nodes whose coordinates are hard to print exactly
/// (-0, denormals, DBL_MAX, 0.1+0.2, ...) and tags: cell c has "gmsh:geometrical" c+11 and
/// "gmsh:physical" c/2+1 (physical groups shared by two cells).
[[nodiscard]] MeshArrays tagged_reference_mesh();

/// What Gmsh reports after reading (Merge) one mesh file: the "N nodes" / "M elements" lines it
/// prints while reading (MSH: both; MEDIT: nodes only) and its statistics Mesh.NbNodes,
/// Mesh.NbTriangles, ... Gmsh has no statistic for lines or points: for an MSH file without
/// point elements, lines = read_elements - six_types().
struct GmshFileCounts {
  std::size_t read_nodes = 0, read_elements = 0;
  std::size_t nodes = 0, triangles = 0, quads = 0, tets = 0, hexes = 0, prisms = 0, pyramids = 0;
  [[nodiscard]] std::size_t six_types() const { return triangles + quads + tets + hexes + prisms + pyramids; }
};
struct GmshInspection {
  int exit_code = -1;
  std::string output;                 // everything gmsh printed, for failure messages
  std::vector<GmshFileCounts> files;  // one per input file, in order
  // With check: `-check` over all files merged into one model.
  std::size_t negative = 0;  // "Element N has negative volume"
  std::size_t zero = 0;      // "Element N has zero volume"
  bool checked = false;      // Gmsh printed "Done checking mesh coherence"
};
/// One gmsh run: merges the files in turn (a .geo script printing the statistics after each,
/// run with -parse_and_exit, or with -check when `check`).
[[nodiscard]] GmshInspection gmsh_inspect(const std::vector<std::string>& files, const TempDir& tmp, bool check);

/// Runs `gmsh script.geo -parse_and_exit` on `geo` written to tmp/name.geo (a model that meshes
/// and saves itself, see save_all_formats()).
CommandResult gmsh_run_geo(const TempDir& tmp, const std::string& name, const std::string& geo);

/// .geo lines that mesh the model in 3D and save it as MSH 4.1 and 2.2, ASCII and binary, to
/// `base`_41a.msh, _41b.msh, _22a.msh, _22b.msh.
[[nodiscard]] std::string save_all_formats(const std::string& base);

/// meshio's reading of one file. Volumes use meshio's own node order, which for the wedge is
/// Gmsh's (meshio/_vtk_common.py permutes VTK wedges on VTK input and output; its MSH and MEDIT
/// readers keep the file's order): (0,1,2) faces (3,4,5).
struct MeshioFile {
  bool ok = false;
  std::string error;
  std::size_t points = 0;
  std::map<std::string, std::size_t> counts;       // per meshio type
  std::map<std::string, double> min_measure;       // 3D: min signed volume; 2D: min area; line: min length
  std::map<std::string, std::vector<std::int64_t>> cell_data;  // integer cell data, block order
};
/// One python run for all files.
[[nodiscard]] std::vector<MeshioFile> meshio_read(const std::vector<std::string>& files, const TempDir& tmp,
                                                  std::string* raw_output = nullptr);

}  // namespace nhmd::test
