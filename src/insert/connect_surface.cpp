#include "insert/connect_surface.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <map>
#include <set>

#include "geometry/box_tree.hpp"
#include "geometry/intersect.hpp"
#include "geometry/overlap.hpp"
#include "mesh/nhmd.hpp"

namespace nhmd::insert {

namespace {

constexpr std::size_t kMaxEvidence = 40;

using Tri = std::array<index_t, 3>;

struct Work {
  const MeshArrays& target;
  const ToolSurface& surface;
  index_t tool_n;
  [[nodiscard]] bool is_tool(index_t w) const { return w < tool_n; }
  [[nodiscard]] const geo::Point3& point(index_t w) const {
    return w < tool_n ? surface.points[w] : target.points[w - tool_n];
  }
  [[nodiscard]] std::string name(index_t w) const {
    const geo::Point3& p = point(w);
    return fmt::format("{} {} ({}, {}, {})", is_tool(w) ? "tool node" : "target node",
                       is_tool(w) ? w : w - tool_n, p[0], p[1], p[2]);
  }
  [[nodiscard]] std::string tri(const Tri& t) const {
    return fmt::format("[{}; {}; {}]", name(t[0]), name(t[1]), name(t[2]));
  }
};

class Evidence {
 public:
  explicit Evidence(std::vector<std::string>& out) : out_(out) {}
  template <class... A>
  void add(fmt::format_string<A...> f, A&&... a) {
    ++count_;
    if (out_.size() < kMaxEvidence) out_.push_back(fmt::format(f, std::forward<A>(a)...));
  }
  void close() {
    if (count_ > out_.size()) out_.push_back(fmt::format("... {} violations in all", count_));
  }

 private:
  std::vector<std::string>& out_;
  std::size_t count_ = 0;
};

// How many next-closest tool nodes are tried as a strip triangle's apex.
constexpr std::size_t kApexCandidates = 24;

// Local validity of a strip triangle (b, a, t) on terminal edge (a, b): not degenerate, no
// fold or crossing with the kept cells on that edge, no improper contact with the tool.
class StripValidity {
 public:
  StripValidity(const Work& w, const Detection& det) : w_(w) {
    std::set<std::pair<index_t, index_t>> wanted;
    for (const TerminalEdge& e : det.terminal_edges) wanted.insert(std::minmax(e.a, e.b));
    const MeshArrays& m = w.target;
    for (index_t c = 0; c < m.num_cells(); ++c) {
      if (det.removed(c) || dimension(m.cell_types[c]) != 2) continue;
      const auto n = m.cell(c);
      std::vector<std::array<index_t, 3>> pieces;
      if (n.size() == 3) pieces.push_back({n[0], n[1], n[2]});
      else pieces = {{n[0], n[1], n[2]}, {n[0], n[2], n[3]}};
      for (std::size_t i = 0; i < n.size(); ++i) {
        const auto key = std::minmax(n[i], n[(i + 1) % n.size()]);
        if (!wanted.count(key)) continue;
        for (const auto& piece : pieces) kept_[key].push_back(simplex({w.tool_n + piece[0], w.tool_n + piece[1], w.tool_n + piece[2]}));
      }
    }
    std::vector<geo::Box3> boxes;
    for (const auto& t : w.surface.triangles) boxes.push_back(geo::bounding_box(w.point(t[0]), w.point(t[1]), w.point(t[2])));
    tool_tree_ = geo::BoxTree(boxes);
  }
  [[nodiscard]] bool valid(const TerminalEdge& e, index_t t) const {
    const geo::IdSimplex f = simplex({w_.tool_n + e.b, w_.tool_n + e.a, t});
    if (geo::collinear(f.p[0], f.p[1], f.p[2])) return false;
    auto it = kept_.find(std::minmax(e.a, e.b));
    if (it != kept_.end())
      for (const auto& k : it->second)
        if (!geo::collinear(k.p[0], k.p[1], k.p[2]) && geo::improper_intersection(f, k)) return false;
    bool ok = true;
    tool_tree_.for_each_overlap(geo::bounding_box(f.p[0], f.p[1], f.p[2]), [&](index_t i) {
      if (ok) ok = !geo::improper_intersection(f, simplex(w_.surface.triangles[i]));
    });
    return ok;
  }

