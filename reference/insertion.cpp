// Insertion oracle (see insertion.hpp): plain C++ over the inside oracle (CGAL) and TetGen.
#include "reference/insertion.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <iterator>
#include <map>
#include <set>
#include <unordered_map>

#include "reference/faces.hpp"
#include "reference/heartbeat.hpp"
#include "reference/inside.hpp"
#include "reference/validity.hpp"
#include "reference/origin.hpp"
#include "reference/overlap.hpp"
#include "reference/tetgen_wrap.hpp"

namespace nhmd::ref {
namespace {
using P = std::array<double, 3>;

struct PointHash {
  std::size_t operator()(const P& p) const noexcept {
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for (double x : p) {
      std::uint64_t b;
      std::memcpy(&b, &x, 8);
      h = (h ^ b) * 0x100000001B3ull;
      h ^= h >> 29;
    }
    return h;
  }
};

double tet6(const P& a, const P& b, const P& c, const P& d) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
}

/// Volume enclosed by outward triangles (divergence theorem, reference point = first vertex).
double enclosed_volume(const std::vector<P>& pts, const std::vector<std::array<index_t, 3>>& tris) {
  if (tris.empty()) return 0;
  const P o = pts[tris[0][0]];
  double v = 0;
  for (const auto& t : tris) v += tet6(o, pts[t[0]], pts[t[1]], pts[t[2]]);
  return v / 6;
}

std::vector<P> sorted_coords(const MeshArrays& m, const std::array<index_t, 4>& f) {
  std::vector<P> k;
  for (index_t n : f)
    if (n != invalid_index) k.push_back(m.points[n]);
  std::sort(k.begin(), k.end());
  return k;
}

Offender face_offender(const char* kind, const std::vector<P>& pts, std::string detail) {
  Offender o;
  o.kind = kind;
  o.points = pts;
  o.detail = std::move(detail);
  return o;
}

MeshArrays only_cells(const MeshArrays& m, const std::vector<std::size_t>& cells) {
  MeshArrays s;
  s.points = m.points;
  for (std::size_t c : cells) s.add_cell(m.cell_types[c], m.cell(c));
  return s;
}

/// Marks in is_tool the output cells that are tool cells (same type, same node coordinates in
/// the same order) and reports the tool cells that have none.
void check_tool_kept(const MeshArrays& out, const MeshArrays& tool, Verdict& v,
                     const std::unordered_map<P, index_t, PointHash>& out_node, std::vector<char>& is_tool) {
  std::map<std::pair<int, std::vector<index_t>>, std::vector<std::size_t>> by_nodes;
  for (std::size_t c = 0; c < out.num_cells(); ++c) {
    std::vector<index_t> k(out.cell(c).begin(), out.cell(c).end());
    std::sort(k.begin(), k.end());
    by_nodes[{static_cast<int>(out.cell_types[c]), k}].push_back(c);
  }
  for (std::size_t c = 0; c < tool.num_cells(); ++c) {
    std::vector<index_t> mapped;
    bool all = true;
    for (index_t n : tool.cell(c)) {
      const auto it = out_node.find(tool.points[n]);
      if (it == out_node.end()) {
        all = false;
        break;
      }
      mapped.push_back(it->second);
    }
    bool found = false;
    if (all) {
      std::vector<index_t> k = mapped;
      std::sort(k.begin(), k.end());
      const auto it = by_nodes.find({static_cast<int>(tool.cell_types[c]), k});
      if (it != by_nodes.end())
        for (std::size_t oc : it->second)
          if (std::equal(mapped.begin(), mapped.end(), out.cell(oc).begin())) found = true, is_tool[oc] = 1;
    }
    if (found) continue;
    Offender o;
    o.kind = "tool_cell_missing";
    for (index_t n : tool.cell(c)) o.points.push_back(tool.points[n]);
    o.detail = fmt::format("tool {} has no output cell with the same node coordinates in the same order{}",
                           tool.typed_cell_name(c), all ? "" : " (a node's coordinates are not in the output)");
    v.add(std::move(o));
  }
}

using Edge = std::pair<P, P>;  // by coordinates, the smaller point first

Edge edge_key(const MeshArrays& m, index_t a, index_t b) {
  return m.points[a] < m.points[b] ? Edge{m.points[a], m.points[b]} : Edge{m.points[b], m.points[a]};
}

/// Edges of the cells of dimension dim, by sorted node ids, with the number of cells using each
/// (an edge repeated inside one cell is counted once) and one of those cells.
std::map<std::pair<index_t, index_t>, std::pair<int, index_t>> edge_use(const MeshArrays& m, int dim) {
  std::map<std::pair<index_t, index_t>, std::pair<int, index_t>> use;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const RefCell rc = ref_cell(m.cell_types[c]);
    if (rc.dim != dim) continue;
    const auto n = m.cell(c);
    for (const auto& e : rc.edges) {
      auto& u = use[std::minmax(n[e[0]], n[e[1]])];
      ++u.first;
      u.second = static_cast<index_t>(c);
    }
  }
  return use;
}

