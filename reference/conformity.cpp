// Conformity oracle (see conformity.hpp). One CGAL translation unit: exact Epick predicates
// and a uniform node grid for the hanging-node search.
#include "reference/conformity.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <set>
#include <unordered_map>

#include "reference/faces.hpp"
#include "reference/heartbeat.hpp"
#include "reference/isolated_nodes.hpp"

namespace nhmd::ref {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;

P3 pt(const std::array<double, 3>& p) { return {p[0], p[1], p[2]}; }

Offender with_nodes(const MeshArrays& m, std::string kind, std::vector<index_t> cells, std::vector<index_t> nodes,
                    std::string detail) {
  Offender o;
  o.kind = std::move(kind);
  o.cells = std::move(cells);
  for (index_t n : nodes) o.points.push_back(m.points[n]);
  o.nodes = std::move(nodes);
  o.detail = std::move(detail);
  return o;
}

std::vector<index_t> face_vec(const std::array<index_t, 4>& f) {
  std::vector<index_t> v(f.begin(), f.end());
  if (v.back() == invalid_index) v.pop_back();
  return v;
}

void check_faces(const MeshArrays& m, const FaceGroups& g, Verdict& v) {
  std::size_t boundary = 0, interior = 0, faces_of_invalid = 0;
  // A cell with a corner tet that is not positive (exact): the validity oracle's violation. Two
  // cells that list a shared face the same way because one of them is inverted are not counted
  // here again (tally same_orientation_faces_of_invalid_cells).
  auto inverted = [&](index_t c) {
    const RefCell rc = ref_cell(m.cell_types[c]);
    const auto n = m.cell(c);
    for (const CornerTet& ct : rc.corners)
      if (CGAL::orientation(pt(m.points[n[ct[0]]]), pt(m.points[n[ct[1]]]), pt(m.points[n[ct[2]]]),
                            pt(m.points[n[ct[3]]])) != CGAL::POSITIVE)
        return true;
    return false;
  };
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> open_tris;  // hash -> group ids
  auto tri_hash = [](index_t a, index_t b, index_t c) {
    return (static_cast<std::uint64_t>(a) * 0x9E3779B97F4A7C15ull) ^ (static_cast<std::uint64_t>(b) * 0xC2B2AE3D27D4EB4Full) ^
           (static_cast<std::uint64_t>(c) * 0x165667B19E3779F9ull);
  };
  std::vector<std::size_t> open_quads;
  for (std::size_t gi = 0; gi < g.num_groups(); ++gi) {
    const std::size_t b = g.start[gi], e = g.start[gi + 1];
    const FaceRef& f0 = g.faces[b];
    if (e - b == 1) {
      ++boundary;
      if (f0.size == 3) open_tris[tri_hash(f0.key[0], f0.key[1], f0.key[2])].push_back(gi);
      else open_quads.push_back(gi);
      continue;
    }
    ++interior;
    std::vector<index_t> cells;
    for (std::size_t i = b; i < e; ++i) cells.push_back(g.faces[i].cell);
    const auto n0 = face_nodes(m, f0);
    if (e - b > 2) {
      Offender o = with_nodes(m, "face_shared_by_more_than_two", cells, face_vec(n0),
                              fmt::format("face (nodes {}) is shared by {} cells", m.node_list(face_vec(n0)), e - b));
      o.face = face_vec(n0);
      v.add(std::move(o));
      continue;
    }
    const auto n1 = face_nodes(m, g.faces[b + 1]);
    if (!opposite_orientation(n0, n1, f0.size) && (inverted(cells[0]) || inverted(cells[1]))) {
      ++faces_of_invalid;  // the validity oracle names the cell: one bad cell is one violation
    } else if (!opposite_orientation(n0, n1, f0.size)) {
      Offender o = with_nodes(m, "face_same_orientation", cells, face_vec(n0),
                              fmt::format("{} and {} share face (nodes {}) with the same orientation",
                                          m.typed_cell_name(cells[0]), m.typed_cell_name(cells[1]),
                                          m.node_list(face_vec(n0))));
      o.face = face_vec(n0);
      v.add(std::move(o));
    }
  }
  // A quad face left unmatched whose nodes carry unmatched triangles: the quad/triangle mismatch.
  for (std::size_t gi : open_quads) {
    const FaceRef& q = g.faces[g.start[gi]];
    const auto qn = face_nodes(m, q);
    std::vector<index_t> cells{q.cell};
    for (int skip = 0; skip < 4; ++skip) {
      std::array<index_t, 3> t;
      for (int i = 0, k = 0; i < 4; ++i)
        if (i != skip) t[k++] = qn[i];
      std::sort(t.begin(), t.end());
      const auto it = open_tris.find(tri_hash(t[0], t[1], t[2]));
      if (it == open_tris.end()) continue;
      for (std::size_t tg : it->second) {
        const FaceRef& tf = g.faces[g.start[tg]];
        if (tf.key[0] == t[0] && tf.key[1] == t[1] && tf.key[2] == t[2]) cells.push_back(tf.cell);
      }
    }
    if (cells.size() > 1) {
      Offender o = with_nodes(m, "quad_met_by_triangles", cells, face_vec(qn),
                              fmt::format("quad face (nodes {}) of {} is met by {} triangle face(s)",
                                          m.node_list(face_vec(qn)), m.typed_cell_name(q.cell), cells.size() - 1));
      o.face = face_vec(qn);
      v.add(std::move(o));
    }
  }
  v.tallies["boundary_faces"] = boundary;
  v.tallies["interior_faces"] = interior;
  v.tallies["same_orientation_faces_of_invalid_cells"] = faces_of_invalid;
}

// The orientation rule (README "Orientation"), the oracle's own code (it shares none with
// src/mesh/surface_orientation.cpp): two 2D cells on a manifold edge traverse it in opposite
// directions. A break is a violation where the cells lie on a closed surface: the 2D cells
// connected across manifold edges whose every edge is used an even number of times (an open
// sheet, such as a surface target, may be non-orientable, so there it is a tally only). Exempt
// as well: a 2D cell on a face of a 3D cell (a boundary label as Gmsh and MEDIT write them: the
// 3D cells' faces carry the orientation, face_same_orientation judges it) and two 2D cells on the
// same nodes (a duplicate, which the overlap oracle names).
void check_surface_edges(const MeshArrays& m, const FaceGroups& g, Verdict& v) {
  auto key_of = [&](index_t c) {
    std::array<index_t, 4> k{invalid_index, invalid_index, invalid_index, invalid_index};
    const auto n = m.cell(c);
    for (std::size_t i = 0; i < n.size() && i < 4; ++i) k[i] = n[i];
    std::sort(k.begin(), k.end());  // invalid_index (the largest) pads the end, as FaceRef::key
    return k;
  };
  std::set<std::array<index_t, 4>> faces_3d;
  for (std::size_t gi = 0; gi < g.num_groups(); ++gi) faces_3d.insert(g.faces[g.start[gi]].key);
  struct E { index_t a, b; bool forward; index_t cell; };
  std::vector<E> es;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const RefCell rc = ref_cell(m.cell_types[c]);
    if (rc.dim != 2) continue;
    const auto n = m.cell(c);
    for (const auto& le : rc.edges) {
      const index_t a = n[le[0]], b = n[le[1]];
      if (a == b) continue;
      es.push_back({std::min(a, b), std::max(a, b), a < b, static_cast<index_t>(c)});
    }
  }
  if (es.empty()) return;
  std::sort(es.begin(), es.end(), [](const E& x, const E& y) {
    return x.a != y.a ? x.a < y.a : x.b != y.b ? x.b < y.b : x.cell < y.cell;
  });
  std::vector<index_t> comp(m.num_cells());  // union-find over the 2D cells, across manifold edges
  for (std::size_t c = 0; c < comp.size(); ++c) comp[c] = static_cast<index_t>(c);
  auto root = [&](index_t c) {
    while (comp[c] != c) c = comp[c] = comp[comp[c]];
    return c;
  };
  std::vector<char> odd(m.num_cells(), 0);  // the cell has an edge used an odd number of times
  std::vector<std::size_t> flipped;         // index in es of the first use of each inconsistent edge
  std::size_t bnd = 0, man = 0, nonman = 0;
  for (std::size_t i = 0; i < es.size();) {
    std::size_t j = i;
    while (j < es.size() && es[j].a == es[i].a && es[j].b == es[i].b) ++j;
    const std::size_t k = j - i;
    if (k % 2 == 1)
      for (std::size_t u = i; u < j; ++u) odd[es[u].cell] = 1;
    if (k == 1) ++bnd;
    else if (k == 2) {
      ++man;
      comp[root(es[i].cell)] = root(es[i + 1].cell);
      if (es[i].forward == es[i + 1].forward) flipped.push_back(i);
    } else ++nonman;
    i = j;
  }
  std::vector<char> open_comp(m.num_cells(), 0);
  for (std::size_t c = 0; c < m.num_cells(); ++c)
    if (odd[c]) open_comp[root(static_cast<index_t>(c))] = 1;
  std::size_t closed_bad = 0;
  for (std::size_t i : flipped) {
    const E& e0 = es[i];
    const E& e1 = es[i + 1];
    if (open_comp[root(e0.cell)]) continue;
    const auto k0 = key_of(e0.cell), k1 = key_of(e1.cell);
    if (k0 == k1 || faces_3d.count(k0) || faces_3d.count(k1)) continue;
    ++closed_bad;
    Offender o = with_nodes(m, "surface_orientation_inconsistent", {e0.cell, e1.cell}, {e0.a, e0.b},
                            fmt::format("{} and {} share edge (nodes {}) of a closed surface and traverse it in the "
                                        "same direction (two 2D cells on a manifold edge must traverse it in "
                                        "opposite directions)",
                                        m.typed_cell_name(e0.cell), m.typed_cell_name(e1.cell),
                                        m.node_list({e0.a, e0.b})));
    o.face = {e0.a, e0.b};
    v.add(std::move(o));
  }
  v.tallies["surface_boundary_edges"] = bnd;
  v.tallies["surface_manifold_edges"] = man;
  v.tallies["surface_non_manifold_edges"] = nonman;
  v.tallies["surface_inconsistent_edges"] = flipped.size();
  v.tallies["surface_inconsistent_edges_closed"] = closed_bad;
}

