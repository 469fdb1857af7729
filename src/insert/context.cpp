// Builds the insertion context once (context.hpp).
#include "insert/context.hpp"

#include "geometry/intersect.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace nhmd::insert {

namespace {

const std::function<void(std::string_view)>& started(const std::function<void(std::string_view)>& phase,
                                                    std::string_view name) {
  if (phase) phase(name);
  return phase;
}

ToolSurface validated(ToolSurface s, const std::string& tool_name) {
  validate_tool_surface(s, tool_name);
  return s;
}

geo::BoxTree triangle_tree(const ToolSurface& s, const std::vector<std::array<index_t, 3>>& triangles) {
  std::vector<geo::Box3> boxes;
  boxes.reserve(triangles.size());
  for (const auto& t : triangles) boxes.push_back(geo::bounding_box(s.points[t[0]], s.points[t[1]], s.points[t[2]]));
  return geo::BoxTree(boxes);
}

geo::Box3 box_of(const geo::IdSimplex& s) {
  return geo::bounding_box(std::span<const geo::Point3>(s.p.data(), static_cast<std::size_t>(s.size)));
}

}  // namespace

InsertionContext::InsertionContext(const MeshArrays& target_mesh_arrays, const MeshArrays& tool_mesh,
                                   const std::string& tool_name, const std::function<void(std::string_view)>& phase)
    : target(target_mesh_arrays),
      tool(tool_mesh),
      S((started(phase, "tool surface"), PolygonSurface::of_tool(tool_mesh, tool_name))),
      surface(validated(S.triangles(), tool_name)),
      inside(surface),
      guard(guard_triangles(surface)),
      tool_tree(triangle_tree(surface, guard)),
      work(static_cast<index_t>(surface.points.size()), static_cast<index_t>(target_mesh_arrays.num_points())),
      target_mesh((started(phase, "target structures"), Nhmd(target_mesh_arrays))),
      target_points(target_mesh_arrays.points) {
  ++target_nhmd_builds_;
}

bool InsertionContext::index_work_region() {
  const MeshArrays& m = target;
  geo::Box3 region = geo::bounding_box(std::span<const geo::Point3>(surface.points));
  for (index_t c = 0; c < m.num_cells(); ++c)
    if (detection.removed(TargetCell(c)))
      for (index_t v : m.cell(c)) region.extend(m.points[v]);
  if (indexed_ && indexed_region_.contains(region.lo) && indexed_region_.contains(region.hi)) return false;
  indexed_ = true;
  indexed_region_ = region;
  target_simplices.clear();
  for (index_t c = 0; c < m.num_cells(); ++c) {
    const CellType t = m.cell_types[c];
    if (dimension(t) > 2 || detection.removed(TargetCell(c))) continue;
    const auto n = m.cell(c);
    geo::Box3 cb;
    for (index_t v : n) cb.extend(m.points[v]);
    if (!cb.overlaps(region)) continue;
    auto id = [&](int i) { return work.target(n[i]).value; };
    auto add = [&](int size, std::array<index_t, 3> ids) {
      const geo::IdSimplex s = simplex(size, ids);
      if (size == 3 && geo::collinear(s.p[0], s.p[1], s.p[2])) return;  // a degenerate input cell bounds nothing
      target_simplices.push_back({s, TargetCell(c)});
    };
    if (t == CellType::line) add(2, {id(0), id(1), 0});
    if (t == CellType::triangle) add(3, {id(0), id(1), id(2)});
    if (t == CellType::quadrilateral)  // by the one split rule (mesh/cell_type.hpp)
      for (const auto& q : quad_split(std::span<const index_t, 4>(n.data(), 4))) add(3, {id(q[0]), id(q[1]), id(q[2])});
  }
  std::vector<geo::Box3> boxes;
  boxes.reserve(target_simplices.size());
  for (const TargetSimplex& s : target_simplices) boxes.push_back(box_of(s.simplex));
  target_tree = geo::BoxTree(boxes);
  return true;
}

bool InsertionContext::on_target_boundary(index_t v) const {
  std::vector<EdgeId> occ;
  for (CellId c : target_mesh.node_cells(NodeId(v))) {
    if (dimension(target_mesh.type(c)) != 2) continue;
    const CellDescriptor& d = descriptor(target_mesh.type(c));
    for (int le = 0; le < d.num_edges; ++le) {
      const auto [a, b] = target_mesh.edge_nodes({c, static_cast<std::uint8_t>(le)});
      if (a.value != v && b.value != v) continue;
      target_mesh.edge_occurrences(a, b, occ);
      const auto in_2d = std::count_if(occ.begin(), occ.end(), [&](const EdgeId& o) {
        return dimension(target_mesh.type(o.cell)) == 2;
      });
      if (in_2d == 1) return true;
    }
  }
  return false;
}

std::string InsertionContext::name(WorkNode w) const {
  const geo::Point3& p = point(w);
  if (work.is_added(w)) return fmt::format("added point {} ({}, {}, {})", work.added_id(w), p[0], p[1], p[2]);
  const bool t = work.is_tool(w);
  return fmt::format("{} {} ({}, {}, {})", t ? "tool node" : "target node", t ? work.tool_id(w) : work.target_id(w),
                     p[0], p[1], p[2]);
}

geo::IdSimplex InsertionContext::simplex(int size, const std::array<index_t, 3>& raw) const {
  geo::IdSimplex s{size, raw, {}};
  for (int i = 0; i < size; ++i) s.p[i] = point(work.from_raw(raw[i]));
  return s;
}

}  // namespace nhmd::insert
