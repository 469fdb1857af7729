// The insertion context: what every step of the pipeline (paper section 3) needs, built once
// per insertion by insert_mesh and handed to each step. The tool side: its closed surface S
// with its quads (polygon_surface.hpp: closest nodes, shortest paths), S's triangle view
// (tool_surface.hpp), the inside test and a box tree over S's triangles. The target side: its NHMD (built once: the
// removal is a mask beside it, detect.hpp's Detection, so NHMD keeps its 2nnz+N+7 storage and
// is never rebuilt for a changed removal), and the kept lines and triangles near the work (quads
// by the one split rule, mesh/cell_type.hpp) in a box tree. The steps change only `detection`
// (detect, make_room) and their own results. What the connection reads of the target follows
// the hole, not the whole target: the box tree holds only the cells near the tool and the hole.
#pragma once
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/box_tree.hpp"
#include "geometry/overlap.hpp"
#include "insert/detect.hpp"
#include "insert/ids.hpp"
#include "insert/inside.hpp"
#include "insert/polygon_surface.hpp"
#include "insert/tool_surface.hpp"
#include "mesh/mesh_arrays.hpp"
#include "mesh/nhmd.hpp"

namespace nhmd::insert {

/// A line or triangle of a target cell (a quad gives two triangles), in work nodes.
struct TargetSimplex {
  geo::IdSimplex simplex;
  TargetCell cell;
};

class InsertionContext {
 public:
  /// Builds every structure. `phase(name)` is called before the tool side ("tool surface") and
  /// before the target side ("target structures"), for timing; it may be empty. Throws
  /// InputError (naming `tool_name`) if the tool has no closed, consistently oriented surface.
  InsertionContext(const MeshArrays& target, const MeshArrays& tool, const std::string& tool_name,
                   const std::function<void(std::string_view)>& phase = {});
  InsertionContext(const InsertionContext&) = delete;
  InsertionContext& operator=(const InsertionContext&) = delete;

  const MeshArrays& target;
  const MeshArrays& tool;

  // --- the tool: S and what walks it ---
  PolygonSurface S;        // the tool's closed surface, quads kept: closest node, shortest path
  ToolSurface surface;     // S as triangles (tool ids), validated closed and oriented
  InsideTest inside;       // paper 3.1
  /// What a filler or a kept target cell must not cross (guard_triangles, the warped-quad rule):
  /// surface.triangles (same indices), then the other triangulation of each warped quad.
  std::vector<std::array<index_t, 3>> guard;
  geo::BoxTree tool_tree;  // boxes of guard (ids are indices into guard)

  // --- the target ---
  WorkNumbering work;   // tool nodes and target nodes in one range (ids.hpp)
  Nhmd target_mesh;     // the target's NHMD, built once
  /// The lines and non-degenerate triangles (quads by the one split rule) of the target's 1D and
  /// 2D cells that were kept when index_work_region() last ran and whose box meets its work
  /// region, in cell order; target_tree holds their boxes. A cell removed since is masked by
  /// detection.removed(). Every filler lies in the work region (its nodes are tool nodes and
  /// nodes of removed cells), so no kept cell a filler can meet is left out.
  std::vector<TargetSimplex> target_simplices;
  geo::BoxTree target_tree;
  /// Makes target_simplices cover the current work region: the box of S and of every node of a
  /// removed cell. Rebuilds them only if the region has grown out of the one they were made for
  /// (a room round that stays inside costs one pass over the cells' removal flags). Call after
  /// detect_undesired and make_room. Returns true if it rebuilt.
  bool index_work_region();
  /// True if target node v lies on a boundary edge of the target's 2D cells (an edge that one
  /// 2D cell alone has); answered from the NHMD around v.
  [[nodiscard]] bool on_target_boundary(index_t v) const;

  /// The removal (mask) and the terminal entities; written by detect_undesired and make_room.
  Detection detection;

  /// How many times the target's NHMD was built for this insertion (1: the context's).
  [[nodiscard]] std::size_t target_nhmd_builds() const { return target_nhmd_builds_; }

  // --- positions the volume steps change (paper 3.3) ---
  /// Target node positions as the insertion sees them: the input's, with the moves of the
  /// extraction (S'', extract.hpp) once it has run; written by extract_offset only (which
  /// starts again from the input's positions each time it runs).
  std::vector<geo::Point3> target_points;
  /// Points the volume front added inside pockets (work nodes work.added(k)); written by
  /// connect_volume only (front.hpp), cleared when it starts.
  std::vector<geo::Point3> added_points;

  /// Work-node helpers.
  [[nodiscard]] const geo::Point3& point(WorkNode w) const {
    if (work.is_tool(w)) return surface.points[work.tool_id(w)];
    if (work.is_added(w)) return added_points[work.added_id(w)];
    return target_points[work.target_id(w)];
  }
  [[nodiscard]] std::string name(WorkNode w) const;
  /// The segment (size 2) or triangle (size 3) of these work nodes, with their points.
  [[nodiscard]] geo::IdSimplex simplex(int size, const std::array<index_t, 3>& raw) const;

 private:
  std::size_t target_nhmd_builds_ = 0;
  geo::Box3 indexed_region_{};  // the work region target_simplices were made for
  bool indexed_ = false;
};

}  // namespace nhmd::insert
