// Conformity oracle (see conformity.hpp). One CGAL translation unit: exact Epick predicates
// and box_intersection_d for the hanging-node search.
#include "reference/conformity.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <fmt/format.h>
#include <map>
#include <unordered_map>

#include "reference/faces.hpp"

namespace nhmd::ref {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::uint64_t>;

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
  std::size_t boundary = 0, interior = 0;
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
                              fmt::format("face {} is shared by {} cells", fmt::join(face_vec(n0), " "), e - b));
      o.face = face_vec(n0);
      v.add(std::move(o));
      continue;
    }
    const auto n1 = face_nodes(m, g.faces[b + 1]);
    if (!opposite_orientation(n0, n1, f0.size)) {
      Offender o = with_nodes(m, "face_same_orientation", cells, face_vec(n0),
                              fmt::format("cells {} and {} share face {} with the same orientation", cells[0],
                                          cells[1], fmt::join(face_vec(n0), " ")));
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
                              fmt::format("quad face {} of cell {} is met by {} triangle face(s)",
                                          fmt::join(face_vec(qn), " "), q.cell, cells.size() - 1));
      o.face = face_vec(qn);
      v.add(std::move(o));
    }
  }
  v.measures["boundary_faces"] = static_cast<double>(boundary);
  v.measures["interior_faces"] = static_cast<double>(interior);
}

void check_surface_edges(const MeshArrays& m, Verdict& v) {
  struct E { index_t a, b; bool forward; };
  std::vector<E> es;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const RefCell rc = ref_cell(m.cell_types[c]);
    if (rc.dim != 2) continue;
    const auto n = m.cell(c);
    for (const auto& le : rc.edges) {
      const index_t a = n[le[0]], b = n[le[1]];
      es.push_back({std::min(a, b), std::max(a, b), a < b});
    }
  }
  if (es.empty()) return;
  std::sort(es.begin(), es.end(), [](const E& x, const E& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  std::size_t bnd = 0, man = 0, nonman = 0, incons = 0;
  for (std::size_t i = 0; i < es.size();) {
    std::size_t j = i;
    while (j < es.size() && es[j].a == es[i].a && es[j].b == es[i].b) ++j;
    const std::size_t k = j - i;
    if (k == 1) ++bnd;
    else if (k == 2) {
      ++man;
      if (es[i].forward == es[i + 1].forward) ++incons;
    } else ++nonman;
    i = j;
  }
  v.measures["surface_boundary_edges"] = static_cast<double>(bnd);
  v.measures["surface_manifold_edges"] = static_cast<double>(man);
  v.measures["surface_non_manifold_edges"] = static_cast<double>(nonman);
  v.measures["surface_inconsistent_edges"] = static_cast<double>(incons);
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

void check_coincident(const MeshArrays& m, const std::vector<index_t>& used, Verdict& v) {
  std::vector<index_t> s = used;
  std::sort(s.begin(), s.end(), [&](index_t a, index_t b) { return m.points[a] != m.points[b] ? m.points[a] < m.points[b] : a < b; });
  for (std::size_t i = 1; i < s.size(); ++i)
    if (m.points[s[i]] == m.points[s[i - 1]])
      v.add(with_nodes(m, "coincident_nodes", {}, {s[i - 1], s[i]},
                       fmt::format("nodes {} and {} have the same coordinates but different ids", s[i - 1], s[i])));
}

void check_hanging(const MeshArrays& m, const FaceGroups& g, const std::vector<index_t>& used, Verdict& v) {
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
  auto bbox_of = [&](std::span<const index_t> ids) {
    CGAL::Bbox_3 b;
    for (index_t i : ids)
      if (i != invalid_index) b += CGAL::Bbox_3(m.points[i][0], m.points[i][1], m.points[i][2], m.points[i][0],
                                                 m.points[i][1], m.points[i][2]);
    return b;
  };
  std::vector<Box> point_boxes, elem_boxes;
  point_boxes.reserve(used.size());
  for (index_t n : used) point_boxes.emplace_back(bbox_of(std::span<const index_t>(&n, 1)), n);
  elem_boxes.reserve(edges.size() + faces.size());
  for (std::size_t i = 0; i < edges.size(); ++i) elem_boxes.emplace_back(bbox_of(edges[i]), i);
  for (std::size_t i = 0; i < faces.size(); ++i) elem_boxes.emplace_back(bbox_of(faces[i]), i | face_bit);

  std::vector<std::pair<index_t, std::uint64_t>> hits;  // (node, witness) of hanging nodes
  auto same_xyz = [&](index_t a, index_t b) { return m.points[a] == m.points[b]; };
  auto on_triangle = [&](index_t p, index_t a, index_t b, index_t c) {
    const P3 A = pt(m.points[a]), B = pt(m.points[b]), C = pt(m.points[c]), X = pt(m.points[p]);
    if (CGAL::collinear(A, B, C) || !CGAL::coplanar(A, B, C, X)) return false;
    return CGAL::coplanar_orientation(A, B, C, X) != CGAL::NEGATIVE &&
           CGAL::coplanar_orientation(B, C, A, X) != CGAL::NEGATIVE &&
           CGAL::coplanar_orientation(C, A, B, X) != CGAL::NEGATIVE;
  };
  auto callback = [&](const Box& pb, const Box& eb) {
    const index_t p = static_cast<index_t>(pb.info());
    const std::uint64_t w = eb.info();
    if (w & face_bit) {
      const auto& f = faces[w & ~face_bit];
      const int k = f[3] == invalid_index ? 3 : 4;
      for (int i = 0; i < k; ++i)
        if (f[i] == p || same_xyz(f[i], p)) return;
      bool on = false;
      if (k == 3) on = on_triangle(p, f[0], f[1], f[2]);
      else  // both splits: a non-planar quad has no single surface, so either one counts
        for (int s = 0; s < 4 && !on; ++s) on = on_triangle(p, f[s], f[(s + 1) % 4], f[(s + 2) % 4]);
      if (on) hits.push_back({p, w});
    } else {
      const auto& e = edges[w];
      if (e[0] == p || e[1] == p || same_xyz(e[0], p) || same_xyz(e[1], p)) return;
      const P3 A = pt(m.points[e[0]]), B = pt(m.points[e[1]]), X = pt(m.points[p]);
      if (CGAL::collinear(A, X, B) && CGAL::collinear_are_strictly_ordered_along_line(A, X, B)) hits.push_back({p, w});
    }
  };
  CGAL::box_intersection_d(point_boxes.begin(), point_boxes.end(), elem_boxes.begin(), elem_boxes.end(), callback);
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
      o.detail = fmt::format("node {} lies on face {} without being one of its nodes", p, fmt::join(o.face, " "));
    } else {
      o.face = {edges[w][0], edges[w][1]};
      o.detail = fmt::format("node {} lies inside edge {}-{} without being one of its nodes", p, edges[w][0], edges[w][1]);
    }
    for (index_t n : o.face) o.points.push_back(m.points[n]);
    v.add(std::move(o));
  }
}
}  // namespace

Verdict check_conformity(const MeshArrays& m) {
  Verdict v;
  v.oracle = "conformity";
  const FaceGroups g = group_faces(m);
  check_faces(m, g, v);
  check_surface_edges(m, v);
  const auto used = used_nodes(m);
  check_coincident(m, used, v);
  check_hanging(m, g, used, v);
  return v;
}

}  // namespace nhmd::ref
