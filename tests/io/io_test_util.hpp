// Shared helpers for the file-format tests (tests/io): a reference mesh with one positive cell of
// every type and the meshio cross-check (tests/io/meshio_volumes.py) parsed into a struct. The
// temporary folder and the command runner are the test-support library's (support/files.hpp).
#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mesh/mesh_arrays.hpp"
#include "support/files.hpp"

namespace nhmd::test {

/// Seven cells, one of each type in the paper's order (hexahedron, prism, pyramid, tetrahedron,
/// quadrilateral, triangle, line), each with its own nodes (no node shared between cells), in
/// nhmd's internal (Gmsh) node order with positive volume (3D) / counter-clockwise seen from +z
/// (2D). The reference cells are mapped by one affine map of positive determinant, so the
/// coordinates are not integers and most are not exactly representable in decimal (0.1 etc.):
/// good for bit-exact round trips. 32 nodes in all. No cell data.
[[nodiscard]] MeshArrays one_cell_of_each_type();

/// Success iff `a` and `b` hold the same points (compared bit for bit), cell types, offsets,
/// connectivity and cell data; otherwise says where they first differ.
[[nodiscard]] ::testing::AssertionResult same_mesh(const MeshArrays& a, const MeshArrays& b);

/// Signed volume of 3D cell `c` in internal order (sum of tets from the cell centroid over the
/// descriptor's outward faces, fanned from each face's first node); 0 for 2D and 1D cells.
[[nodiscard]] double signed_volume(const MeshArrays& m, std::size_t c);

/// The interpreter that has meshio (the `python3` on PATH may not).
inline constexpr const char* meshio_python = "/usr/bin/python3";

/// What tests/io/meshio_volumes.py reports about a file read by meshio.
struct MeshioBlock {
  std::string type;     // meshio's name: hexahedron, wedge, pyramid, tetra, quad, triangle, line, vertex, ...
  std::size_t count = 0;
  double min_measure = 0;  // 3D: minimum signed volume; 2D: minimum area (> 0); line: minimum length
};
struct MeshioReport {
  int exit_code = -1;
  std::string output;   // raw stdout+stderr of the script, for failure messages
  std::size_t points = 0;
  std::vector<MeshioBlock> blocks;  // in meshio's block order
  /// Integer cell data per name, concatenated over the blocks in block order.
  std::map<std::string, std::vector<std::int64_t>> cell_data;
  /// Total count per meshio type name (summed over blocks).
  [[nodiscard]] std::map<std::string, std::size_t> counts() const;
  /// Minimum of min_measure over the blocks of `type` (+inf if there are none).
  [[nodiscard]] double min_measure(const std::string& type) const;
};

/// Runs meshio_volumes.py on `file` (meshio picks the format from the extension; pass
/// `meshio_format` to force one, e.g. "gmsh"). exit_code != 0 means meshio could not read it.
[[nodiscard]] MeshioReport meshio_report(const std::string& file, const std::string& meshio_format = "");
/// The same for several files in one python run (python + meshio take ~1 s to start); the
/// format comes from each file's extension. One report per file, in order.
[[nodiscard]] std::vector<MeshioReport> meshio_reports(const std::vector<std::string>& files);

}  // namespace nhmd::test
