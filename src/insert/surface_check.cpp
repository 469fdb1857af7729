// The self-check of a surface connection (surface_check.hpp).
#include "insert/surface_check.hpp"

#include <map>

#include "geometry/box_tree.hpp"
#include "geometry/intersect.hpp"
#include "geometry/overlap.hpp"

namespace nhmd::insert {

namespace {

using Tri = std::array<WorkNode, 3>;

geo::Box3 box_of(const geo::IdSimplex& s) {
  return geo::bounding_box(std::span<const geo::Point3>(s.p.data(), static_cast<std::size_t>(s.size)));
}

std::string tri_name(const InsertionContext& ctx, const Tri& t) {
  return fmt::format("[{}; {}; {}]", ctx.name(t[0]), ctx.name(t[1]), ctx.name(t[2]));
}
std::string raw_name(const InsertionContext& ctx, const geo::IdSimplex& s) {
  auto n = [&](int i) { return ctx.name(ctx.work.from_raw(s.ids[i])); };
  return s.size == 3 ? fmt::format("[{}; {}; {}]", n(0), n(1), n(2)) : n(0) + " - " + n(1);
}
geo::IdSimplex simplex(const InsertionContext& ctx, const Tri& t) {
  return ctx.simplex(3, {t[0].value, t[1].value, t[2].value});
}

void check_degenerate(const InsertionContext& ctx, const std::vector<Tri>& made, Evidence& ev) {
  for (const Tri& t : made)
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
        geo::collinear(ctx.point(t[0]), ctx.point(t[1]), ctx.point(t[2]))) {
      ev.add("degenerate filler triangle (collinear corners) {}", tri_name(ctx, t));
      for (WorkNode w : t) ev.blame(w);
    }
}

void check_watertight(const InsertionContext& ctx, const std::vector<Tri>& made, Evidence& ev) {
  const Detection& det = ctx.detection;
  const WorkNumbering& work = ctx.work;
  std::map<std::pair<WorkNode, WorkNode>, int> uses;
  for (const Tri& t : made)
    for (int i = 0; i < 3; ++i) ++uses[std::minmax(t[i], t[(i + 1) % 3])];
  // Kept 2D target cells that have a filler edge between two target nodes as a side.
  std::vector<CellId> around;
  for (auto& [e, n] : uses) {
    if (work.is_tool(e.first) || work.is_tool(e.second)) continue;
    const index_t a = work.target_id(e.first), b = work.target_id(e.second);
    ctx.target_mesh.cells_around_node(NodeId(a), around);
    for (CellId c : around) {
      const TargetCell tc(ctx.target_mesh.input_cell(c));
      if (det.removed(tc) || dimension(ctx.target_mesh.type(c)) != 2) continue;
      const auto nodes = ctx.target.cell(tc.value);
      for (std::size_t i = 0; i < nodes.size(); ++i)
        n += std::minmax(nodes[i], nodes[(i + 1) % nodes.size()]) == std::minmax(a, b);
    }
  }
  std::map<index_t, int> terminal_degree;
  for (const TerminalEdge& e : det.terminal_edges) {
    ++terminal_degree[e.a];
    ++terminal_degree[e.b];
  }
  for (const auto& [e, n] : uses) {
    if (n >= 2) continue;
    const auto [a, b] = e;  // a < b: a tool node comes first
    if (work.is_tool(a) && work.is_tool(b) && ctx.S.is_edge(work.tool_id(a), work.tool_id(b))) continue;
    if (work.is_tool(a) && !work.is_tool(b)) {
      const index_t v = work.target_id(b);
      if (ctx.on_target_boundary(v) && terminal_degree[v] == 1) continue;
    }
    ev.add("open filler edge (one face) off the target boundary and the tool: {} - {}", ctx.name(a), ctx.name(b));
    ev.blame(a);
    ev.blame(b);
  }
}

void check_overlaps(const InsertionContext& ctx, const std::vector<Tri>& made, Evidence& ev) {
  std::vector<geo::IdSimplex> fillers;
  std::vector<geo::Box3> boxes;
  for (const Tri& t : made) {
    fillers.push_back(simplex(ctx, t));
    boxes.push_back(box_of(fillers.back()));
  }
  const geo::BoxTree tree(boxes);
  std::vector<index_t> near;
  const char* kinds[] = {"filler triangle", "tool triangle", "kept target cell",
                         "other-triangulation triangle (warped-quad rule) of a warped tool quad, guard triangle"};
  for (std::size_t i = 0; i < fillers.size(); ++i) {
    const geo::IdSimplex& f = fillers[i];
    if (geo::collinear(f.p[0], f.p[1], f.p[2])) continue;  // reported already
    auto report = [&](int kind, index_t source, const geo::IdSimplex& o) {
      if (o.size == 3 && geo::collinear(o.p[0], o.p[1], o.p[2])) return;  // degenerate: reported or input
      if (!geo::improper_intersection(f, o)) return;
      ev.add("filler triangle {} {} intersects {} {} {} beyond their shared nodes", i, tri_name(ctx, made[i]),
             kinds[kind], source, raw_name(ctx, o));
      for (WorkNode w : made[i]) ev.blame(w);
      if (kind == 0 || kind == 2) ev.blame_raw(std::span<const index_t>(o.ids.data(), static_cast<std::size_t>(o.size)));
    };
    tree.overlapping(boxes[i], near);  // each filler pair once, the later one from the earlier
    for (index_t j : near)
      if (j > i) report(0, j, fillers[j]);
    ctx.tool_tree.overlapping(boxes[i], near);
    for (index_t j : near) {  // the tool's triangles and the other triangulation of its warped quads
      const auto& t = ctx.guard[j];
      report(j < ctx.surface.triangles.size() ? 1 : 3, j, simplex(ctx, {ctx.work.tool(t[0]), ctx.work.tool(t[1]), ctx.work.tool(t[2])}));
    }
    ctx.target_tree.overlapping(boxes[i], near);
    for (index_t j : near) {
      const TargetSimplex& k = ctx.target_simplices[j];
      if (!ctx.detection.removed(k.cell)) report(2, k.cell.value, k.simplex);
    }
  }
}

}  // namespace

void check_surface_connection(const InsertionContext& ctx, const std::vector<Tri>& fillers, Evidence& ev) {
  check_degenerate(ctx, fillers, ev);
  check_watertight(ctx, fillers, ev);
  check_overlaps(ctx, fillers, ev);
}

}  // namespace nhmd::insert
