// The gap of a volume insertion (paper 3.3) and the two peers that fill it instead of nhmd's
// front, for nhmd_gap_bench (bench/README.md, section "nhmd_gap_bench").
//
// The gap is the region the filler cells fill: its boundary is S'' (the terminal faces of the
// kept target cells after the extraction) and S''' (the tool's surface). It is read from an
// insertion output alone: the faces of the cells with origin 3 (filler) that are not shared by
// two filler cells, oriented out of them (out of the gap). So every method fills exactly the
// same gap, with the same boundary nodes.
//
// The peers, each the tool a user would pick instead:
//  - TetGen 1.5 through reference/tetgen_wrap (`-pYAQ`: a PLC of the boundary triangles, each
//    quad split by nhmd's one rule, mesh/cell_type.hpp quad_split; -Y keeps the boundary, no
//    Steiner point on it; the holes are region seeds whose tets are dropped); beside it, named
//    tetgen_q, the same with quality refinement (-pq1.414Y);
//  - Gmsh 4.8 through its C++ API (in the program nhmd_gap_gmsh): one discrete surface per connected shell of the boundary with
//    the boundary triangles AND quads as they are, a surface loop per shell, one volume of the
//    built-in (geo) kernel, mesh::generate(3) with Gmsh's defaults (Delaunay, optimisation on).
//    Whatever Gmsh does with the quads (pyramids, splitting) is measured, not assumed.
// The measure is the same for every method (measure()): cells per type, and for every 3D cell
// geo::scaled_jacobian_bound (src/geometry/cell_validity.hpp) and Verdict's corner scaled
// Jacobian (the first is 1 for every tet, so only the second tells tet shapes apart).
#pragma once
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::bench {

/// A region to fill: its closed boundary as triangles and quads, oriented out of the region,
/// using only the points it lists, and one point strictly inside each region that the boundary
/// encloses but that is not to be filled (inside the tool).
struct Gap {
  MeshArrays boundary;
  std::vector<std::array<double, 3>> holes;
};

/// The gap of an insertion output (cell data "origin", 3 = filler). `fill`, if given, receives
/// the filler cells themselves (nhmd's fill), over the same boundary node numbering first (the
/// boundary's nodes keep their relative order, so quad_split picks the same diagonals).
/// The holes: for each inner shell (negative enclosed volume), the centroid of a tool cell
/// (origin 2) with a face on it. Throws std::runtime_error naming what is wrong (no origin, no
/// filler cells, a face of three filler cells, an inner shell that touches no tool cell).
[[nodiscard]] Gap gap_of_insertion(const MeshArrays& output, MeshArrays* fill = nullptr);

/// A made-up gap, before the volume pipeline exists: the region between the boundary quads of
/// an n^3 hex grid of the cube [c - 2r, c + 2r]^3 and a triangle sphere (tri_sphere, centre c,
/// radius r, `subdivisions`), the sphere's centre as the hole.
[[nodiscard]] Gap nested_shells_gap(const std::array<double, 3>& c, double r, int subdivisions, int n);

/// Cells per type and the scaled Jacobian of a fill, with the checks that it fills the gap.
struct Measure {
  std::array<std::size_t, 7> cells{};  // paper order (hex, prism, pyramid, tet, ...)
  std::size_t cells_3d = 0, nodes = 0, interior_nodes = 0;  // interior: nodes not on the boundary
  /// Over the 3D cells. jr: geo::scaled_jacobian_bound, Gmsh's minJ/maxJ over the whole cell
  /// (1 for every affine cell: every tet, whatever its shape); sj: Verdict's scaled Jacobian,
  /// the least det of the three unit edge vectors at a corner, times the type's scale so that
  /// the ideal cell gives 1 (the corner tets and scales of reference/cell_tables.hpp, as `nhmd
  /// check` reports min_scaled_jacobian): a shape measure, small for a flat tet.
  double jr_min = 0, jr_mean = 0, sj_min = 0, sj_mean = 0;
  std::array<double, 7> sj_min_type{}, sj_mean_type{};  // per type (0 where none)
  std::size_t non_positive = 0;        // 3D cells with jr <= 0 (invalid somewhere)
  double volume = 0;                   // sum of the cells' volumes (faces split by quad_split)
  double gap_volume = 0;               // enclosed by the gap's boundary, the same split
  /// The gap's boundary faces as the fill meets them: a quad met by one quad face, a quad met
  /// by its two triangles (either diagonal), a triangle met by a triangle face; `unmatched`:
  /// boundary faces no cell face covers this way, `extra`: open faces of the fill that are not
  /// on the boundary. A fill of the gap has unmatched = extra = 0 and volume = gap_volume.
  std::size_t quads_as_quads = 0, quads_split = 0, triangles = 0, unmatched = 0, extra = 0;
};

/// Measures `fill` (3D cells; node i < gap.boundary.num_points() is boundary node i).
[[nodiscard]] Measure measure(const Gap& gap, const MeshArrays& fill);

/// The time of one fill: wall and CPU seconds (CPU: of the calling thread, or of the Gmsh
/// program's process), for a loaded machine where wall time mostly measures the others.
struct FillTime {
  double wall = 0, cpu = 0;
};

/// TetGen's fill (tets only). Node i < gap.boundary.num_points() is boundary node i. Throws
/// std::runtime_error if TetGen gives up. time: the PLC and the tetrahedralize call.
[[nodiscard]] MeshArrays fill_tetgen(const Gap& gap, FillTime* time = nullptr);
/// The same with TetGen's quality refinement, `-pq1.414YAQ` (radius-edge ratio <= 1.414: interior
/// Steiner points, the boundary still kept): what a user who wants good tets would run.
[[nodiscard]] MeshArrays fill_tetgen_quality(const Gap& gap, FillTime* time = nullptr);
/// TetGen with these switches (plus A for the holes, Q); the two above call it.
[[nodiscard]] MeshArrays fill_tetgen_with(const Gap& gap, FillTime* time, const std::string& switches);

/// Gmsh's fill (its 3D cells in the volume), made by the program nhmd_gap_gmsh in a process of
/// its own (bench/gap_gmsh.hpp says why; $NHMD_GAP_GMSH overrides its path). Node
/// i < gap.boundary.num_points() is boundary node i, Gmsh's added nodes follow. Throws
/// std::runtime_error if Gmsh fails or makes no 3D cell, or the gap has other than one outer
/// shell (with any inner ones). time: Gmsh's work as timed inside that program.
[[nodiscard]] MeshArrays fill_gmsh(const Gap& gap, FillTime* time = nullptr);

}  // namespace nhmd::bench
