// The tool's closed triangle surface (paper 3.1): the 2D cells of a surface tool, or the
// boundary faces of a volume tool (faces of 3D cells not shared by another 3D cell, outward),
// with quads split into two triangles; then validated as closed and consistently oriented.
// This is the triangle view of S (insert/polygon_surface.hpp keeps S's quads as quads), for the
// inside test, the filler guard and `nhmd inside`.
//
// Rules (README "nhmd inside"):
// - A tool with any 3D cell is a volume tool: its 2D and 1D cells are ignored. Otherwise its
//   2D cells are the surface. A tool with neither is rejected.
// - A quad (n0 n1 n2 n3) is split by the one rule of mesh/cell_type.hpp (quad_split): on the
//   diagonal through its smallest node id, rotated so that node comes first, (m0 m1 m2) and
//   (m0 m2 m3). The choice does not depend on where the quad's node list starts.
// - A quad whose four nodes are not coplanar (exact orient3d) is also kept in warped_quads:
//   the warped-quad rule (README) counts the region between its two triangulations, the tet
//   of its corners, as tool (InsideTest, detection; guard_triangles for the filler guard).
// - Triangles with a repeated node id (collapsed quads) are dropped: they bound nothing.
// - Closed means: every edge is used by an even number of triangles (2 for a manifold
//   surface; 4, 6, ... where closed sheets touch along an edge, e.g. two cubes sharing an
//   edge): what the parity inside test needs to be well defined. Consistently oriented is the
//   one orientation rule of mesh/surface_orientation.hpp (README "Orientation"): the two
//   triangles of a manifold edge traverse it in opposite directions; non-manifold edges are
//   exempt. Both hold for the boundary of any valid volume mesh, non-manifold ones included.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "geometry/vec3.hpp"
#include "mesh/index.hpp"
#include "mesh/mesh_arrays.hpp"
#include "mesh/surface_orientation.hpp"

namespace nhmd::insert {

struct ToolSurface {
  /// All points of the tool mesh, same ids (triangle corners are ids into this array).
  std::vector<geo::Point3> points;
  /// Triangles, outward for a volume tool (right-hand rule), as given for a surface tool.
  std::vector<std::array<index_t, 3>> triangles;
  /// For each triangle, the input cell (index into the tool MeshArrays) it comes from: the
  /// 2D cell, or the 3D cell whose boundary face it is.
  std::vector<index_t> source_cell;
  /// For each triangle, the local face of source_cell (0 for a 2D cell).
  std::vector<std::uint8_t> source_face;
  /// The warped quads (corners not coplanar), rotated as split: (m0 m1 m2), (m0 m2 m3) are
  /// their triangles above; the other triangulation is (m1 m2 m3), (m1 m3 m0).
  std::vector<std::array<index_t, 4>> warped_quads;
  bool from_volume = false;
};

/// An edge whose use breaks a rule: its nodes (a < b), how many triangles use it, how many of
/// those go a -> b, and the first two triangles (mesh/surface_orientation.hpp).
using EdgeUse = SurfaceEdge;

struct SurfaceDefects {
  std::vector<EdgeUse> open_edges;        // odd number of uses, ascending (a, b)
  std::vector<EdgeUse> misoriented_edges; // two triangles in the same direction, ascending
  [[nodiscard]] bool ok() const { return open_edges.empty() && misoriented_edges.empty(); }
};

/// The triangle surface of `tool` by the rules above, not validated. Throws InputError
/// (prefixed by `source`) if the tool has no 2D or 3D cell or its arrays are inconsistent.
[[nodiscard]] ToolSurface extract_tool_surface(const MeshArrays& tool, const std::string& source);

/// The edges that make `surface` not closed or not consistently oriented (judge_surface_edges
/// of mesh/surface_orientation.hpp on its triangles).
[[nodiscard]] SurfaceDefects find_defects(const ToolSurface& surface);

/// Throws InputError (prefixed by `source`) unless `surface` is closed and consistently
/// oriented. The message gives the count of bad edges and the first few with their node ids
/// and coordinates, e.g. "not closed: 56 open edges (used by an odd number of triangles),
/// first 5: 12-40 (0.1, 0.2, 0.3)-(0.4, 0.5, 0.6) used 1x, ...".
void validate_tool_surface(const ToolSurface& surface, const std::string& source);

/// extract_tool_surface + validate_tool_surface.
[[nodiscard]] ToolSurface build_tool_surface(const MeshArrays& tool, const std::string& source);

/// The triangles a cell that is not a tool cell must not cross (the warped-quad rule): the
/// surface's triangles, then the other triangulation (m1 m2 m3), (m1 m3 m0) of each warped quad.
[[nodiscard]] std::vector<std::array<index_t, 3>> guard_triangles(const ToolSurface& surface);

/// Six times the signed volume enclosed by the triangles (sum of orient determinants with
/// the origin, in double: a diagnostic, not a predicate). Positive for an outward surface.
[[nodiscard]] double signed_volume6(const ToolSurface& surface);

}  // namespace nhmd::insert
