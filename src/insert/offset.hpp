// S', the offset copy of the tool's closed surface S (paper 3.3): each node of S moved 0.5 d_m
// (d_m: the shortest side of its faces) along the normal of its faces, outward; where S' would
// cross S or itself (decided exactly), that node's distance is halved until it does not; a node
// the normal pushes into S (sharp corners: cone tips, creases) is repaired as the paper says:
// projected back onto S, the projection line extended to its second intersection with S and the
// node put in the middle of the two, or, where there is none, the line extended by 20% and the
// node put at its end (offset_repair.hpp: how that sentence is read). S' keeps S's faces (quads
// stay quads), with the same node ids. The normal is the angle-weighted mean of the faces'
// normals at the node (Thurmer and Wuthrich; a quad's at a corner is that of the corner's two
// sides); d_m is the shortest side of the node's faces; "outward" is S's orientation for a
// volume tool, and for a closed shell the side its enclosed volume is positive from.
// A node is halved if it is a node of an S' triangle that crosses S or another S' triangle, or
// is itself not strictly outside S; max_halvings per node, then a failure naming it.
//
// True when make_offset returns without failures (tests/insert/offset_test.cpp checks each):
// every S' triangle (quads by the one split rule, and the other triangulation of a warped S'
// quad) meets no triangle of S (the context's guard triangles, the warped-quad rule) and no
// other S' triangle except in the nodes and sides they share; every S' node moved lies strictly
// outside S (ctx.inside); S' is closed and oriented as S is (outward for a volume tool).
// S' is used by the removal of volume targets (detect_volume.hpp: what lies inside S' goes) and
// by the extraction (extract.hpp: terminal nodes are moved onto S'); it is not in the output.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "geometry/vec3.hpp"
#include "insert/inside.hpp"
#include "insert/polygon_surface.hpp"
#include "insert/tool_surface.hpp"

namespace nhmd::insert {

class InsertionContext;

struct OffsetOptions {
  double fraction = 0.5;  // of d_m, the paper's 0.5
  int max_halvings = 12;  // per node; still crossing after that: a failure
  /// The paper's repair of nodes pushed into S. Off: such a node is halved like a crossing one.
  bool sharp_corner_repair = true;
  /// Beyond the paper: a node whose normal n does not see each of its faces from outside
  /// (n . n_f <= 0 for the normal n_f of one of its faces at it: saddles, blades) moves
  /// fraction * d_m along a direction that does (d . n_f > 0 for each: its faces' outer kernel)
  /// where one exists, and is then checked, halved and repaired as any other. Its S' star can
  /// then miss S at every scale; along n it cannot. Off: the paper's normal for every node.
  bool kernel_direction = true;
};

struct OffsetSurface {
  /// S' positions per tool node id (the ids of ctx.surface.points); a node not on S keeps its
  /// position.
  std::vector<geo::Point3> points;
  /// S' with S's faces over `points` (ctx.S's faces, same nodes and orientation).
  PolygonSurface surface;
  /// S' as triangles (same triangles as ctx.surface, over `points`; warped quads re-evaluated).
  ToolSurface triangles;
  /// The triangles a target cell kept beside S' must not cross: guard_triangles(triangles).
  std::vector<std::array<index_t, 3>> guard;
  /// How far each tool node moved (0 off S).
  std::vector<double> distance;
  std::size_t halved_nodes = 0;   // nodes whose distance was halved at least once
  std::size_t halvings = 0;       // halvings in all
  std::size_t sharp_repairs = 0;  // nodes placed by the sharp-corner repair
  std::size_t kernel_moves = 0;   // nodes moved along a kernel direction (beyond the paper)
  /// Non-empty: no valid S' was found (each entry names the node(s) and the crossing); S' must
  /// then not be used.
  std::vector<std::string> failures;
  [[nodiscard]] bool ok() const { return failures.empty(); }
};

/// Makes S' from ctx.S (read-only). Deterministic.
[[nodiscard]] OffsetSurface make_offset(const InsertionContext& ctx, const OffsetOptions& options = {});

}  // namespace nhmd::insert
