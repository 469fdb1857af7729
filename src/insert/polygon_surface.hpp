// A closed polygon surface: S, the tool's boundary (paper 3.1-3.2), and for part 2 the surfaces
// made from it (S'' on the target side, S''' on the tool: paper 3.3). Triangles and quads are
// kept as they are (a quad's diagonal is not an edge of the surface); the triangle view that the
// inside test and the filler guard need splits quads by the one rule (mesh/cell_type.hpp
// quad_split). The graph of face sides answers the connection's queries: the closest surface
// node to a point, the next closest ones, and shortest paths along face sides (Dijkstra).
// Deterministic: equal distances go to the smaller node id.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "geometry/nearest_point.hpp"
#include "geometry/vec3.hpp"
#include "insert/tool_surface.hpp"
#include "mesh/index.hpp"
#include "mesh/mesh_arrays.hpp"

namespace nhmd::insert {

class PolygonSurface {
 public:
  /// A face: 3 or 4 node ids into points(), as oriented in its source, and where it came from
  /// (a tool's 2D cell, or a 3D cell and its local face; invalid_index when made, not read).
  struct Face {
    std::uint8_t size = 3;
    std::array<index_t, 4> nodes{};
    index_t source_cell = invalid_index;
    std::uint8_t source_face = 0;
  };

  PolygonSurface() = default;
  /// The surface of `faces` over `points` (every point keeps its id; nodes no face uses are not
  /// surface nodes). Faces whose every triangle (by the split rule) repeats a node are dropped:
  /// they bound nothing.
  PolygonSurface(std::vector<geo::Point3> points, std::vector<Face> faces);

  /// S of a tool mesh, by the rules of tool_surface.hpp (a volume tool's boundary faces from one
  /// NHMD of the tool, else its 2D cells); not validated. Throws InputError (prefixed by
  /// `source`) if the tool has no 2D or 3D cell or its arrays are inconsistent.
  [[nodiscard]] static PolygonSurface of_tool(const MeshArrays& tool, const std::string& source);

  [[nodiscard]] const std::vector<geo::Point3>& points() const { return points_; }
  [[nodiscard]] const std::vector<Face>& faces() const { return faces_; }
  [[nodiscard]] bool from_volume() const { return from_volume_; }
  /// The faces as triangles (quads by the split rule, collapsed triangles dropped), in face order,
  /// with the warped quads (four distinct nodes, not coplanar) for the warped-quad rule (README).
  [[nodiscard]] ToolSurface triangles() const;

  /// The surface node closest to p (ties: smallest id).
  [[nodiscard]] index_t closest_node(const geo::Point3& p) const { return nearest_.nearest(p); }
  /// Surface nodes in increasing distance from p (ties: smaller id first), at most `count`.
  [[nodiscard]] std::vector<index_t> closest_nodes(const geo::Point3& p, std::size_t count) const;
  /// Shortest path from `from` to `to` along face sides, both ends included; empty if they are
  /// not connected. Ties between equal-length paths are broken by node id.
  [[nodiscard]] std::vector<index_t> shortest_path(index_t from, index_t to) const {
    return shortest_path(from, to, [](index_t, index_t) { return true; });
  }
  /// The same over the sides (p, q) for which allowed(p, q) is true (p: the node the walk comes
  /// from).
  [[nodiscard]] std::vector<index_t> shortest_path(index_t from, index_t to,
                                                   const std::function<bool(index_t, index_t)>& allowed) const;
  /// True if {a, b} is a side of a face.
  [[nodiscard]] bool is_edge(index_t a, index_t b) const;
  /// The nodes joined to v by a face side, ascending.
  [[nodiscard]] std::span<const index_t> neighbours(index_t v) const {
    return {adjacent_.data() + adjacent_begin_[v], adjacent_begin_[v + 1] - adjacent_begin_[v]};
  }
  [[nodiscard]] const std::vector<index_t>& surface_nodes() const { return surface_nodes_; }

 private:
  std::vector<geo::Point3> points_;
  std::vector<Face> faces_;
  bool from_volume_ = false;
  std::vector<index_t> adjacent_begin_;  // N + 1 offsets into adjacent_
  std::vector<index_t> adjacent_;        // per node, its side neighbours ascending
  std::vector<index_t> surface_nodes_;   // ascending
  geo::NearestPoint nearest_;
};

}  // namespace nhmd::insert