/// Guarantee 3, surface form: every edge of the output's 2D cells is shared by two or more of
/// them, or is a boundary edge of the target's 2D cells, or an edge of a tool cell, or bridges
/// the target's boundary to the tool: an edge of a filler cell joining a node of a target
/// boundary edge to a tool node (where the tool crosses the target's boundary, the removed
/// boundary edges give way to such an edge on each side: the target's cells are not split).
/// Coordinates compared bit for bit.
void check_surface_edges(const MeshArrays& out, const MeshArrays& target, const MeshArrays& tool, Verdict& v) {
  std::set<Edge> target_bnd, tool_edges;
  std::set<P> target_bnd_nodes, tool_nodes;
  for (const auto& [e, u] : edge_use(target, 2))
    if (u.first == 1) {
      target_bnd.insert(edge_key(target, e.first, e.second));
      target_bnd_nodes.insert(target.points[e.first]);
      target_bnd_nodes.insert(target.points[e.second]);
    }
  for (index_t n : tool.connectivity) tool_nodes.insert(tool.points[n]);
  for (std::size_t c = 0; c < tool.num_cells(); ++c) {
    const auto n = tool.cell(c);
    for (const auto& e : ref_cell(tool.cell_types[c]).edges) tool_edges.insert(edge_key(tool, n[e[0]], n[e[1]]));
  }
  const auto oit = out.cell_data.find(origin::cell_data_name);
  const std::vector<std::int64_t>* org = oit == out.cell_data.end() ? nullptr : &oit->second;
  if (!org) v.notes.push_back("no \"origin\" cell data: any open edge may bridge the target's boundary to the tool");
  std::size_t open = 0, on_target = 0, on_tool = 0, bridging = 0;
  for (const auto& [e, u] : edge_use(out, 2)) {
    if (u.first != 1) continue;
    ++open;
    const Edge k = edge_key(out, e.first, e.second);
    if (target_bnd.count(k)) {
      ++on_target;
      continue;
    }
    if (tool_edges.count(k)) {
      ++on_tool;
      continue;
    }
    const bool by_filler = !org || (*org)[u.second] == origin::filler;
    if (by_filler && ((target_bnd_nodes.count(k.first) && tool_nodes.count(k.second)) ||
                      (target_bnd_nodes.count(k.second) && tool_nodes.count(k.first)))) {
      ++bridging;
      continue;
    }
    Offender o;
    o.kind = "open_surface_edge";
    o.cells = {u.second};
    o.face = {e.first, e.second};
    o.nodes = {e.first, e.second};
    o.points = {out.points[e.first], out.points[e.second]};
    o.detail = fmt::format("edge (nodes {}) of {} is used by no other 2D cell and is neither a boundary edge of "
                           "the target nor an edge of the tool nor joins the target's boundary to the tool",
                           out.node_list({e.first, e.second}), out.typed_cell_name(u.second));
    v.add(std::move(o));
  }
  v.tallies["surface_open_edges"] = open;
  v.tallies["surface_open_edges_on_target_boundary"] = on_target;
  v.tallies["surface_open_edges_on_tool"] = on_tool;
  v.tallies["surface_open_edges_bridging"] = bridging;
}