/// Nodes used by cells, in id order.
std::vector<index_t> used_nodes(const MeshArrays& m) {
  std::vector<char> used(m.num_points(), 0);
  for (index_t n : m.connectivity) used[n] = 1;
  std::vector<index_t> out;
  for (std::size_t i = 0; i < used.size(); ++i)
    if (used[i]) out.push_back(static_cast<index_t>(i));
  return out;
}

/// Uniform grid over the used nodes (about one node per cell) to find the nodes in a box.
class NodeGrid {
 public:
  NodeGrid(const MeshArrays& m, const std::vector<index_t>& nodes) {
    if (nodes.empty()) return;
    lo_ = hi_ = m.points[nodes[0]];
    for (index_t n : nodes)
      for (int k = 0; k < 3; ++k) lo_[k] = std::min(lo_[k], m.points[n][k]), hi_[k] = std::max(hi_[k], m.points[n][k]);
    double ext[3], vol = 1;
    int flat = 0;
    for (int k = 0; k < 3; ++k) {
      ext[k] = hi_[k] - lo_[k];
      if (ext[k] > 0) vol *= ext[k];
      else ++flat;
    }
    const double per = std::pow(static_cast<double>(nodes.size()) / std::max(vol, 1e-300), 1.0 / std::max(1, 3 - flat));
    for (int k = 0; k < 3; ++k)
      n_[k] = ext[k] > 0 ? static_cast<int>(std::clamp(ext[k] * per, 1.0, 1024.0)) : 1;
    start_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2] + 1, 0);
    for (index_t n : nodes) ++start_[cell_of(m.points[n]) + 1];
    for (std::size_t i = 1; i < start_.size(); ++i) start_[i] += start_[i - 1];
    items_.resize(nodes.size());
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (index_t n : nodes) items_[fill[cell_of(m.points[n])]++] = n;
  }
  /// Calls f(node) for every grid node inside the closed box of the given nodes' points.
  template <class F>
  void for_each_in_box(const MeshArrays& m, std::span<const index_t> ids, F&& f) const {
    if (items_.empty()) return;
    std::array<double, 3> a = m.points[ids[0]], b = a;
    for (index_t i : ids)
      for (int k = 0; k < 3; ++k) a[k] = std::min(a[k], m.points[i][k]), b[k] = std::max(b[k], m.points[i][k]);
    for_each_in_range(m, a, b, f);
  }
  /// Calls f(node) for every grid node inside the closed box [a, b].
  template <class F>
  void for_each_in_range(const MeshArrays& m, const std::array<double, 3>& a, const std::array<double, 3>& b,
                         F&& f) const {
    if (items_.empty()) return;
    int ia[3], ib[3];
    for (int k = 0; k < 3; ++k) ia[k] = index(k, a[k]), ib[k] = index(k, b[k]);
    for (int z = ia[2]; z <= ib[2]; ++z)
      for (int y = ia[1]; y <= ib[1]; ++y)
        for (int x = ia[0]; x <= ib[0]; ++x) {
          const std::size_t c = (static_cast<std::size_t>(z) * n_[1] + y) * n_[0] + x;
          for (std::size_t j = start_[c]; j < start_[c + 1]; ++j) {
            const auto& p = m.points[items_[j]];
            if (p[0] >= a[0] && p[0] <= b[0] && p[1] >= a[1] && p[1] <= b[1] && p[2] >= a[2] && p[2] <= b[2])
              f(items_[j]);
          }
        }
  }

 private:
  // Monotone in x, so a point inside a box falls in a cell of the box's cell range.
  int index(int k, double x) const {
    if (n_[k] == 1) return 0;
    const double t = std::floor((x - lo_[k]) / (hi_[k] - lo_[k]) * n_[k]);
    return static_cast<int>(std::clamp(t, 0.0, static_cast<double>(n_[k] - 1)));
  }
  std::size_t cell_of(const std::array<double, 3>& p) const {
    return (static_cast<std::size_t>(index(2, p[2])) * n_[1] + index(1, p[1])) * n_[0] + index(0, p[0]);
  }
  std::array<double, 3> lo_{}, hi_{};
  int n_[3] = {1, 1, 1};
  std::vector<std::size_t> start_;
  std::vector<index_t> items_;
};

