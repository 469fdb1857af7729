#include "support/insert_cases.hpp"

#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <functional>
#include <map>
#include <numbers>
#include <set>

#include "generators/box.hpp"
#include "geometry/intersect.hpp"
#include "geometry/overlap.hpp"
#include "support/own_inside.hpp"
#if defined(NHMD_HAVE_REFERENCE)
#include "reference/check.hpp"
#endif

namespace nhmd::test {

MeshArrays plane_grid(int n, double lo, double hi, double z0, bool triangles) {
  MeshArrays m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.points.push_back({lo + (hi - lo) * i / n, lo + (hi - lo) * j / n, z0});
  auto id = [&](int i, int j) { return static_cast<index_t>(i + (n + 1) * j); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const index_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (!triangles) {
        m.add_cell(CellType::quadrilateral, {a, b, c, d});
      } else if ((i + j) % 2 == 0) {
        m.add_cell(CellType::triangle, {a, b, c});
        m.add_cell(CellType::triangle, {a, c, d});
      } else {
        m.add_cell(CellType::triangle, {a, b, d});
        m.add_cell(CellType::triangle, {b, c, d});
      }
    }
  return m;
}

MeshArrays crossing_planes(int n) {
  MeshArrays m;
  std::map<std::array<double, 3>, index_t> ids;
  auto node = [&](std::array<double, 3> p) {
    auto [it, fresh] = ids.try_emplace(p, static_cast<index_t>(m.points.size()));
    if (fresh) m.points.push_back(p);
    return it->second;
  };
  auto c = [&](int i) { return static_cast<double>(i) / n; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.add_cell(CellType::quadrilateral, {node({c(i), c(j), 0.5}), node({c(i + 1), c(j), 0.5}),
                                           node({c(i + 1), c(j + 1), 0.5}), node({c(i), c(j + 1), 0.5})});
      m.add_cell(CellType::quadrilateral, {node({c(i), 0.5, c(j)}), node({c(i), 0.5, c(j + 1)}),
                                           node({c(i + 1), 0.5, c(j + 1)}), node({c(i + 1), 0.5, c(j)})});
    }
  return m;
}

MeshArrays line_grid(int n, int spacing) {
  MeshArrays m;
  auto id = [&](int i, int j, int k) { return static_cast<index_t>(i + (n + 1) * (j + (n + 1) * k)); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        m.points.push_back({static_cast<double>(i) / n, static_cast<double>(j) / n, static_cast<double>(k) / n});
  for (int a = 0; a <= n; a += spacing)
    for (int b = 0; b <= n; b += spacing)
      for (int t = 0; t < n; ++t) {
        m.add_cell(CellType::line, {id(t, a, b), id(t + 1, a, b)});
        m.add_cell(CellType::line, {id(a, t, b), id(a, t + 1, b)});
        m.add_cell(CellType::line, {id(a, b, t), id(a, b, t + 1)});
      }
  // Keep only the nodes the lines use, renumbered in order.
  std::vector<index_t> map(m.points.size(), invalid_index);
  MeshArrays out;
  for (index_t& v : m.connectivity) {
    if (map[v] == invalid_index) {
      map[v] = static_cast<index_t>(out.points.size());
      out.points.push_back(m.points[v]);
    }
    v = map[v];
  }
  out.cell_types = m.cell_types;
  out.offsets = m.offsets;
  out.connectivity = m.connectivity;
  return out;
}

MeshArrays uv_sphere(const std::array<double, 3>& c, double r, int stacks, int slices) {
  MeshArrays m;
  const double pi = std::numbers::pi;
  m.points.push_back({c[0], c[1], c[2] - r});
  for (int s = 1; s < stacks; ++s) {
    const double phi = -pi / 2 + pi * s / stacks;
    for (int k = 0; k < slices; ++k) {
      const double th = 2 * pi * k / slices;
      m.points.push_back({c[0] + r * std::cos(phi) * std::cos(th), c[1] + r * std::cos(phi) * std::sin(th),
                          c[2] + r * std::sin(phi)});
    }
  }
  m.points.push_back({c[0], c[1], c[2] + r});
  const index_t top = static_cast<index_t>(m.points.size() - 1);
  auto ring = [&](int s, int k) { return static_cast<index_t>(1 + (s - 1) * slices + (k % slices)); };
  for (int k = 0; k < slices; ++k) m.add_cell(CellType::triangle, {0, ring(1, k + 1), ring(1, k)});
  for (int s = 1; s + 1 < stacks; ++s)
    for (int k = 0; k < slices; ++k) {
      m.add_cell(CellType::triangle, {ring(s, k), ring(s, k + 1), ring(s + 1, k + 1)});
      m.add_cell(CellType::triangle, {ring(s, k), ring(s + 1, k + 1), ring(s + 1, k)});
    }
  for (int k = 0; k < slices; ++k) m.add_cell(CellType::triangle, {ring(stacks - 1, k), ring(stacks - 1, k + 1), top});
  return m;
}

MeshArrays hex_tool(const std::array<double, 3>& lo, const std::array<double, 3>& hi,
                    const std::array<int, 3>& cells) {
  gen::BoxSpec s;
  s.lo = lo;
  s.hi = hi;
  s.cells = cells;
  return gen::hex_box(s);
}

namespace {
using P = std::array<double, 3>;
std::array<P, 3> shrink(P a, P b, P c) {
  // Towards the centroid by 2^-16 of the size: contact at shared nodes and edges disappears,
  // a true crossing stays (for cases whose features are much larger than that).
  const P g{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
  auto s = [&](const P& p) {
    P q;
    for (int k = 0; k < 3; ++k) q[k] = g[k] + (p[k] - g[k]) * (1 - 0x1p-16);
    return q;
  };
  return {s(a), s(b), s(c)};
}
std::string pstr(const P& p) { return fmt::format("({}, {}, {})", p[0], p[1], p[2]); }
}  // namespace

std::vector<Violation> insertion_violations(const MeshArrays& target, const MeshArrays& tool, const MeshArrays& out) {
  std::vector<Violation> bad;
  const std::size_t ns = tool.num_points(), ncs = tool.num_cells();
  // 1. tool nodes and cells, bit for bit.
  if (out.num_points() < ns || out.num_cells() < ncs) return {{"tool-kept", "output smaller than the tool"}};
  if (std::memcmp(out.points.data(), tool.points.data(), ns * sizeof(P)) != 0)
    bad.push_back({"tool-kept", "tool points changed"});
  for (std::size_t c = 0; c < ncs; ++c)
    if (out.cell_types[c] != tool.cell_types[c] ||
        !std::equal(out.cell(c).begin(), out.cell(c).end(), tool.cell(c).begin(), tool.cell(c).end()))
      bad.push_back({"tool-kept", fmt::format("tool cell {} changed", c)});
  const auto& origin = out.cell_data.at("origin");
  for (std::size_t c = 0; c < out.num_cells(); ++c)
    if ((c < ncs) != (origin[c] == 2)) bad.push_back({"tool-kept", fmt::format("cell {}: origin {}", c, origin[c])});

  // 2a. No non-tool node strictly inside (or on) the tool surface.
  const OwnSurface surface = own_tool_surface(tool);
  const OwnInside inside(surface);
  for (std::size_t v = ns; v < out.num_points(); ++v)
    if (const OwnSide side = inside.side(out.points[v]); side != OwnSide::outside)
      bad.push_back({"outside", fmt::format("output node {} {} is {} the tool", v, pstr(out.points[v]), side_name(side))});

  // 2b. No filler or kept target cell overlaps a tool triangle; no filler overlaps a filler or
  // kept target cell (shrunk triangles, exact tests).
  // Tool triangles are shrunk too: both sides of every test are, so what is tested is that
  // interiors meet. A filler that is tangent to the tool along a tool edge up to the last bit
  // (a target edge passing 1e-17 beside a box edge) is no overlap, and rounding the shrunk
  // corners of one side only would report it as one.
  // A hit of the shrunk triangles is confirmed on the unshrunk ones with the exact rule of
  // geo::improper_intersection (nodes identified by their coordinates): rounding the shrunk
  // corners can make two nearly coplanar triangles that meet in one node (a filler 1e-17 off
  // the plane of its neighbour) cross. CGAL's overlap oracle (reference_check) is the
  // independent exact judge of the same property.
  std::map<P, index_t> node_id;
  auto exact = [&](const P& a, const P& b, const P& c) {
    geo::IdSimplex e{3, {}, {a, b, c}};
    for (int i = 0; i < 3; ++i)
      e.ids[i] = node_id.try_emplace(e.p[i], static_cast<index_t>(node_id.size())).first->second;
    return e;
  };
  struct Tri {
    std::array<P, 3> shrunk;
    geo::IdSimplex exact;
  };
  auto tri = [&](const P& a, const P& b, const P& c) { return Tri{shrink(a, b, c), exact(a, b, c)}; };
  std::vector<Tri> tool_tris;
  for (const auto& t : surface.triangles)
    tool_tris.push_back(tri(surface.points[t[0]], surface.points[t[1]], surface.points[t[2]]));
  std::vector<Tri> filler, kept;
  std::vector<std::array<index_t, 3>> filler_ids;
  for (std::size_t c = ncs; c < out.num_cells(); ++c) {
    const auto n = out.cell(c);
    auto p = [&](int i) { return out.points[n[i]]; };
    auto& dst = origin[c] == 3 ? filler : kept;
    if (out.cell_types[c] == CellType::triangle) {
      dst.push_back(tri(p(0), p(1), p(2)));
      if (origin[c] == 3) filler_ids.push_back({n[0], n[1], n[2]});
    }
    if (out.cell_types[c] == CellType::quadrilateral) {
      dst.push_back(tri(p(0), p(1), p(2)));
      dst.push_back(tri(p(0), p(2), p(3)));
    }
    if (out.cell_types[c] == CellType::line) {
      const P a = p(0), b = p(1);
      const P q{a[0] + (b[0] - a[0]) * 0x1p-16, a[1] + (b[1] - a[1]) * 0x1p-16, a[2] + (b[2] - a[2]) * 0x1p-16};
      const P r{b[0] + (a[0] - b[0]) * 0x1p-16, b[1] + (a[1] - b[1]) * 0x1p-16, b[2] + (a[2] - b[2]) * 0x1p-16};
      for (const auto& tt : tool_tris)
        if (const auto& t = tt.shrunk; geo::segment_intersects_triangle(q, r, t[0], t[1], t[2]))
          bad.push_back({"outside", fmt::format("line cell {} {}-{} crosses the tool", c, pstr(a), pstr(b))});
    }
  }
  for (std::size_t i = 0; i < filler.size(); ++i) {
    const auto& f = filler[i].shrunk;
    if (geo::collinear(out.points[filler_ids[i][0]], out.points[filler_ids[i][1]], out.points[filler_ids[i][2]]))
      bad.push_back({"valid", fmt::format("degenerate filler triangle {}", i)});
    const geo::Box3 fb = geo::bounding_box(f[0], f[1], f[2]);
    auto hits = [&](const Tri& o) {
      const auto& t = o.shrunk;
      return fb.overlaps(geo::bounding_box(t[0], t[1], t[2])) &&
             geo::triangles_intersect(f[0], f[1], f[2], t[0], t[1], t[2]) &&
             geo::improper_intersection(filler[i].exact, o.exact);
    };
    for (const auto& t : tool_tris)
      if (hits(t)) bad.push_back({"outside", fmt::format("filler triangle {} overlaps the tool", i)});
    for (const auto& t : kept)
      if (hits(t)) bad.push_back({"outside", fmt::format("filler triangle {} overlaps a kept target cell", i)});
    for (std::size_t j = i + 1; j < filler.size(); ++j)
      if (hits(filler[j])) bad.push_back({"outside", fmt::format("filler triangles {} and {} overlap", i, j)});
  }
  for (const auto& kt : kept)
    for (const auto& tt : tool_tris)
      if (const auto &k = kt.shrunk, &t = tt.shrunk;
          geo::bounding_box(k[0], k[1], k[2]).overlaps(geo::bounding_box(t[0], t[1], t[2])) &&
          geo::triangles_intersect(k[0], k[1], k[2], t[0], t[1], t[2]) &&
          geo::improper_intersection(kt.exact, tt.exact)) {
        bad.push_back({"outside", "a kept target cell overlaps the tool"});
        break;
      }

  // 3. Conformity: every edge of a 2D cell of O that is not a tool cell is shared by two such
  // cells, or is an edge of a tool face, or lies on the target's own boundary (an edge of T's
  // boundary, or the side edge from a node on it to a tool node), or (volume targets) is an
  // edge of a filler 3D cell.
  std::map<P, index_t> target_id;
  for (index_t v = 0; v < target.num_points(); ++v) target_id[target.points[v]] = v;
  std::map<std::pair<index_t, index_t>, int> t_uses;  // target's 2D edges
  std::map<index_t, int> t_line_uses;
  for (index_t c = 0; c < target.num_cells(); ++c) {
    const auto n = target.cell(c);
    if (dimension(target.cell_types[c]) == 3) continue;  // surface edges are those of 2D cells
    if (target.cell_types[c] == CellType::line) {
      ++t_line_uses[n[0]];
      ++t_line_uses[n[1]];
    } else {
      for (std::size_t i = 0; i < n.size(); ++i) ++t_uses[std::minmax(n[i], n[(i + 1) % n.size()])];
    }
  }
  std::set<index_t> t_boundary;
  for (const auto& [e, k] : t_uses)
    if (k == 1) t_boundary.insert({e.first, e.second});
  std::set<std::pair<index_t, index_t>> tool_edges;
  for (const auto& f : surface.faces)
    for (std::size_t i = 0; i < f.size(); ++i) tool_edges.insert(std::minmax(f[i], f[(i + 1) % f.size()]));
  auto to_target = [&](index_t v) -> index_t {
    auto it = target_id.find(out.points[v]);
    return v < ns || it == target_id.end() ? invalid_index : it->second;
  };
  std::map<std::pair<index_t, index_t>, int> o_uses;
  std::map<index_t, int> o_line_uses;
  for (std::size_t c = ncs; c < out.num_cells(); ++c) {
    const auto n = out.cell(c);
    if (dimension(out.cell_types[c]) == 3) continue;  // surface edges are those of 2D cells
    if (out.cell_types[c] == CellType::line) {
      ++o_line_uses[n[0]];
      ++o_line_uses[n[1]];
      continue;
    }
    for (std::size_t i = 0; i < n.size(); ++i) ++o_uses[std::minmax(n[i], n[(i + 1) % n.size()])];
  }
  // Volume targets: a target 2D cell (a boundary or interface face, as Gmsh writes them) that
  // the hole cut ends at the filled gap, on an edge of a filler 3D cell (on S'').
  std::set<std::pair<index_t, index_t>> filler_edges;
  for (std::size_t c = ncs; c < out.num_cells(); ++c) {
    if (origin[c] != 3 || dimension(out.cell_types[c]) != 3) continue;
    const auto n = out.cell(c);
    const CellDescriptor& d = descriptor(out.cell_types[c]);
    for (int i = 0; i < d.num_edges; ++i) filler_edges.insert(std::minmax(n[d.edges[i][0]], n[d.edges[i][1]]));
  }
  for (const auto& [e, k] : o_uses) {
    if (k >= 2) continue;
    const auto [a, b] = e;
    if (tool_edges.count(e) || filler_edges.count(e)) continue;
    const index_t ta = to_target(a), tb = to_target(b);
    if (ta != invalid_index && tb != invalid_index && t_uses.count(std::minmax(ta, tb)) &&
        t_uses.at(std::minmax(ta, tb)) == 1)
      continue;  // a boundary edge of T
    if (a < ns && tb != invalid_index && t_boundary.count(tb)) continue;  // side edge
    bad.push_back({"conforming", fmt::format("open edge {} {} - {} {}", a, pstr(out.points[a]), b, pstr(out.points[b]))});
  }
  for (const auto& [v, k] : o_line_uses) {
    if (k != 1 || v < ns) continue;
    const index_t tv = to_target(v);
    if (tv != invalid_index && t_line_uses[tv] == 1) continue;
    if (tv != invalid_index && o_uses.empty() == false) {
      bool on_surface = false;
      for (const auto& [e, kk] : o_uses) on_surface |= e.first == v || e.second == v;
      if (on_surface) continue;
    }
    bad.push_back({"conforming", fmt::format("loose line end {} {} is neither an end of the target nor a tool node", v,
                                             pstr(out.points[v]))});
  }

  // 4. Orientation (issue 19; the rule of issue 17): where the target's 2D cells are
  // consistently oriented, two 2D cells of O sharing an edge that exactly two 2D cells use
  // traverse it in opposite directions (the fillers continue the kept cells' orientation); an
  // edge of three or more 2D cells (a non-manifold line, paper Fig. 7) is exempt. Judged where
  // both cells are on the same one sheet of the target (its 2D cells connected across its
  // manifold edges; a cell is on the sheets all its target nodes are on, a tool cell on the
  // tool's): the half-planes around a crossing line are not oriented alike in pairs, so a fan
  // at a node of that line, or two fillers of different half-planes, have no right orientation.
  auto directed = [](const MeshArrays& m) {
    std::map<std::pair<index_t, index_t>, std::vector<std::pair<index_t, bool>>> use;  // edge -> (cell, a < b)
    for (index_t c = 0; c < m.num_cells(); ++c) {
      if (dimension(m.cell_types[c]) != 2) continue;
      const auto n = m.cell(c);
      for (std::size_t i = 0; i < n.size(); ++i) {
        const index_t a = n[i], b = n[(i + 1) % n.size()];
        if (a != b) use[std::minmax(a, b)].push_back({c, a < b});
      }
    }
    return use;
  };
  std::size_t target_flipped = 0;
  std::vector<index_t> parent(target.num_cells());
  for (index_t c = 0; c < parent.size(); ++c) parent[c] = c;
  std::function<index_t(index_t)> find = [&](index_t c) { return parent[c] == c ? c : parent[c] = find(parent[c]); };
  for (const auto& [e, u] : directed(target))
    if (u.size() == 2) {
      target_flipped += u[0].second == u[1].second;
      parent[find(u[0].first)] = find(u[1].first);
    }
  std::map<P, std::set<index_t>> on_sheets;  // target node (by coordinates) -> its sheets
  for (index_t c = 0; c < target.num_cells(); ++c)
    if (dimension(target.cell_types[c]) == 2)
      for (index_t v : target.cell(c)) on_sheets[target.points[v]].insert(find(c));
  auto sheets = [&](index_t c) {
    if (origin[c] == 2) return std::set<index_t>{invalid_index};  // the tool's
    std::set<index_t> s;
    bool any = false;
    for (index_t v : out.cell(c)) {
      const auto it = on_sheets.find(out.points[v]);
      if (it == on_sheets.end()) continue;
      if (!any) {
        s.insert(it->second.begin(), it->second.end());
      } else {
        std::set<index_t> keep;
        for (index_t x : s)
          if (it->second.count(x)) keep.insert(x);
        s = keep;
      }
      any = true;
    }
    return s;
  };
  if (target_flipped == 0)
    for (const auto& [e, u] : directed(out)) {
      if (u.size() != 2 || u[0].second != u[1].second) continue;
      const auto s0 = sheets(u[0].first), s1 = sheets(u[1].first);
      if (s0.size() != 1 || s0 != s1) continue;
      bad.push_back({"conforming", fmt::format("cells {} and {} (origin {} and {}) traverse edge {} {} - {} {} in the "
                                               "same direction: inconsistent orientation",
                                               u[0].first, u[1].first, origin[u[0].first], origin[u[1].first], e.first,
                                               pstr(out.points[e.first]), e.second, pstr(out.points[e.second]))});
    }
  return bad;
}

std::vector<std::string> check_insertion(const MeshArrays& target, const MeshArrays& tool, const MeshArrays& out) {
  std::vector<std::string> lines;
  for (Violation& v : insertion_violations(target, tool, out)) lines.push_back(std::move(v.text));
  return lines;
}

std::vector<std::string> reference_check(const MeshArrays& target, const MeshArrays& tool, const MeshArrays& out) {
#if defined(NHMD_HAVE_REFERENCE)
  const ref::CheckReport rep = ref::check_insertion_output(out, target, tool);
  if (!rep.passed()) return {ref::summary_text(rep)};
#else
  (void)target, (void)tool, (void)out;
#endif
  return {};
}

std::string joined(const std::vector<std::string>& lines, std::size_t max) {
  std::string s;
  for (std::size_t i = 0; i < lines.size() && i < max; ++i) s += lines[i] + "\n";
  return s;
}

}  // namespace nhmd::test