/// The orientation rule (issue 17; README "Orientation of an insertion's output"): two 2D
/// cells sharing a manifold edge (used by exactly two 2D cells) traverse it in opposite
/// directions; an edge of three or more 2D cells (paper Fig. 7's crossing line) is exempt.
/// Judged where the target's own 2D cells keep the rule (else a note), and between two cells
/// of one sheet: the target's sheets are its 2D cells connected across its manifold edges; an
/// output cell is on the sheets that all its target nodes are on (a node of a non-manifold
/// line is on several), a tool cell on the tool's, and the edge is judged where both cells are
/// on the same one sheet. Cells on several sheets (a fan at a node of a crossing line) or on
/// different ones (fillers of two half-planes that meet on a tool edge) join sheets that the
/// target does not orient alike, so no orientation of them is right on both sides (edges
/// compared by coordinates, bit for bit). The strip and fans at every other node are judged.
struct DirectedUse {
  index_t cell;
  bool forward;  // the cell runs from the edge's smaller to its larger end
};
template <class Key, class KeyOf>
std::map<Key, std::vector<DirectedUse>> directed_edges(const MeshArrays& m, KeyOf&& key_of) {
  std::map<Key, std::vector<DirectedUse>> use;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const RefCell rc = ref_cell(m.cell_types[c]);
    if (rc.dim != 2) continue;
    const auto n = m.cell(c);
    for (const auto& e : rc.edges) {
      const index_t a = n[e[0]], b = n[e[1]];
      if (a == b) continue;
      const auto [k, forward] = key_of(a, b);
      use[k].push_back({static_cast<index_t>(c), forward});
    }
  }
  return use;
}

void check_orientation(const MeshArrays& out, const MeshArrays& target, Verdict& v) {
  const auto in_target = directed_edges<Edge>(target, [&](index_t a, index_t b) {
    return std::pair{edge_key(target, a, b), target.points[a] < target.points[b]};
  });
  if (in_target.empty()) return;
  std::size_t target_bad = 0;
  std::vector<index_t> sheet(target.num_cells());  // union-find over the target's 2D cells
  for (std::size_t c = 0; c < sheet.size(); ++c) sheet[c] = static_cast<index_t>(c);
  auto root = [&](index_t c) {
    while (sheet[c] != c) c = sheet[c] = sheet[sheet[c]];
    return c;
  };
  for (const auto& [e, uses] : in_target) {
    if (uses.size() != 2) continue;
    target_bad += uses[0].forward == uses[1].forward;
    sheet[root(uses[0].cell)] = root(uses[1].cell);
  }
  if (target_bad > 0) {
    v.notes.push_back(fmt::format("the target's 2D cells break the orientation rule on {} manifold edge(s): the "
                                  "output's orientation is not judged",
                                  target_bad));
    return;
  }
  std::map<P, std::set<index_t>> node_sheets;
  for (std::size_t c = 0; c < target.num_cells(); ++c)
    if (ref_cell(target.cell_types[c]).dim == 2)
      for (index_t n : target.cell(c)) node_sheets[target.points[n]].insert(root(static_cast<index_t>(c)));
  const auto oit = out.cell_data.find(origin::cell_data_name);
  const std::vector<std::int64_t>* org = oit == out.cell_data.end() ? nullptr : &oit->second;
  constexpr index_t tool_sheet = invalid_index;
  auto sheets_of = [&](index_t c) {
    std::set<index_t> s;
    if (org && (*org)[c] == origin::tool) return std::set<index_t>{tool_sheet};
    bool first = true;
    for (index_t n : out.cell(c)) {
      const auto it = node_sheets.find(out.points[n]);
      if (it == node_sheets.end()) continue;  // a tool node, or a moved one
      if (first) {
        s.insert(it->second.begin(), it->second.end());
      } else {
        std::set<index_t> both;
        std::set_intersection(s.begin(), s.end(), it->second.begin(), it->second.end(),
                              std::inserter(both, both.begin()));
        s = std::move(both);
      }
      first = false;
    }
    return s;
  };
  std::size_t manifold = 0, bad = 0, across = 0;
  for (const auto& [e, uses] : directed_edges<std::pair<index_t, index_t>>(out, [](index_t a, index_t b) {
         return std::pair{std::pair<index_t, index_t>{std::min(a, b), std::max(a, b)}, a < b};
       })) {
    if (uses.size() != 2) continue;
    ++manifold;
    if (uses[0].forward != uses[1].forward) continue;
    const std::set<index_t> s0 = sheets_of(uses[0].cell), s1 = sheets_of(uses[1].cell);
    if (s0.size() != 1 || s0 != s1) {
      ++across;
      continue;
    }
    ++bad;
    Offender o;
    o.kind = "surface_orientation_inconsistent";
    o.cells = {uses[0].cell, uses[1].cell};
    o.face = {e.first, e.second};
    o.nodes = {e.first, e.second};
    o.points = {out.points[e.first], out.points[e.second]};
    o.detail = fmt::format("{} {} and {} {} share edge {}-{} and traverse it in the same direction (two 2D cells on "
                           "a manifold edge must traverse it in opposite directions; the target's cells do)",
                           name(out.cell_types[uses[0].cell]), uses[0].cell, name(out.cell_types[uses[1].cell]),
                           uses[1].cell, e.first, e.second);
    v.add(std::move(o));
  }
  v.tallies["surface_orientation_manifold_edges"] = manifold;
  v.tallies["surface_orientation_inconsistent_edges"] = bad;
  v.tallies["surface_orientation_inconsistent_edges_exempt"] = across;
}

