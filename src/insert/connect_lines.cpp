#include "insert/connect_lines.hpp"

#include <fmt/format.h>

#include "geometry/overlap.hpp"

namespace nhmd::insert {

namespace {
// How many next-closest nodes are tried before giving up on a terminal node.
constexpr std::size_t kCandidates = 64;

std::string point_str(const geo::Point3& p) { return fmt::format("({}, {}, {})", p[0], p[1], p[2]); }
}  // namespace

LineConnection connect_lines(const InsertionContext& ctx, bool paper_only) {
  LineConnection out;
  const MeshArrays& target = ctx.target;
  const Detection& det = ctx.detection;
  const ToolSurface& surface = ctx.surface;
  const PolygonSurface& graph = ctx.S;
  const Nhmd& mesh = ctx.target_mesh;
  const geo::BoxTree& tree = ctx.tool_tree;

  // The segment from target node v to tool node q meets the tool surface only at q.
  auto clear_of_tool = [&](index_t v, index_t q, index_t& blocking) {
    geo::IdSimplex seg{2, {ctx.work.target(v).value, ctx.work.tool(q).value, 0}, {target.points[v], surface.points[q], {}}};
    bool ok = true;
    tree.for_each_overlap(geo::bounding_box(std::span<const geo::Point3>(seg.p.data(), 2)), [&](index_t i) {
      if (!ok) return;
      const auto& t = ctx.guard[i];  // the warped-quad rule: both triangulations of a warped quad
      const geo::IdSimplex tri{3, t, {surface.points[t[0]], surface.points[t[1]], surface.points[t[2]]}};
      if (geo::improper_intersection(seg, tri)) {
        ok = false;
        blocking = i;
      }
    });
    return ok;
  };

  std::vector<CellId> around;
  for (index_t v : det.terminal_nodes) {
    mesh.cells_around_node(NodeId(v), around);
    bool kept_line = false, removed_line = false, kept_surface = false;
    for (CellId c : around) {
      const bool removed = det.removed(TargetCell(mesh.input_cell(c)));
      const int dim = dimension(mesh.type(c));
      if (dim == 1) (removed ? removed_line : kept_line) = true;
      if (dim >= 2 && !removed) kept_surface = true;
    }
    if (!kept_line || !removed_line || kept_surface) continue;
    const geo::Point3& p = target.points[v];
    index_t q = graph.closest_node(p), blocking = invalid_index;
    if (clear_of_tool(v, q, blocking)) {
      out.lines.push_back({v, q});
      continue;
    }
    const index_t first = q, first_block = blocking;
    bool found = false;
    for (index_t c : paper_only ? std::vector<index_t>{} : graph.closest_nodes(p, kCandidates))
      if (c != first && clear_of_tool(v, c, blocking)) {
        out.lines.push_back({v, c});
        ++out.not_closest;
        found = true;
        break;
      }
    if (!found)
      out.failures.push_back(fmt::format(
          "terminal line node {} {}: the segment to its closest tool node {} {} crosses tool triangle {}{}", v,
          point_str(p), first, point_str(surface.points[first]), first_block,
          paper_only ? " (paper only: no other node tried)"
                     : fmt::format(", and so do those to the next {} closest nodes", kCandidates - 1)));
  }
  return out;
}

}  // namespace nhmd::insert
