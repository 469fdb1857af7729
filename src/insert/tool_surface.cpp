// Validation of the tool's closed triangle surface (rules in tool_surface.hpp); the surface
// itself comes from PolygonSurface (polygon_surface.hpp), S with its quads kept.
#include "insert/tool_surface.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "insert/polygon_surface.hpp"
#include "mesh/error.hpp"

namespace nhmd::insert {
namespace {

std::string describe(const ToolSurface& s, const std::vector<EdgeUse>& edges) {
  constexpr std::size_t kShown = 5;
  std::string out = fmt::format("first {}:", std::min(kShown, edges.size()));
  for (std::size_t i = 0; i < edges.size() && i < kShown; ++i) {
    const EdgeUse& e = edges[i];
    const auto& p = s.points[e.a];
    const auto& q = s.points[e.b];
    out += fmt::format("{} nodes {}-{} ({}, {}, {})-({}, {}, {}) used {}x ({} as {}->{})", i ? ";" : "", e.a, e.b,
                       p[0], p[1], p[2], q[0], q[1], q[2], e.uses, e.forward, e.a, e.b);
  }
  return out;
}

}  // namespace

ToolSurface extract_tool_surface(const MeshArrays& tool, const std::string& source) {
  return PolygonSurface::of_tool(tool, source).triangles();
}

SurfaceDefects find_defects(const ToolSurface& s) {
  Polygons polys;
  polys.nodes.reserve(3 * s.triangles.size());
  polys.start.reserve(s.triangles.size() + 1);
  for (const auto& t : s.triangles) polys.add(t);
  SurfaceEdges e = judge_surface_edges(polys);
  return {std::move(e.open), std::move(e.inconsistent)};
}

void validate_tool_surface(const ToolSurface& s, const std::string& source) {
  if (s.triangles.empty()) throw InputError(source + ": the tool surface has no (non-degenerate) triangles");
  const SurfaceDefects d = find_defects(s);
  if (!d.open_edges.empty())
    throw InputError(fmt::format("{}: the tool surface is not closed: {} open edges (used by an odd number of "
                                 "triangles); {}",
                                 source, d.open_edges.size(), describe(s, d.open_edges)));
  if (!d.misoriented_edges.empty())
    throw InputError(fmt::format("{}: the tool surface is not consistently oriented: {} edges are traversed in "
                                 "the same direction by their two triangles (the two cells of a manifold edge must "
                                 "traverse it in opposite directions); {}",
                                 source, d.misoriented_edges.size(), describe(s, d.misoriented_edges)));
}

ToolSurface build_tool_surface(const MeshArrays& tool, const std::string& source) {
  ToolSurface s = extract_tool_surface(tool, source);
  validate_tool_surface(s, source);
  return s;
}

std::vector<std::array<index_t, 3>> guard_triangles(const ToolSurface& s) {
  std::vector<std::array<index_t, 3>> t = s.triangles;
  for (const auto& q : s.warped_quads) {
    t.push_back({q[1], q[2], q[3]});
    t.push_back({q[1], q[3], q[0]});
  }
  return t;
}

double signed_volume6(const ToolSurface& s) {
  double v = 0;
  for (const auto& t : s.triangles)
    v += geo::dot(s.points[t[0]], geo::cross(s.points[t[1]], s.points[t[2]]));
  return v;
}

}  // namespace nhmd::insert