 private:
  [[nodiscard]] geo::IdSimplex simplex(const std::array<index_t, 3>& ids) const {
    return {3, ids, {w_.point(ids[0]), w_.point(ids[1]), w_.point(ids[2])}};
  }
  const Work& w_;
  std::map<std::pair<index_t, index_t>, std::vector<geo::IdSimplex>> kept_;
  geo::BoxTree tool_tree_;
};

// Step 1 and 2 of the paper: strip triangles, then the fans along shortest tool paths.
void build_strip(const Work& w, const Detection& det, const ToolGraph& graph, SurfaceConnection& out,
                 Evidence& ev) {
  const auto& edges = det.terminal_edges;
  std::map<index_t, std::vector<std::size_t>> at;  // terminal node -> its terminal edges
  for (std::size_t i = 0; i < edges.size(); ++i) {
    at[edges[i].a].push_back(i);
    at[edges[i].b].push_back(i);
  }
  auto non_manifold = [&](index_t v) { return at[v].size() > 2; };
  for (const auto& [v, list] : at) out.non_manifold_nodes += list.size() > 2;

  // The apex of each strip triangle: the paper's closest tool node, unless the triangle it
  // makes is degenerate, folds over a kept cell on its edge or cuts into the tool (a tool node
  // "behind" the edge); then the next closest node that makes a valid triangle.
  const StripValidity validity(w, det);
  std::vector<index_t> tool_of(edges.size(), invalid_index);
  std::map<index_t, std::vector<std::size_t>> anchored;  // non-manifold node -> edges anchored there
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const TerminalEdge& e = edges[i];
    const bool na = non_manifold(e.a), nb = non_manifold(e.b);
    if (na || nb) {
      anchored[na && nb ? std::min(e.a, e.b) : na ? e.a : e.b].push_back(i);
      continue;
    }
    const geo::Point3 centre = geo::midpoint(w.target.points[e.a], w.target.points[e.b]);
    const index_t first = graph.closest_node(centre);
    tool_of[i] = first;
    if (validity.valid(e, first)) continue;
    for (index_t t : graph.closest_nodes(centre, kApexCandidates))
      if (validity.valid(e, t)) {
        tool_of[i] = t;
        ++out.apex_not_closest;
        break;
      }
  }
  for (const auto& [v, list] : anchored) {
    const geo::Point3& p = w.target.points[v];
    const index_t first = graph.closest_node(p);
    index_t apex = first;
    auto valid_for_all = [&](index_t t) {
      return std::all_of(list.begin(), list.end(), [&](std::size_t i) { return validity.valid(edges[i], t); });
    };
    if (!valid_for_all(first))
      for (index_t t : graph.closest_nodes(p, kApexCandidates))
        if (valid_for_all(t)) {
          apex = t;
          out.apex_not_closest += list.size();
          break;
        }
    for (std::size_t i : list) tool_of[i] = apex;
  }
  std::vector<Tri> tris;
  for (std::size_t i = 0; i < edges.size(); ++i)
    tris.push_back({w.tool_n + edges[i].b, w.tool_n + edges[i].a, tool_of[i]});
  out.strip_triangles = tris.size();

  auto fan = [&](index_t v, index_t from, index_t to) {
    const std::vector<index_t> path = graph.shortest_path(from, to);
    if (path.empty()) {
      ev.add("no path along the tool surface from {} to {} (for the strip at {})", w.name(from), w.name(to),
             w.name(w.tool_n + v));
      return;
    }
    for (std::size_t s = 0; s + 1 < path.size(); ++s) {
      tris.push_back({w.tool_n + v, path[s], path[s + 1]});
      ++out.path_triangles;
    }
  };
  for (const auto& [v, list] : at) {
    std::set<index_t> distinct;
    for (std::size_t i : list) distinct.insert(tool_of[i]);
    if (distinct.size() < 2) continue;
    if (list.size() == 2) {
      // The edge entering v (kept cell runs a -> v) first: the fan then continues both strip
      // triangles' orientation.
      std::size_t first = list[0], second = list[1];
      if (edges[first].b != v && edges[second].b == v) std::swap(first, second);
      fan(v, tool_of[first], tool_of[second]);
    } else {
      // A non-manifold node reached from another non-manifold node's closest node: join every
      // other tool node to its own closest one.
      const index_t c = graph.closest_node(w.target.points[v]);
      for (index_t t : distinct)
        if (t != c) fan(v, t, c);
    }
  }

  std::set<Tri> seen;
  for (const Tri& t : tris) {
    Tri key = t;
    std::sort(key.begin(), key.end());
    if (seen.insert(key).second)
      out.triangles.push_back(t);
    else
      ++out.duplicates_merged;
  }
}

void check_degenerate(const Work& w, const SurfaceConnection& out, Evidence& ev) {
  for (const Tri& t : out.triangles)
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || geo::collinear(w.point(t[0]), w.point(t[1]), w.point(t[2])))
      ev.add("degenerate filler triangle (collinear corners) {}", w.tri(t));
}

