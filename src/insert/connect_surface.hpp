// Connection of surface targets to the tool (paper 3.2): the watertight strip. One triangle
// per terminal edge to its closest tool-surface node (the non-manifold node's closest node
// for an edge with one non-manifold node, the edge centre's otherwise); then at each terminal
// node N_i whose two neighbouring strip triangles reach tool nodes N_j != N_k, the shortest
// path N_j..N_k along tool edges and one triangle (N_i, path edge) per path edge.
// The jobs, one file each:
//   connect_surface.cpp  the paper's strip and fans (surface_strip.hpp: their shared state);
//   filler_guard.hpp     the exact check of every filler as it is made (kept cells, tool,
//                        earlier fillers);
//   surface_repairs.cpp  beyond the paper, where the guard rejects the paper's choice: the next
//                        closest valid apex, guarded fans, the local repair, split groups
//                        (counted: apex_not_closest, groups_split); off with paper_only;
//   surface_check.hpp    the self-check of the whole result (SurfaceConnection::failures).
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

/// The connection for the removal in ctx.detection. `paper_only`: the paper's recipe alone
/// (closest apexes, plain shortest paths, no repair); the self-check runs either way.
[[nodiscard]] SurfaceConnection connect_surface(const InsertionContext& ctx, bool paper_only = false);

}  // namespace nhmd::insert