/// Guarantee 3, line form: every loose end of the output's line cells (a node used by one line
/// cell) is a loose end of the target's lines or a node of a tool cell (coordinates, bit for bit).
void check_line_ends(const MeshArrays& out, const MeshArrays& target, const MeshArrays& tool, Verdict& v) {
  auto ends = [](const MeshArrays& m) {
    std::map<index_t, std::pair<int, index_t>> deg;  // node -> (line cells, one of them)
    for (std::size_t c = 0; c < m.num_cells(); ++c)
      if (m.cell_types[c] == CellType::line) {
        const auto n = m.cell(c);
        if (n[0] == n[1]) continue;
        for (index_t i : n) {
          auto& d = deg[i];
          ++d.first;
          d.second = static_cast<index_t>(c);
        }
      }
    return deg;
  };
  std::set<P> target_ends, tool_nodes;
  for (const auto& [n, d] : ends(target))
    if (d.first == 1) target_ends.insert(target.points[n]);
  for (index_t n : tool.connectivity) tool_nodes.insert(tool.points[n]);
  std::size_t loose = 0, on_target = 0, on_tool = 0;
  for (const auto& [n, d] : ends(out)) {
    if (d.first != 1) continue;
    ++loose;
    if (target_ends.count(out.points[n])) {
      ++on_target;
      continue;
    }
    if (tool_nodes.count(out.points[n])) {
      ++on_tool;
      continue;
    }
    Offender o;
    o.kind = "loose_line_end";
    o.cells = {d.second};
    o.nodes = {n};
    o.points = {out.points[n]};
    o.detail = fmt::format("{} ends {} but is neither an end of a target line nor a tool node", out.node_name(n),
                           out.typed_cell_name(d.second));
    v.add(std::move(o));
  }
  v.tallies["line_loose_ends"] = loose;
  v.tallies["line_loose_ends_on_target"] = on_target;
  v.tallies["line_loose_ends_on_tool"] = on_tool;
}

/// Whether cell c of m has a quad face (a quad cell: itself) whose four corners are the
/// sliver's, by coordinates: the cell meets the tool across that warped quad, face to face (a
/// filler on the tool's face, as the tool's own cell on the other side), so the sliver is its
/// face's business, not an overlap; the conformity oracle judges the face's match.
bool has_quad_face_at(const MeshArrays& m, std::size_t c, const Sliver& q) {
  auto key = [](std::array<P, 4> p) {
    std::sort(p.begin(), p.end());
    return p;
  };
  const auto want = key(q.p);
  const auto nodes = m.cell(c);
  for (const RefFace& f : ref_cell(m.cell_types[c]).faces) {
    if (f.size != 4) continue;
    std::array<P, 4> p;
    for (int k = 0; k < 4; ++k) p[k] = m.points[nodes[f.n[k]]];
    if (key(p) == want) return true;
  }
  return false;
}

