// A closed polygon surface and its graph (polygon_surface.hpp).
#include "insert/polygon_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_map>

#include "geometry/predicates.hpp"
#include "mesh/error.hpp"
#include "mesh/nhmd.hpp"

namespace nhmd::insert {

namespace {

// The face's triangles by the split rule, as node ids (collapsed ones included).
template <class F>
void for_each_triangle(const PolygonSurface::Face& f, F&& add) {
  if (f.size == 3) {
    add(f.nodes[0], f.nodes[1], f.nodes[2]);
    return;
  }
  for (const auto& t : quad_split(std::span<const index_t, 4>(f.nodes.data(), 4)))
    add(f.nodes[t[0]], f.nodes[t[1]], f.nodes[t[2]]);
}

bool bounds_something(const PolygonSurface::Face& f) {
  bool any = false;
  for_each_triangle(f, [&](index_t a, index_t b, index_t c) { any = any || (a != b && b != c && c != a); });
  return any;
}

}  // namespace

PolygonSurface::PolygonSurface(std::vector<geo::Point3> points, std::vector<Face> faces) : points_(std::move(points)) {
  for (const Face& f : faces)
    if (bounds_something(f)) faces_.push_back(f);
  // Face sides, both ways, sorted and unique per node (a side of a collapsed quad that joins a
  // node to itself is left out: it shortens no path).
  std::vector<std::pair<index_t, index_t>> sides;
  for (const Face& f : faces_)
    for (int k = 0; k < f.size; ++k) {
      const index_t a = f.nodes[k], b = f.nodes[(k + 1) % f.size];
      if (a == b) continue;
      sides.emplace_back(a, b);
      sides.emplace_back(b, a);
    }
  std::sort(sides.begin(), sides.end());
  sides.erase(std::unique(sides.begin(), sides.end()), sides.end());
  adjacent_begin_.assign(points_.size() + 1, 0);
  for (const auto& [a, b] : sides) ++adjacent_begin_[a + 1];
  for (std::size_t v = 0; v < points_.size(); ++v) adjacent_begin_[v + 1] += adjacent_begin_[v];
  adjacent_.reserve(sides.size());
  for (const auto& [a, b] : sides) adjacent_.push_back(b);
  std::vector<char> used(points_.size(), 0);
  for (const Face& f : faces_)
    for (int k = 0; k < f.size; ++k) used[f.nodes[k]] = 1;
  for (index_t v = 0; v < used.size(); ++v)
    if (used[v]) surface_nodes_.push_back(v);
  nearest_ = geo::NearestPoint(points_, surface_nodes_);
}

PolygonSurface PolygonSurface::of_tool(const MeshArrays& tool, const std::string& source) {
  validate_arrays(tool, source);
  std::vector<Face> faces;
  const int dim = tool.dimension();
  if (dim == 3) {
    const Nhmd nh(tool);
    for (const FaceId f : nh.boundary_faces()) {
      const LocalNodes ln = nh.face_nodes(f);
      Face face{ln.size, {}, nh.input_cell(f.cell), f.local};
      for (int k = 0; k < ln.size; ++k) face.nodes[k] = ln.nodes[k].value;
      faces.push_back(face);
    }
  } else if (dim == 2) {
    for (std::size_t c = 0; c < tool.num_cells(); ++c) {
      if (dimension(tool.cell_types[c]) != 2) continue;
      const auto n = tool.cell(c);
      Face face{static_cast<std::uint8_t>(n.size()), {}, static_cast<index_t>(c), 0};
      std::copy(n.begin(), n.end(), face.nodes.begin());
      faces.push_back(face);
    }
  } else {
    throw InputError(source + ": the tool has no surface (2D) or volume (3D) cells, so it encloses nothing");
  }
  PolygonSurface s(tool.points, std::move(faces));
  s.from_volume_ = dim == 3;
  return s;
}

ToolSurface PolygonSurface::triangles() const {
  ToolSurface s;
  s.points = points_;
  s.from_volume = from_volume_;
  for (const Face& f : faces_)
    for_each_triangle(f, [&](index_t a, index_t b, index_t c) {
      if (a == b || b == c || c == a) return;  // collapsed: bounds nothing
      s.triangles.push_back({a, b, c});
      s.source_cell.push_back(f.source_cell);
      s.source_face.push_back(f.source_face);
    });
  // The warped-quad rule (README): a quad whose four nodes are distinct and not coplanar (exact)
  // is kept too, rotated as split (m0 m1 m2), (m0 m2 m3), so its other triangulation is known.
  for (const Face& f : faces_) {
    if (f.size != 4) continue;
    const auto split = quad_split(std::span<const index_t, 4>(f.nodes.data(), 4));
    std::array<index_t, 4> m{};
    for (int k = 0; k < 4; ++k) m[k] = f.nodes[(split[0][0] + k) % 4];
    const bool distinct = m[0] != m[1] && m[0] != m[2] && m[0] != m[3] && m[1] != m[2] && m[1] != m[3] && m[2] != m[3];
    if (distinct && geo::orient3d(points_[m[0]], points_[m[1]], points_[m[2]], points_[m[3]]) != 0)
      s.warped_quads.push_back(m);
  }
  return s;
}

std::vector<index_t> PolygonSurface::closest_nodes(const geo::Point3& p, std::size_t count) const {
  std::vector<std::pair<double, index_t>> d;
  d.reserve(surface_nodes_.size());
  for (index_t v : surface_nodes_) d.push_back({geo::distance2(p, points_[v]), v});
  count = std::min(count, d.size());
  std::partial_sort(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(count), d.end());
  std::vector<index_t> out;
  for (std::size_t i = 0; i < count; ++i) out.push_back(d[i].second);
  return out;
}

bool PolygonSurface::is_edge(index_t a, index_t b) const {
  if (a >= points_.size() || b >= points_.size()) return false;
  const auto n = neighbours(a);
  return std::binary_search(n.begin(), n.end(), b);
}

std::vector<index_t> PolygonSurface::shortest_path(index_t from, index_t to,
                                                   const std::function<bool(index_t, index_t)>& allowed) const {
  if (from == to) return {from};
  constexpr double inf = std::numeric_limits<double>::infinity();
  // Sparse Dijkstra state: only the visited part of the surface is touched.
  std::unordered_map<index_t, std::pair<double, index_t>> best;  // node -> (dist, prev)
  using Item = std::pair<double, index_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  best[from] = {0.0, invalid_index};
  queue.push({0.0, from});
  while (!queue.empty()) {
    const auto [dist, v] = queue.top();
    queue.pop();
    if (dist > best[v].first) continue;
    if (v == to) break;
    for (index_t w : neighbours(v)) {
      const double nd = dist + std::sqrt(geo::distance2(points_[v], points_[w]));
      auto it = best.find(w);
      const double old = it == best.end() ? inf : it->second.first;
      // Ties keep the smaller predecessor id, so the path does not depend on visiting order.
      if (nd < old || (nd == old && dist < nd && v < it->second.second)) {
        if (!allowed(v, w)) continue;  // tested only where it would change the answer
        best[w] = {nd, v};
        if (nd < old) queue.push({nd, w});
      }
    }
  }
  if (!best.count(to)) return {};
  std::vector<index_t> path;
  for (index_t v = to; v != invalid_index; v = best[v].second) path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace nhmd::insert