/// Coincident nodes: used nodes with the same coordinates (tolerance 0: exact) or, with a
/// tolerance D > 0, at a distance of at most D (floating point: a tolerance is a measurement),
/// grouped transitively. Each node of a group but its first (smallest id) is one offender, named
/// with the group's first node. Returns each node's group representative (itself where alone),
/// so that the hanging-node test skips a node on an edge or face of its own duplicate.
std::vector<index_t> check_coincident(const MeshArrays& m, const std::vector<index_t>& used, const NodeGrid& grid,
                                      double tolerance, Verdict& v) {
  std::vector<index_t> rep(m.num_points());
  for (std::size_t i = 0; i < rep.size(); ++i) rep[i] = static_cast<index_t>(i);
  auto root = [&](index_t a) {
    while (rep[a] != a) a = rep[a] = rep[rep[a]];
    return a;
  };
  auto join = [&](index_t a, index_t b) {
    a = root(a), b = root(b);
    if (a != b) rep[std::max(a, b)] = std::min(a, b);  // the smallest id stays the root
  };
  if (tolerance > 0) {
    const double d2 = tolerance * tolerance;
    for (index_t p : used) {
      const auto& x = m.points[p];
      const std::array<double, 3> lo{x[0] - tolerance, x[1] - tolerance, x[2] - tolerance};
      const std::array<double, 3> hi{x[0] + tolerance, x[1] + tolerance, x[2] + tolerance};
      grid.for_each_in_range(m, lo, hi, [&](index_t q) {
        if (q <= p) return;
        const auto& y = m.points[q];
        const double dx = x[0] - y[0], dy = x[1] - y[1], dz = x[2] - y[2];
        if (dx * dx + dy * dy + dz * dz <= d2) join(p, q);
      });
    }
  } else {
    std::vector<index_t> s = used;
    std::sort(s.begin(), s.end(),
              [&](index_t a, index_t b) { return m.points[a] != m.points[b] ? m.points[a] < m.points[b] : a < b; });
    for (std::size_t i = 1; i < s.size(); ++i)
      if (m.points[s[i]] == m.points[s[i - 1]]) join(s[i - 1], s[i]);
  }
  for (index_t p : used) {
    const index_t r = root(p);
    if (r == p) continue;
    const auto &x = m.points[p], &y = m.points[r];
    if (x == y)
      v.add(with_nodes(m, "coincident_nodes", {}, {r, p},
                       fmt::format("{} and {} have the same coordinates but different ids", m.node_name(r),
                                   m.node_name(p))));
    else
      v.add(with_nodes(m, "coincident_nodes", {}, {r, p},
                       fmt::format("{} and {} are duplicates: {:.3g} apart, within the tolerance {:.3g}",
                                   m.node_name(r), m.node_name(p),
                                   std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) +
                                             (x[2] - y[2]) * (x[2] - y[2])),
                                   tolerance)));
  }
  for (std::size_t i = 0; i < rep.size(); ++i) rep[i] = root(static_cast<index_t>(i));
  return rep;
}