// Every filler edge is shared by two faces (filler or kept target cells), or is a tool edge,
// or is the side edge from a terminal node on the target's own boundary to the tool.
void check_watertight(const Work& w, const Detection& det, const ToolGraph& graph, const SurfaceConnection& out,
                      Evidence& ev) {
  std::map<std::pair<index_t, index_t>, int> uses;
  for (const Tri& t : out.triangles)
    for (int i = 0; i < 3; ++i) ++uses[std::minmax(t[i], t[(i + 1) % 3])];
  const MeshArrays& m = w.target;
  for (index_t c = 0; c < m.num_cells(); ++c) {
    if (det.removed(c) || dimension(m.cell_types[c]) != 2) continue;
    const auto nodes = m.cell(c);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      auto it = uses.find(std::minmax(w.tool_n + nodes[i], w.tool_n + nodes[(i + 1) % nodes.size()]));
      if (it != uses.end()) ++it->second;
    }
  }
  std::set<index_t> on_boundary;  // target nodes on a boundary edge of the target
  const Nhmd tm(m);
  for (EdgeId e : tm.boundary_edges())
    for (NodeId n : tm.edge_nodes(e)) on_boundary.insert(n.value);
  std::map<index_t, int> terminal_degree;
  for (const TerminalEdge& e : det.terminal_edges) {
    ++terminal_degree[e.a];
    ++terminal_degree[e.b];
  }
  for (const auto& [e, n] : uses) {
    if (n >= 2) continue;
    const auto [a, b] = e;  // a < b: a tool node comes first
    if (w.is_tool(a) && w.is_tool(b) && graph.is_edge(a, b)) continue;
    if (w.is_tool(a) && !w.is_tool(b)) {
      const index_t v = b - w.tool_n;
      if (on_boundary.count(v) && terminal_degree[v] == 1) continue;
    }
    ev.add("open filler edge (one face) off the target boundary and the tool: {} - {}", w.name(a), w.name(b));
  }
}

// No filler triangle intersects a tool triangle, a kept target cell or another filler
// triangle anywhere else than in their shared nodes.
void check_overlaps(const Work& w, const Detection& det, const SurfaceConnection& out, Evidence& ev) {
  struct Item {
    geo::IdSimplex s;
    int kind;        // 0 filler, 1 tool, 2 kept target
    index_t source;  // filler index, tool triangle, target cell
  };
  std::vector<Item> items;
  auto simplex = [&](int size, std::array<index_t, 3> ids) {
    geo::IdSimplex s{size, ids, {}};
    for (int i = 0; i < size; ++i) s.p[i] = w.point(ids[i]);
    return s;
  };
  for (std::size_t i = 0; i < out.triangles.size(); ++i) items.push_back({simplex(3, out.triangles[i]), 0, static_cast<index_t>(i)});
  const std::size_t fillers = items.size();
  for (std::size_t i = 0; i < w.surface.triangles.size(); ++i)
    items.push_back({simplex(3, w.surface.triangles[i]), 1, static_cast<index_t>(i)});
  const MeshArrays& m = w.target;
  for (index_t c = 0; c < m.num_cells(); ++c) {
    if (det.removed(c) || dimension(m.cell_types[c]) > 2) continue;
    const auto n = m.cell(c);
    auto id = [&](int i) { return w.tool_n + n[i]; };
    if (m.cell_types[c] == CellType::line) items.push_back({simplex(2, {id(0), id(1), 0}), 2, c});
    if (m.cell_types[c] == CellType::triangle) items.push_back({simplex(3, {id(0), id(1), id(2)}), 2, c});
    if (m.cell_types[c] == CellType::quadrilateral) {
      items.push_back({simplex(3, {id(0), id(1), id(2)}), 2, c});
      items.push_back({simplex(3, {id(0), id(2), id(3)}), 2, c});
    }
  }
  std::vector<geo::Box3> boxes;
  for (const Item& it : items) boxes.push_back(geo::bounding_box(std::span<const geo::Point3>(it.s.p.data(), it.s.size)));
  const geo::BoxTree tree(boxes);
  std::vector<index_t> near;
  const char* kinds[] = {"filler triangle", "tool triangle", "kept target cell"};
  for (std::size_t i = 0; i < fillers; ++i) {
    if (geo::collinear(items[i].s.p[0], items[i].s.p[1], items[i].s.p[2])) continue;  // reported already
    tree.overlapping(boxes[i], near);
    for (index_t j : near) {
      if (j < fillers && j <= i) continue;  // each filler pair once
      const Item& o = items[j];
      if (o.s.size == 3 && geo::collinear(o.s.p[0], o.s.p[1], o.s.p[2])) continue;  // degenerate: reported or input
      if (!geo::improper_intersection(items[i].s, o.s)) continue;
      ev.add("filler triangle {} {} intersects {} {} {} beyond their shared nodes", i, w.tri(out.triangles[i]),
             kinds[o.kind], o.source, o.s.size == 3 ? w.tri(o.s.ids) : w.name(o.s.ids[0]) + " - " + w.name(o.s.ids[1]));
    }
  }
}

}  // namespace

SurfaceConnection connect_surface(const MeshArrays& target, const Detection& det, const ToolSurface& surface,
                                  const ToolGraph& graph) {
  SurfaceConnection out;
  const Work w{target, surface, static_cast<index_t>(surface.points.size())};
  Evidence ev(out.failures);
  build_strip(w, det, graph, out, ev);
  check_degenerate(w, out, ev);
  check_watertight(w, det, graph, out, ev);
  check_overlaps(w, det, out, ev);
  ev.close();
  return out;
}

}  // namespace nhmd::insert
