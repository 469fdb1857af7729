// Extraction and validation of the tool's closed triangle surface (rules in tool_surface.hpp).
#include "insert/tool_surface.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <tuple>

#include "geometry/predicates.hpp"
#include "mesh/error.hpp"
#include "mesh/nhmd.hpp"

namespace nhmd::insert {
namespace {

void add_polygon(ToolSurface& s, std::span<const index_t> n, index_t cell, std::uint8_t face) {
  auto add = [&](index_t a, index_t b, index_t c) {
    if (a == b || b == c || c == a) return;  // collapsed: bounds nothing
    s.triangles.push_back({a, b, c});
    s.source_cell.push_back(cell);
    s.source_face.push_back(face);
  };
  if (n.size() == 3) {
    add(n[0], n[1], n[2]);
  } else {  // quad: diagonal through the smallest node id
    const std::size_t m = static_cast<std::size_t>(std::min_element(n.begin(), n.end()) - n.begin());
    const index_t m0 = n[m], m1 = n[(m + 1) % 4], m2 = n[(m + 2) % 4], m3 = n[(m + 3) % 4];
    add(m0, m1, m2);
    add(m0, m2, m3);
    const bool distinct = m0 != m1 && m0 != m2 && m0 != m3 && m1 != m2 && m1 != m3 && m2 != m3;
    if (distinct && geo::orient3d(s.points[m0], s.points[m1], s.points[m2], s.points[m3]) != 0)
      s.warped_quads.push_back({m0, m1, m2, m3});
  }
}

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
  validate_arrays(tool, source);
  ToolSurface s;
  s.points = tool.points;
  const int dim = tool.dimension();
  if (dim == 3) {
    s.from_volume = true;
    const Nhmd nh(tool);
    for (const FaceId f : nh.boundary_faces()) {
      const LocalNodes ln = nh.face_nodes(f);
      std::array<index_t, 4> n{};
      for (int k = 0; k < ln.size; ++k) n[k] = ln.nodes[k].value;
      add_polygon(s, std::span<const index_t>(n.data(), ln.size), nh.input_cell(f.cell), f.local);
    }
  } else if (dim == 2) {
    for (std::size_t c = 0; c < tool.num_cells(); ++c)
      if (dimension(tool.cell_types[c]) == 2) add_polygon(s, tool.cell(c), static_cast<index_t>(c), 0);
  } else {
    throw InputError(source + ": the tool has no surface (2D) or volume (3D) cells, so it encloses nothing");
  }
  return s;
}

SurfaceDefects find_defects(const ToolSurface& s) {
  // (low node, high node, 1 if used low -> high): three per triangle, sorted, then counted.
  std::vector<std::tuple<index_t, index_t, std::uint8_t>> uses;
  uses.reserve(3 * s.triangles.size());
  for (const auto& t : s.triangles)
    for (int k = 0; k < 3; ++k) {
      const index_t u = t[k], v = t[(k + 1) % 3];
      uses.emplace_back(std::min(u, v), std::max(u, v), static_cast<std::uint8_t>(u < v));
    }
  std::sort(uses.begin(), uses.end());
  SurfaceDefects d;
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    EdgeUse e{std::get<0>(uses[i]), std::get<1>(uses[i]), 0, 0};
    for (; j < uses.size() && std::get<0>(uses[j]) == e.a && std::get<1>(uses[j]) == e.b; ++j) {
      ++e.uses;
      e.forward += std::get<2>(uses[j]);
    }
    if (e.uses % 2 != 0) d.open_edges.push_back(e);
    else if (2 * e.forward != e.uses) d.misoriented_edges.push_back(e);
    i = j;
  }
  return d;
}

void validate_tool_surface(const ToolSurface& s, const std::string& source) {
  if (s.triangles.empty()) throw InputError(source + ": the tool surface has no (non-degenerate) triangles");
  const SurfaceDefects d = find_defects(s);
  if (!d.open_edges.empty())
    throw InputError(fmt::format("{}: the tool surface is not closed: {} open edges (used by an odd number of "
                                 "triangles); {}",
                                 source, d.open_edges.size(), describe(s, d.open_edges)));
  if (!d.misoriented_edges.empty())
    throw InputError(fmt::format("{}: the tool surface is not consistently oriented: {} edges are used more often "
                                 "in one direction than in the other; {}",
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
