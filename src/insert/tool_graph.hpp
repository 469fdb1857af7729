// The tool surface as the connection step of paper 3.2 walks it: its original faces (quads
// not split: their diagonals are not tool edges) in an NHMD structure, the closest surface
// node to a point, and shortest paths along surface edges (Dijkstra). Deterministic: equal
// distances go to the smaller node id.
#pragma once
#include <array>
#include <functional>
#include <vector>

#include "geometry/nearest_point.hpp"
#include "insert/tool_surface.hpp"
#include "mesh/mesh_arrays.hpp"
#include "mesh/nhmd.hpp"

namespace nhmd::insert {

class ToolGraph {
 public:
  /// `surface` from build_tool_surface(tool); `tool` the mesh it came from.
  ToolGraph(const MeshArrays& tool, const ToolSurface& surface);

  /// The surface node closest to p (ties: smallest id).
  [[nodiscard]] index_t closest_node(const geo::Point3& p) const { return nearest_.nearest(p); }
  /// Surface nodes in increasing distance from p (ties: smaller id first), at most `count`.
  [[nodiscard]] std::vector<index_t> closest_nodes(const geo::Point3& p, std::size_t count) const;
  /// Shortest path from `from` to `to` along surface edges, both ends included; empty if
  /// they are not connected. Ties between equal-length paths are broken by node id.
  [[nodiscard]] std::vector<index_t> shortest_path(index_t from, index_t to) const {
    return shortest_path(from, to, [](index_t, index_t) { return true; });
  }
  /// The same over the surface edges (p, q) for which allowed(p, q) is true (p is the node
  /// the walk comes from).
  [[nodiscard]] std::vector<index_t> shortest_path(index_t from, index_t to,
                                                   const std::function<bool(index_t, index_t)>& allowed) const;
  /// True if {a, b} is an edge of a surface face.
  [[nodiscard]] bool is_edge(index_t a, index_t b) const;
  [[nodiscard]] const std::vector<index_t>& surface_nodes() const { return surface_nodes_; }
  /// The tool's points (tool ids).
  [[nodiscard]] const std::vector<geo::Point3>& points() const { return points_; }

 private:
  void neighbours(index_t v, std::vector<index_t>& out) const;
  std::vector<geo::Point3> points_;
  MeshArrays faces_;  // the surface faces, tool node ids
  Nhmd mesh_;
  std::vector<index_t> surface_nodes_;  // ascending
  geo::NearestPoint nearest_;
};

}  // namespace nhmd::insert