/// Guarantee 2, the overlap half: no output cell that is not a tool cell overlaps a tool cell
/// (the overlap oracle's rule, overlap.hpp, for cells of every dimension), nor reaches into the
/// region between the two triangulations of a warped quad of the tool's surface (the
/// warped-quad rule, inside.hpp: each sliver is tested as a tet of the tool's side; a cell with
/// that quad as one of its own faces meets the tool across it and is not tested against it).
void check_tool_overlap(const MeshArrays& out, const std::vector<char>& is_tool, const Surface& tool_surface,
                        Verdict& v) {
  MeshArrays m;
  const MeshArrays* tested = &out;
  std::vector<char> side(out.num_cells());
  for (std::size_t c = 0; c < out.num_cells(); ++c) side[c] = is_tool[c] ? 1 : 2;
  if (!tool_surface.slivers.empty()) {
    m.points = out.points;
    m.cell_types = out.cell_types;
    m.offsets = out.offsets;
    m.connectivity = out.connectivity;
    for (const Sliver& q : tool_surface.slivers) {
      const index_t b = static_cast<index_t>(m.points.size());
      for (const auto& p : q.p) m.points.push_back(p);
      if (cgal_orientation(q.p[0], q.p[1], q.p[2], q.p[3]) > 0) m.add_cell(CellType::tetrahedron, {b, b + 1, b + 2, b + 3});
      else m.add_cell(CellType::tetrahedron, {b, b + 2, b + 1, b + 3});
      side.push_back(1);
    }
    tested = &m;
  }
  for (const auto& [a, b] : overlapping_pairs(*tested, &side)) {
    const std::size_t t = side[a] == 1 ? a : b, o = side[a] == 1 ? b : a;
    if (t >= out.num_cells() && has_quad_face_at(out, o, tool_surface.slivers[t - out.num_cells()])) continue;
    Offender off;
    off.kind = "overlaps_tool";
    off.cells = {static_cast<index_t>(o)};
    for (index_t n : out.cell(o)) off.points.push_back(out.points[n]);
    if (t < out.num_cells()) {
      off.cells.push_back(static_cast<index_t>(t));
      off.detail = fmt::format("output {} (not a tool cell) overlaps the tool's {}", out.typed_cell_name(o),
                               out.typed_cell_name(t));
    } else {
      const Sliver& q = tool_surface.slivers[t - out.num_cells()];
      off.detail = fmt::format("output {} (not a tool cell) reaches between the two triangulations of the warped "
                               "tool quad ({}, {}, {})-({}, {}, {})-({}, {}, {})-({}, {}, {}) (the warped-quad rule)",
                               out.typed_cell_name(o), q.p[0][0], q.p[0][1], q.p[0][2], q.p[1][0], q.p[1][1],
                               q.p[1][2], q.p[2][0], q.p[2][1], q.p[2][2], q.p[3][0], q.p[3][1], q.p[3][2]);
    }
    v.add(std::move(off));
  }
}

/// Whether p lies strictly behind every face of 3D cell c (quads split along the diagonal
/// through the smallest node id, as the overlap oracle splits them), by CGAL's exact orientation.
bool strictly_inside_own_cell(const MeshArrays& m, std::size_t c, const P& p) {
  const auto nodes = m.cell(c);
  int sign = 0;
  auto behind = [&](index_t a, index_t b, index_t d) {
    const int o = cgal_orientation(m.points[a], m.points[b], m.points[d], p);
    if (o == 0 || (sign != 0 && o != sign)) return false;
    sign = o;
    return true;
  };
  for (const RefFace& f : ref_cell(m.cell_types[c]).faces) {
    std::array<index_t, 4> g{};
    for (int k = 0; k < f.size; ++k) g[k] = nodes[f.n[k]];
    if (f.size == 3) {
      if (!behind(g[0], g[1], g[2])) return false;
      continue;
    }
    const int k0 = static_cast<int>(std::min_element(g.begin(), g.end()) - g.begin());
    const index_t a = g[k0], b = g[(k0 + 1) % 4], d = g[(k0 + 2) % 4], e = g[(k0 + 3) % 4];
    if (!behind(a, b, d) || !behind(a, d, e)) return false;
  }
  return sign != 0;
}

