// S'', the extraction of S' by the target's cells (paper 3.3): each terminal node of the
// removal is moved onto S' along the mean normal of its terminal faces (the faces of kept 3D
// cells that a removed cell also has, oriented out of the kept cell: into the gap; the mean is
// angle-weighted, Thurmer and Wuthrich). Directions and ray hits are taken at the input
// positions (the paper projects all nodes at once); the moves are then tried in node id order,
// each checked at the current positions of every node, so a later move re-checks the cells and
// faces of the earlier ones. Kept cells that use a moved node are modified target cells
// (origin 1 in the output). Nodes of the removal's interface that lie on no terminal face (a
// kept cell touching the hole along an edge or at a node only) do not move.
//
// Policy where the paper is silent (each counted in Extraction): the move goes to the nearest
// hit of the ray with S' within a bound (max_ray times the node's shortest terminal-face side);
// no hit: the node stays. A move is accepted only if, exactly: the node stays strictly outside
// S (ctx.inside); every kept 3D cell using it is valid over its whole extent
// (geo::whole_cell_validity) and star-shaped from its centroid (the overlap oracle's view of a
// cell, reference/overlap.hpp, and the input check's cell_not_star_shaped); its kept 2D cells
// have no three consecutive collinear corners and its lines keep a length; its S'' faces meet
// no guard triangle of S (their quads by both triangulations) and no other S'' face except in
// what they share (quads by the split rule, geo::improper_intersection). Otherwise the move is
// halved up to max_shortenings times and otherwise dropped (the node stays where it was). Beyond
// the paper, switchable: retry passes and a quality floor (ExtractionOptions).
//
// True afterwards (tests/insert/extract_test.cpp, with the oracles of reference/ on the kept
// cells): every kept cell is valid over its whole extent at ctx.target_points and no two kept
// cells overlap; S'' (the terminal faces at the moved positions) meets no guard triangle of S
// and no other S'' face except in what they share; every S'' node lies outside S.
// Not checked here (part 3, issue 14): the target's own boundary faces at a moved node (a tool
// inside the target leaves its terminal nodes inside it, where no boundary face is).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "insert/detect.hpp"
#include "insert/ids.hpp"
#include "insert/offset.hpp"

namespace nhmd::insert {

class InsertionContext;

struct ExtractionOptions {
  double max_ray = 3.0;      // bound of a move, in shortest terminal-face sides at the node
  int max_shortenings = 4;   // halvings of a move before it is dropped
  /// Beyond the paper: passes over the nodes not yet on S' after the first (id order), each
  /// trying them again farther than where they are, now that their neighbours have moved. 0:
  /// the paper's single projection.
  int retry_passes = 2;
  /// Beyond the paper: a move is also refused where it leaves a kept 3D cell on the node with a
  /// scaled Jacobian below this and below the cell's own input value (the smaller of
  /// geo::scaled_jacobian_bound, min J / max J over the whole cell, and Verdict's corner value,
  /// geo::corner_scaled_jacobian). A measurement, not a verdict (validity stays exact); 0: off.
  /// Whatever this is, a move that leaves a kept cell flatter than geo::flat_cell_floor is
  /// refused (the guard's floor: valid by the exact signs, flat in floating point).
  double min_quality = 0.1;
  bool move = true;          // false: S'' is the terminal faces where they are (no extraction)
  /// Per target node (empty: 1 for all), the share of its move it may make: the pipeline's
  /// "move less" remedy (insert_volume.cpp) for nodes of pockets the front could not fill.
  /// Negative: the "move back" remedy, the node moves away from S' (into its kept cells, which
  /// the same checks keep valid) by -move_scale of its shortest terminal-face side.
  std::vector<double> move_scale;
};

struct Extraction {
  /// S'': ctx.detection.terminal_faces (target node ids, oriented into the gap), whose nodes
  /// are at ctx.target_points.
  std::vector<TerminalFace> faces;
  std::vector<index_t> moved_nodes;         // target node ids, ascending
  std::vector<TargetCell> modified_cells;   // kept cells using a moved node, ascending
  std::size_t moves_full = 0;       // onto S'
  std::size_t moves_shortened = 0;  // part of the way (a full move would break a kept cell)
  std::size_t moves_dropped = 0;    // no direction, no hit within the bound, or no shortened move was valid
  /// Non-empty: an invariant above does not hold even with no move (e.g. an input S'' that
  /// meets S); nothing built on it is a result.
  std::vector<std::string> failures;
  [[nodiscard]] bool ok() const { return failures.empty(); }
};

/// Resets ctx.target_points to the input's positions, then moves the terminal nodes of
/// ctx.detection as above, writing ctx.target_points. Deterministic (nodes in id order).
[[nodiscard]] Extraction extract_offset(InsertionContext& ctx, const OffsetSurface& offset,
                                        const ExtractionOptions& options = {});

}  // namespace nhmd::insert