void check_hanging(const MeshArrays& m, const FaceGroups& g, const NodeGrid& grid, const std::vector<index_t>& dup,
                   Verdict& v) {
  const auto edges = unique_edges(m);
  // Faces to test: one per 3D face group, and every 2D cell.
  std::vector<std::array<index_t, 4>> faces;
  for (std::size_t gi = 0; gi < g.num_groups(); ++gi) faces.push_back(face_nodes(m, g.faces[g.start[gi]]));
  for (std::size_t c = 0; c < m.num_cells(); ++c)
    if (ref_cell(m.cell_types[c]).dim == 2) {
      const auto n = m.cell(c);
      faces.push_back({n[0], n[1], n[2], n.size() == 4 ? n[3] : invalid_index});
    }
  constexpr std::uint64_t face_bit = 1ull << 63;
  std::vector<std::pair<index_t, std::uint64_t>> hits;  // (node, witness) of hanging nodes
  // Duplicates (check_coincident: equal coordinates, or within the tolerance) are reported as
  // such, not as hanging on each other's edges and faces.
  auto same_xyz = [&](index_t a, index_t b) { return dup[a] == dup[b]; };
  auto on_triangle = [&](index_t p, index_t a, index_t b, index_t c) {
    const P3 A = pt(m.points[a]), B = pt(m.points[b]), C = pt(m.points[c]), X = pt(m.points[p]);
    if (CGAL::collinear(A, B, C) || !CGAL::coplanar(A, B, C, X)) return false;
    return CGAL::coplanar_orientation(A, B, C, X) != CGAL::NEGATIVE &&
           CGAL::coplanar_orientation(B, C, A, X) != CGAL::NEGATIVE &&
           CGAL::coplanar_orientation(C, A, B, X) != CGAL::NEGATIVE;
  };
  for (std::size_t i = 0; i < edges.size(); ++i) {
    heartbeat("hanging nodes on edges", i, edges.size());
    const auto& e = edges[i];
    grid.for_each_in_box(m, e, [&](index_t p) {
      if (e[0] == p || e[1] == p || same_xyz(e[0], p) || same_xyz(e[1], p)) return;
      const P3 A = pt(m.points[e[0]]), B = pt(m.points[e[1]]), X = pt(m.points[p]);
      if (CGAL::collinear(A, X, B) && CGAL::collinear_are_strictly_ordered_along_line(A, X, B)) hits.push_back({p, i});
    });
  }
  for (std::size_t i = 0; i < faces.size(); ++i) {
    heartbeat("hanging nodes on faces", i, faces.size());
    const auto& f = faces[i];
    const int k = f[3] == invalid_index ? 3 : 4;
    grid.for_each_in_box(m, std::span<const index_t>(f.data(), k), [&](index_t p) {
      for (int j = 0; j < k; ++j)
        if (f[j] == p || same_xyz(f[j], p)) return;
      bool on = false;
      if (k == 3) on = on_triangle(p, f[0], f[1], f[2]);
      else  // both splits: a non-planar quad has no single surface, so either one counts
        for (int s = 0; s < 4 && !on; ++s) on = on_triangle(p, f[s], f[(s + 1) % 4], f[(s + 2) % 4]);
      if (on) hits.push_back({p, i | face_bit});
    });
  }
  std::sort(hits.begin(), hits.end());
  for (std::size_t i = 0; i < hits.size(); ++i) {
    if (i > 0 && hits[i].first == hits[i - 1].first) continue;
    const auto [p, w] = hits[i];
    Offender o;
    o.kind = "hanging_node";
    o.nodes = {p};
    o.points = {m.points[p]};
    if (w & face_bit) {
      o.face = face_vec(faces[w & ~face_bit]);
      o.detail = fmt::format("{} lies on face (nodes {}) without being one of its nodes", m.node_name(p), m.node_list(o.face));
    } else {
      o.face = {edges[w][0], edges[w][1]};
      o.detail = fmt::format("{} lies inside edge (nodes {}) without being one of its nodes", m.node_name(p),
                             m.node_list(o.face));
    }
    for (index_t n : o.face) o.points.push_back(m.points[n]);
    v.add(std::move(o));
  }
}
}  // namespace

Verdict check_conformity(const MeshArrays& m, std::size_t max_offenders, double tolerance) {
  Verdict v;
  v.max_offenders = max_offenders;
  v.oracle = "conformity";
  report_isolated_nodes(m, v);  // warnings, not violations
  heartbeat("faces");
  const FaceGroups g = group_faces(m);
  check_faces(m, g, v);
  check_surface_edges(m, g, v);
  const auto used = used_nodes(m);
  const NodeGrid grid(m, used);
  const std::vector<index_t> dup = check_coincident(m, used, grid, tolerance, v);
  if (tolerance > 0) v.measures["tolerance"] = tolerance;
  check_hanging(m, g, grid, dup, v);
  return v;
}

}  // namespace nhmd::ref