void check_gap(const MeshArrays& out, Verdict& v) {
  const auto it = out.cell_data.find(origin::cell_data_name);
  if (it == out.cell_data.end()) {
    v.notes.push_back("no \"origin\" cell data: the filled gap was not checked");
    return;
  }
  // Fillers of every dimension are counted (filler triangles and lines of surface and line
  // targets too); the gap is the 3D ones.
  std::vector<std::size_t> filler;
  std::array<std::size_t, 4> by_dim{};
  for (std::size_t c = 0; c < out.num_cells(); ++c) {
    if (it->second[c] != origin::filler) continue;
    const int d = dimension(out.cell_types[c]);
    ++by_dim[static_cast<std::size_t>(d)];
    if (d == 3) filler.push_back(c);
  }
  v.tallies["filler_cells"] = by_dim[0] + by_dim[1] + by_dim[2] + by_dim[3];
  for (int d = 1; d <= 3; ++d) v.tallies[fmt::format("filler_cells.{}d", d)] = by_dim[static_cast<std::size_t>(d)];
  if (filler.empty()) {
    v.notes.push_back("no 3D filler cells: the filled gap was not checked");
    return;
  }
  const MeshArrays gap = only_cells(out, filler);
  const auto tris = triangulate(boundary_faces(gap));
  // Closed: every directed edge is matched by its reverse, once.
  std::map<std::pair<index_t, index_t>, int> edges;
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) {
      const index_t a = t[k], b = t[(k + 1) % 3];
      edges[{std::min(a, b), std::max(a, b)}] += a < b ? 1 : -1;
    }
  std::size_t open = 0;
  for (const auto& [e, n] : edges)
    if (n != 0) {
      ++open;
      v.add(face_offender("gap_boundary_open", {out.points[e.first], out.points[e.second]},
                          fmt::format("edge (nodes {}) of the filled gap's boundary is not closed",
                                      out.node_list({e.first, e.second}))));
    }
  const double filler_volume = volume_of_3d_cells(gap);
  v.measures["filler_volume"] = filler_volume;
  if (open > 0) return;
  tetgen::Plc plc;
  std::vector<index_t> remap(out.num_points(), invalid_index);
  for (const auto& t : tris) {
    std::array<index_t, 3> r;
    for (int k = 0; k < 3; ++k) {
      if (remap[t[k]] == invalid_index) {
        remap[t[k]] = static_cast<index_t>(plc.points.size());
        plc.points.push_back(out.points[t[k]]);
      }
      r[k] = remap[t[k]];
    }
    plc.triangles.push_back(r);
  }
  heartbeat("TetGen -d on the filled gap");
  const auto rep = tetgen::detect_self_intersections(plc);
  v.tallies["gap_intersecting_pairs"] = rep.intersecting_pairs;
  if (rep.intersecting_pairs > 0) {
    v.add(face_offender("gap_boundary_self_intersecting", {},
                        fmt::format("TetGen -d: {} pairs of faces of the filled gap's boundary intersect",
                                    rep.intersecting_pairs)));
    return;
  }
  // Region seeds: the centroids of filler cells, each kept only where it lies strictly inside
  // its own cell, decided exactly (strictly behind every face triangle: a rounded centroid of a
  // nearly flat cell can fall outside it, even into the tool, and TetGen would then count the
  // tool's cavity as gap). A component of the gap without a seed shows as a volume mismatch.
  std::vector<std::array<double, 4>> seeds;
  for (std::size_t c : filler) {
    if (seeds.size() >= 2000) break;
    std::array<double, 4> s{0, 0, 0, 1};
    const auto n = out.cell(c);
    for (index_t i : n)
      for (int k = 0; k < 3; ++k) s[k] += out.points[i][k] / static_cast<double>(n.size());
    if (strictly_inside_own_cell(out, c, {s[0], s[1], s[2]})) seeds.push_back(s);
  }
  try {
    const double tv = tetgen::region_volume(plc, "pQAYM", seeds, 1);
    v.measures["gap_tetgen_volume"] = tv;
    if (std::abs(tv - filler_volume) > 1e-9 * std::max(std::abs(filler_volume), 1e-300))
      v.add(face_offender("gap_volume_mismatch", {},
                          fmt::format("TetGen's gap volume {} differs from the filler cells' volume {}", tv,
                                      filler_volume)));
  } catch (const std::exception& e) {
    v.add(face_offender("gap_tetgen_failed", {}, e.what()));
  }
}
}  // namespace

