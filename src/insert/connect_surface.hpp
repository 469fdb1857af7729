// Connection of surface targets to the tool (paper 3.2): the watertight strip. One triangle
// per terminal edge to its closest tool-surface node (the non-manifold node's closest node
// for an edge with one non-manifold node, the edge centre's otherwise); then at each terminal
// node N_i whose two neighbouring strip triangles reach tool nodes N_j != N_k, the shortest
// path N_j..N_k along tool edges and one triangle (N_i, path edge) per path edge.
// Every filler triangle is checked as it is made (exact): not degenerate, and meeting no kept
// target cell, tool triangle or earlier filler beyond shared nodes. Where the paper's choice
// fails that check: a strip apex moves to the next closest valid tool node (nodes in front of
// the kept cell first), a fan takes the shortest tool path whose triangles are all valid, a
// node left without a valid fan gets a local repair (the apex of one neighbouring group moved),
// and a non-manifold node whose sheets see different parts of the tool gets one apex per edge.
// Deviations are counted (apex_not_closest, groups_split). The result is self-checked again as
// a whole before it is returned (see SurfaceConnection::failures).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "insert/context.hpp"
#include "insert/ids.hpp"

namespace nhmd::insert {

struct SurfaceConnection {
  /// Filler triangles in work nodes (ids.hpp). Oriented to continue the kept cell across each
  /// terminal edge where the kept cells are consistently oriented.
  std::vector<std::array<WorkNode, 3>> triangles;
  std::size_t strip_triangles = 0;  // one per terminal edge
  std::size_t path_triangles = 0;   // along the shortest paths
  std::size_t apex_not_closest = 0;   // strip triangles whose closest node made an invalid triangle
  std::size_t duplicates_merged = 0;  // the same triangle from two paths at a non-manifold node
  std::size_t non_manifold_nodes = 0;
  std::size_t groups_split = 0;  // non-manifold nodes whose edges could not share one apex
  /// Evidence of every violated property (empty on success): a degenerate triangle, an open
  /// edge off the target boundary and the tool, a fold or crossing with a filler, kept target
  /// or tool cell, tool nodes not connected. Capped at a few dozen lines (the count is given).
  std::vector<std::string> failures;
  /// Target nodes (ascending) where the connection failed: a terminal node without a valid
  /// fan, the ends of a terminal edge without a valid strip apex, and the target nodes of every
  /// filler or kept cell a final check flags. Empty when `failures` is.
  std::vector<index_t> stuck_nodes;
};

/// The connection for the removal in ctx.detection.
[[nodiscard]] SurfaceConnection connect_surface(const InsertionContext& ctx);

}  // namespace nhmd::insert
