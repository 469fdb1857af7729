#include "insert/tool_graph.hpp"

#include <algorithm>
#include <limits>
#include <queue>
#include <cmath>
#include <set>
#include <unordered_map>

namespace nhmd::insert {

namespace {
MeshArrays original_faces(const MeshArrays& tool, const ToolSurface& surface) {
  MeshArrays f;
  f.points = tool.points;
  std::set<std::pair<index_t, std::uint8_t>> seen;
  for (std::size_t t = 0; t < surface.triangles.size(); ++t) {
    const index_t c = surface.source_cell[t];
    const std::uint8_t lf = surface.source_face[t];
    if (!seen.insert({c, lf}).second) continue;
    const auto nodes = tool.cell(c);
    const auto& d = descriptor(tool.cell_types[c]);
    const LocalFace& face = d.faces[lf];
    std::array<index_t, 4> ids{};
    for (int i = 0; i < face.size; ++i) ids[i] = nodes[face.nodes[i]];
    f.add_cell(face.size == 4 ? CellType::quadrilateral : CellType::triangle,
               std::span<const index_t>(ids.data(), face.size));
  }
  return f;
}
}  // namespace

ToolGraph::ToolGraph(const MeshArrays& tool, const ToolSurface& surface)
    : points_(tool.points), faces_(original_faces(tool, surface)), mesh_(faces_) {
  std::vector<char> used(points_.size(), 0);
  for (index_t v : faces_.connectivity) used[v] = 1;
  for (index_t v = 0; v < used.size(); ++v)
    if (used[v]) surface_nodes_.push_back(v);
  nearest_ = geo::NearestPoint(points_, surface_nodes_);
}

std::vector<index_t> ToolGraph::closest_nodes(const geo::Point3& p, std::size_t count) const {
  std::vector<std::pair<double, index_t>> d;
  d.reserve(surface_nodes_.size());
  for (index_t v : surface_nodes_) d.push_back({geo::distance2(p, points_[v]), v});
  count = std::min(count, d.size());
  std::partial_sort(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(count), d.end());
  std::vector<index_t> out;
  for (std::size_t i = 0; i < count; ++i) out.push_back(d[i].second);
  return out;
}

void ToolGraph::neighbours(index_t v, std::vector<index_t>& out) const {
  out.clear();
  for (index_t k = mesh_.cells_begin(NodeId(v)), e = mesh_.cells_end(NodeId(v)); k < e; ++k) {
    const CellId c = mesh_.cell_of_entry(mesh_.cj()[k]);
    const auto& d = descriptor(mesh_.type(c));
    for (int le = 0; le < d.num_edges; ++le) {
      const auto [a, b] = mesh_.edge_nodes({c, static_cast<std::uint8_t>(le)});
      if (a.value == v) out.push_back(b.value);
      if (b.value == v) out.push_back(a.value);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

bool ToolGraph::is_edge(index_t a, index_t b) const {
  if (a >= points_.size() || b >= points_.size()) return false;
  std::vector<EdgeId> occ;
  mesh_.edge_occurrences(NodeId(a), NodeId(b), occ);
  return !occ.empty();
}

std::vector<index_t> ToolGraph::shortest_path(index_t from, index_t to,
                                              const std::function<bool(index_t, index_t)>& allowed) const {
  if (from == to) return {from};
  constexpr double inf = std::numeric_limits<double>::infinity();
  // Sparse Dijkstra state: only the visited part of the surface is touched.
  std::unordered_map<index_t, std::pair<double, index_t>> best;       // node -> (dist, prev)
  using Item = std::pair<double, index_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  best[from] = {0.0, invalid_index};
  queue.push({0.0, from});
  std::vector<index_t> nb;
  while (!queue.empty()) {
    const auto [dist, v] = queue.top();
    queue.pop();
    if (dist > best[v].first) continue;
    if (v == to) break;
    neighbours(v, nb);
    for (index_t w : nb) {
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