double volume_of_3d_cells(const MeshArrays& m) {
  double v = 0;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const RefCell rc = ref_cell(m.cell_types[c]);
    if (rc.dim != 3) continue;
    const auto n = m.cell(c);
    const P& o = m.points[n[0]];
    for (const RefFace& f : rc.faces) {
      if (f.size == 3) {
        v += tet6(o, m.points[n[f.n[0]]], m.points[n[f.n[1]]], m.points[n[f.n[2]]]);
        continue;
      }
      const std::array<index_t, 4> ids{n[f.n[0]], n[f.n[1]], n[f.n[2]], n[f.n[3]]};
      for (const auto& t : quad_split(ids)) v += tet6(o, m.points[ids[t[0]]], m.points[ids[t[1]]], m.points[ids[t[2]]]);
    }
  }
  return v / 6;
}

Verdict check_insertion(const MeshArrays& out, const MeshArrays& target, const MeshArrays& tool,
                        std::size_t max_offenders) {
  Verdict v;
  v.max_offenders = max_offenders;
  v.oracle = "insertion";
  std::unordered_map<P, index_t, PointHash> out_node;
  for (std::size_t i = 0; i < out.num_points(); ++i) out_node.emplace(out.points[i], static_cast<index_t>(i));
  std::vector<char> is_tool(out.num_cells(), 0);
  heartbeat("tool kept");
  check_tool_kept(out, tool, v, out_node, is_tool);
  const Surface surface = tool_surface(tool);
  heartbeat("tool overlap");
  check_tool_overlap(out, is_tool, surface, v);

  // Nodes strictly inside the tool (by the warped-quad rule too).
  const CgalInside inside(surface);
  std::unordered_map<P, char, PointHash> tool_pts;
  for (const auto& p : tool.points) tool_pts.emplace(p, 1);
  std::vector<char> used(out.num_points(), 0);
  for (index_t n : out.connectivity) used[n] = 1;
  for (std::size_t i = 0; i < out.num_points(); ++i) {
    heartbeat("nodes inside the tool", i, out.num_points());
    if (!used[i] || tool_pts.count(out.points[i])) continue;
    if (inside.side(out.points[i]) != Side::inside) continue;
    Offender o;
    o.kind = "node_inside_tool";
    o.nodes = {static_cast<index_t>(i)};
    o.points = {out.points[i]};
    o.detail = fmt::format("output {} is not a tool node and lies strictly inside the tool", out.node_name(i));
    v.add(std::move(o));
  }

  // Boundary: O's = T's (+ the tool shell when the tool is a surface in a volume target).
  const bool tool_is_volume = tool.dimension() == 3;
  heartbeat("boundary and volume balance");
  if (target.dimension() == 3) {
    std::map<std::vector<P>, int> balance;
    for (const auto& f : boundary_faces(out)) ++balance[sorted_coords(out, f)];
    for (const auto& f : boundary_faces(target)) --balance[sorted_coords(target, f)];
    if (!tool_is_volume)
      for (std::size_t c = 0; c < tool.num_cells(); ++c)
        if (dimension(tool.cell_types[c]) == 2) {
          const auto n = tool.cell(c);
          --balance[sorted_coords(tool, {n[0], n[1], n[2], n.size() == 4 ? n[3] : invalid_index})];
        }
    for (const auto& [k, n] : balance) {
      if (n > 0)
        v.add(face_offender("unexpected_boundary_face", k,
                            "a boundary face of the output is neither on the target's boundary nor a tool face"));
      else if (n < 0)
        v.add(face_offender("missing_boundary_face", k,
                            "a boundary face of the target (or a tool shell face) is not on the output's boundary"));
    }
    // Volume balance.
    const double vo = volume_of_3d_cells(out), vt = volume_of_3d_cells(target);
    const double vs = tool_is_volume ? 0.0 : std::abs(enclosed_volume(surface.points, surface.triangles));
    v.measures["volume_output"] = vo;
    v.measures["volume_target"] = vt;
    v.measures["volume_expected"] = vt - vs;
    if (std::abs(vo - (vt - vs)) > 1e-9 * std::max(std::abs(vt), 1e-300))
      v.add(face_offender("volume_mismatch", {},
                          fmt::format("output volume {} but target volume {} minus enclosed tool volume {} = {}", vo,
                                      vt, vs, vt - vs)));
  } else if (target.dimension() == 2) {
    check_surface_edges(out, target, tool, v);
  } else if (target.dimension() == 1) {
    check_line_ends(out, target, tool, v);
  }
  check_orientation(out, target, v);
  check_gap(out, v);
  return v;
}

}  // namespace nhmd::ref
