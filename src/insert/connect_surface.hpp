// Connection of surface targets to the tool (paper 3.2): the watertight strip. One triangle
// per terminal edge to its closest tool-surface node (the non-manifold node's closest node
// for an edge with one non-manifold node, the edge centre's otherwise); then at each terminal
// node N_i whose two neighbouring strip triangles reach tool nodes N_j != N_k, the shortest
// path N_j..N_k along tool edges and one triangle (N_i, path edge) per path edge.
// Where the closest node makes a strip triangle that is degenerate, folds over the kept cell
// on its edge or cuts into the tool (a tool node "behind" the edge, e.g. in the target's
// plane), the next closest node that makes a valid one is used (counted in apex_not_closest).
// The result is self-checked before it is returned (see SurfaceConnection::failures).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "insert/detect.hpp"
#include "insert/tool_graph.hpp"

namespace nhmd::insert {

struct SurfaceConnection {
  /// Filler triangles in "work ids": a tool node t is t, a target node v is tool_nodes + v.
  /// Oriented to continue the kept cell across each terminal edge where the kept cells are
  /// consistently oriented.
  std::vector<std::array<index_t, 3>> triangles;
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
};

[[nodiscard]] SurfaceConnection connect_surface(const MeshArrays& target, const Detection& detection,
                                                const ToolSurface& surface, const ToolGraph& graph);

}  // namespace nhmd::insert
