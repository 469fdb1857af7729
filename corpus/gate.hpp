// The per-row gate of the volume-target rows (issue 13): a row whose tool lies inside its
// volume target, at least one target cell from the target's boundary, is judged on every
// listed property; a row whose tool meets or leaves the target's boundary, or comes closer
// to it than one cell, belongs to part 3 (issue 14) and carries the `pending` label until
// then (so do part 3's narrow regions, label `narrow`, whatever their clearance). This file decides, from the meshes,
// what can be decided soundly by bounding boxes, so that a row's label cannot drift from its
// geometry: see clearance().
#pragma once
#include <cstddef>
#include <string>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::corpus {

struct Clearance {
  bool tool_box_inside = false;  // the tool's bounding box lies inside the target's (closed)
  /// The reach of S': the largest 0.5 d_m over the nodes of S (the tool's 2D cells, or the
  /// boundary faces of its 3D cells; d_m: the shortest side of a node's faces, as offset.hpp
  /// defines it). S' moves each node at most that far (halving only shortens it; the
  /// sharp-corner repair puts a node between two points of S, inside the tool's box), so S'
  /// lies in the tool's box grown by this much. The paper's d_m (the shortest edge at the
  /// node) can be longer: an S' made by it may reach further than this bound.
  double offset_reach = 0;
  /// No target 3D cell with a node on the target's outer boundary (a face of one 3D cell only)
  /// has a bounding box that meets the tool's box, and the tool's box is inside the target's.
  /// For a target that fills its bounding box (every target here: boxes, rotated boxes) this
  /// proves that the tool lies inside, at least one target cell from the boundary: the rule
  /// of the gate (issue 13). Not clear proves nothing: boxes of rotated cells and of round
  /// tools overlap more than the cells do.
  bool clear = false;
  /// The same with the tool's box grown by offset_reach: then S' too is clear of the cells at
  /// the boundary, so the removal by S' cannot reach the boundary and S'' is closed. A tool
  /// that is clear while S' may not be is judged, with a NOTE: the paper's offset may open
  /// the hole to the boundary there (part 2 may need a smaller offset near the boundary).
  bool offset_clear = false;
  std::size_t boundary_cells = 0;      // target 3D cells with a node on the outer boundary
  std::size_t met_by_tool = 0;         // ... whose box meets the tool's box
  std::size_t met_by_offset = 0;       // ... whose box meets the tool's box grown by offset_reach
  std::string detail;                   // one line: the counts
};

/// The clearance of `tool` in volume target `target` (3D cells; others ignored).
[[nodiscard]] Clearance clearance(const MeshArrays& target, const MeshArrays& tool);

}  // namespace nhmd::corpus
