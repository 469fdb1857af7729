// The corpus property `boundary-cells`: the boundary cells that a volume target's file carries
// beside its 3D cells (Gmsh's boundary quads and triangles, edge lines; points are dropped by
// the reader) stay consistent through an insertion. An independent check: it reads the plain
// arrays of the target and the output and the oracles' own face and edge tables
// (reference/cell_tables.hpp, header only), and shares no code with src/insert or src/mesh.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::corpus {

/// True for a volume target whose file also holds 2D or 1D cells.
[[nodiscard]] bool has_boundary_cells(const MeshArrays& target);

struct BoundaryCellVerdict {
  std::vector<std::string> violations;  // one line each, with the cell and what it breaks
  std::size_t target_cells = 0;         // 2D and 1D cells of the target
  std::size_t output_cells = 0;         // 2D and 1D cells of the output that came from the target
  std::size_t required = 0;             // target cells whose 3D cell is kept unchanged (must be kept)
};

/// Checks, on output `out` of inserting a tool into volume target `target` (`out` carries the
/// "origin" cell data: 0 target kept, 1 target modified, 2 tool, 3 filler):
///  1. every 2D (1D) cell of `out` with origin 0 or 1 has the node set of a face (an edge) of
///     a 3D cell of `out` with origin 0, 1 or 3: a boundary cell never outlives its 3D cell and
///     never bounds a tool cell alone;
///  2. every 2D or 1D cell of `target` that is a face or edge of a 3D cell of `target` found
///     unchanged in `out` (origin 0, the same coordinates bit for bit) is in `out` with origin
///     0, the same coordinates bit for bit, and the same value of every integer cell-data
///     array of `target` (gmsh:physical, gmsh:geometrical, ...): nothing is lost and the
///     physical tags are carried as cell data;
///  3. every 2D or 1D cell of `out` with origin 0 is such a target cell (the same coordinates),
///     and one with origin 1 (on a moved node) carries, for every integer cell-data array of
///     `target`, a value that `target` gives to some cell of its dimension.
/// Cells are matched by their sorted coordinates (target to output) and sorted node ids
/// (within the output).
[[nodiscard]] BoundaryCellVerdict check_boundary_cells(const MeshArrays& target, const MeshArrays& out);

}  // namespace nhmd::corpus
