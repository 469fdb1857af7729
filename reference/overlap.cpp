// Overlap oracle (see overlap.hpp). One CGAL translation unit.
#include "reference/overlap.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>
#include <CGAL/Interval_nt.h>

#include <fmt/format.h>
#include <mutex>

#include "reference/cell_tables.hpp"

namespace nhmd::ref {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using EK = CGAL::Exact_predicates_exact_constructions_kernel;
using P3 = K::Point_3;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;
using Tet = std::array<P3, 4>;

P3 pt(const std::array<double, 3>& p) { return {p[0], p[1], p[2]}; }

/// Signs of the points against the plane (p,q,r): true if they all lie on one closed side
/// with `a` and all of `b` on the other closed side.
template <class Range>
bool plane_separates(const P3& p, const P3& q, const P3& r, const Range& a, const Range& b) {
  if (CGAL::collinear(p, q, r)) return false;
  // A point of the plane has sign 0: skip the predicate (its filter fails on exact zeros).
  const auto side = [&](const P3& x) {
    return x == p || x == q || x == r ? 0 : static_cast<int>(CGAL::orientation(p, q, r, x));
  };
  int amin = 1, amax = -1, bmin = 1, bmax = -1;
  for (const P3& x : a) {
    const int s = side(x);
    amin = std::min(amin, s);
    amax = std::max(amax, s);
  }
  for (const P3& x : b) {
    const int s = side(x);
    bmin = std::min(bmin, s);
    bmax = std::max(bmax, s);
    if (bmin < 0 && bmax > 0) return false;
  }
  return (amax <= 0 && bmin >= 0) || (amin >= 0 && bmax <= 0);
}

EK::Point_3 ept(const P3& p) { return {p.x(), p.y(), p.z()}; }

/// Signs of n . (x - o) for n = (e1 - e0) x (f1 - f0), o = e0 and the 8 points: interval
/// arithmetic first, exact Epeck arithmetic when an interval contains 0. Returns false if
/// e and f are parallel (no plane).
bool edge_plane_signs(const P3& e0, const P3& e1, const P3& f0, const P3& f1, const Tet& a, const Tet& b,
                      int (&sa)[4], int (&sb)[4]) {
  using I = CGAL::Interval_nt<true>;
  auto iv = [](const P3& p, int k) { return I(p[k]); };
  const I u[3] = {iv(e1, 0) - iv(e0, 0), iv(e1, 1) - iv(e0, 1), iv(e1, 2) - iv(e0, 2)};
  const I v[3] = {iv(f1, 0) - iv(f0, 0), iv(f1, 1) - iv(f0, 1), iv(f1, 2) - iv(f0, 2)};
  const I n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  bool certain = !(CGAL::possibly(n[0] == 0) && CGAL::possibly(n[1] == 0) && CGAL::possibly(n[2] == 0));
  auto isign = [&](const P3& x, int& out) {
    if (x == e0 || x == e1) {  // on the plane by construction
      out = 0;
      return;
    }
    const I d = n[0] * (iv(x, 0) - iv(e0, 0)) + n[1] * (iv(x, 1) - iv(e0, 1)) + n[2] * (iv(x, 2) - iv(e0, 2));
    if (d.inf() > 0) out = 1;
    else if (d.sup() < 0) out = -1;
    else if (d.inf() == 0 && d.sup() == 0) out = 0;
    else certain = false;
  };
  for (int i = 0; i < 4 && certain; ++i) isign(a[i], sa[i]);
  for (int i = 0; i < 4 && certain; ++i) isign(b[i], sb[i]);
  if (certain) return true;
  const EK::Vector_3 en = CGAL::cross_product(ept(e1) - ept(e0), ept(f1) - ept(f0));
  if (en == CGAL::NULL_VECTOR) return false;
  const EK::Point_3 o = ept(e0);
  for (int i = 0; i < 4; ++i) sa[i] = static_cast<int>(CGAL::sign(en * (ept(a[i]) - o)));
  for (int i = 0; i < 4; ++i) sb[i] = static_cast<int>(CGAL::sign(en * (ept(b[i]) - o)));
  return true;
}

/// Plane through edge e parallel to edge f; false if e and f are parallel.
bool edge_plane_separates(const P3& e0, const P3& e1, const P3& f0, const P3& f1, const Tet& a, const Tet& b) {
  int sa[4], sb[4];
  if (!edge_plane_signs(e0, e1, f0, f1, a, b, sa, sb)) return false;
  int amin = 1, amax = -1, bmin = 1, bmax = -1;
  for (int x : sa) amin = std::min(amin, x), amax = std::max(amax, x);
  for (int x : sb) bmin = std::min(bmin, x), bmax = std::max(bmax, x);
  return (amax <= 0 && bmin >= 0) || (amin >= 0 && bmax <= 0);
}

/// Separating axis test for two non-degenerate tets: interiors disjoint iff a face plane of
/// either, or a plane through an edge of one parallel to an edge of the other, separates them.
bool tets_disjoint(const Tet& a, const Tet& b) {
  static constexpr int F[4][3] = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
  static constexpr int E[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  for (const auto& f : F)
    if (plane_separates(a[f[0]], a[f[1]], a[f[2]], a, b) || plane_separates(b[f[0]], b[f[1]], b[f[2]], b, a))
      return true;
  for (const auto& e : E)
    for (const auto& f : E)
      if (edge_plane_separates(a[e[0]], a[e[1]], b[f[0]], b[f[1]], a, b)) return true;
  return false;
}

struct Solid {
  std::vector<P3> vertices;                      // nodes + centroid
  std::vector<std::array<int, 3>> faces;         // triangles, indices into vertices (outward)
  P3 apex;                                       // centroid (unused for a tet)
  bool is_tet = false;
};

/// The non-degenerate tets of the cone (the tet itself for a tet), built only when needed.
std::vector<Tet> cone_tets(const Solid& s) {
  std::vector<Tet> tets;
  if (s.is_tet) {
    tets.push_back({s.vertices[0], s.vertices[1], s.vertices[2], s.vertices[3]});
    return tets;
  }
  for (const auto& f : s.faces) {
    Tet t{s.vertices[f[0]], s.vertices[f[1]], s.vertices[f[2]], s.apex};
    if (!CGAL::coplanar(t[0], t[1], t[2], t[3])) tets.push_back(t);
  }
  return tets;
}

Solid make_solid(const MeshArrays& m, std::size_t c) {
  Solid s;
  const auto n = m.cell(c);
  const RefCell rc = ref_cell(m.cell_types[c]);
  std::array<double, 3> g{0, 0, 0};
  for (index_t i : n) {
    s.vertices.push_back(pt(m.points[i]));
    for (int k = 0; k < 3; ++k) g[k] += m.points[i][k];
  }
  for (int k = 0; k < 3; ++k) g[k] /= static_cast<double>(n.size());
  for (const RefFace& f : rc.faces) {
    if (f.size == 3) {
      s.faces.push_back({f.n[0], f.n[1], f.n[2]});
    } else {
      const std::array<index_t, 4> ids{n[f.n[0]], n[f.n[1]], n[f.n[2]], n[f.n[3]]};
      for (const auto& t : quad_split(ids)) s.faces.push_back({f.n[t[0]], f.n[t[1]], f.n[t[2]]});
    }
  }
  s.is_tet = m.cell_types[c] == CellType::tetrahedron;
  if (!s.is_tet) {
    s.apex = pt(g);
    s.vertices.push_back(s.apex);
  }
  return s;
}

bool solids_overlap(const Solid& a, const Solid& b) {
  for (const auto& f : a.faces)
    if (plane_separates(a.vertices[f[0]], a.vertices[f[1]], a.vertices[f[2]], a.vertices, b.vertices)) return false;
  for (const auto& f : b.faces)
    if (plane_separates(b.vertices[f[0]], b.vertices[f[1]], b.vertices[f[2]], b.vertices, a.vertices)) return false;
  const std::vector<Tet> ta = cone_tets(a), tb = cone_tets(b);
  for (const Tet& s : ta)
    for (const Tet& t : tb)
      if (!tets_disjoint(s, t)) return true;
  return false;
}

CGAL::Bbox_3 cell_box(const MeshArrays& m, std::size_t c) {
  CGAL::Bbox_3 b;
  for (index_t i : m.cell(c)) b += CGAL::Bbox_3(m.points[i][0], m.points[i][1], m.points[i][2], m.points[i][0],
                                                 m.points[i][1], m.points[i][2]);
  return b;
}

std::array<double, 3> centroid(const MeshArrays& m, std::size_t c) {
  std::array<double, 3> g{0, 0, 0};
  const auto n = m.cell(c);
  for (index_t i : n)
    for (int k = 0; k < 3; ++k) g[k] += m.points[i][k] / static_cast<double>(n.size());
  return g;
}

void check_volumes(const MeshArrays& m, Verdict& v) {
  std::vector<Box> boxes;
  for (std::size_t c = 0; c < m.num_cells(); ++c)
    if (dimension(m.cell_types[c]) == 3) boxes.emplace_back(cell_box(m, c), c);
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  // Half-open boxes: cells whose interiors meet have boxes whose interiors meet, so cells that
  // only touch (the common case of neighbours on a grid) are not even proposed.
  CGAL::box_self_intersection_d(
      boxes.begin(), boxes.end(),
      [&](const Box& a, const Box& b) { pairs.push_back(std::minmax(a.info(), b.info())); }, std::ptrdiff_t(10),
      CGAL::Box_intersection_d::HALF_OPEN);
  std::sort(pairs.begin(), pairs.end());
  std::size_t cached = static_cast<std::size_t>(-1);
  Solid sa;
  for (const auto& [a, b] : pairs) {
    if (a != cached) sa = make_solid(m, a), cached = a;  // pairs are sorted by their first cell
    if (!solids_overlap(sa, make_solid(m, b))) continue;
    Offender o;
    o.kind = "cells_overlap";
    o.cells = {static_cast<index_t>(a), static_cast<index_t>(b)};
    o.points = {centroid(m, a), centroid(m, b)};
    o.detail = fmt::format("the interiors of {} {} and {} {} intersect", name(m.cell_types[a]), a,
                           name(m.cell_types[b]), b);
    v.add(std::move(o));
  }
  v.measures["candidate_pairs_3d"] = static_cast<double>(pairs.size());
}

// --- 2D cells -------------------------------------------------------------------------------
struct Tri {
  std::array<P3, 3> p;
  std::size_t cell;
};

bool coplanar_interiors_overlap(const Tri& s, const Tri& t) {
  // 2D separating axis: an edge line with the other triangle on its closed outer side.
  for (int pass = 0; pass < 2; ++pass) {
    const Tri& a = pass == 0 ? s : t;
    const Tri& b = pass == 0 ? t : s;
    for (int e = 0; e < 3; ++e) {
      const P3 &p = a.p[e], &q = a.p[(e + 1) % 3], &r = a.p[(e + 2) % 3];
      bool out = true;
      for (const P3& x : b.p) out = out && CGAL::coplanar_orientation(p, q, r, x) != CGAL::POSITIVE;
      if (out) return false;
    }
  }
  return true;
}

bool triangles_overlap(const Tri& s, const Tri& t) {
  int shared = 0, si[3], ti[3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (s.p[i] == t.p[j]) {
        si[shared] = i;
        ti[shared] = j;
        ++shared;
      }
  if (shared >= 3) return true;
  const K::Triangle_3 S(s.p[0], s.p[1], s.p[2]), T(t.p[0], t.p[1], t.p[2]);
  if (S.is_degenerate() || T.is_degenerate()) return false;
  if (shared == 2) {
    const P3& a = s.p[3 - si[0] - si[1]];
    const P3& c = t.p[3 - ti[0] - ti[1]];
    const P3 &u = s.p[si[0]], &w = s.p[si[1]];
    return CGAL::coplanar(u, w, a, c) && CGAL::coplanar_orientation(u, w, a, c) == CGAL::POSITIVE;
  }
  if (shared == 1) {
    const K::Segment_3 sa(s.p[(si[0] + 1) % 3], s.p[(si[0] + 2) % 3]);
    const K::Segment_3 tb(t.p[(ti[0] + 1) % 3], t.p[(ti[0] + 2) % 3]);
    return CGAL::do_intersect(sa, T) || CGAL::do_intersect(tb, S);
  }
  if (!CGAL::do_intersect(S, T)) return false;
  int sp = 0, sn = 0, tp = 0, tn = 0;
  for (const P3& x : t.p) {
    const auto o = CGAL::orientation(s.p[0], s.p[1], s.p[2], x);
    sp += o == CGAL::POSITIVE;
    sn += o == CGAL::NEGATIVE;
  }
  if (sp == 0 && sn == 0) return coplanar_interiors_overlap(s, t);
  for (const P3& x : s.p) {
    const auto o = CGAL::orientation(t.p[0], t.p[1], t.p[2], x);
    tp += o == CGAL::POSITIVE;
    tn += o == CGAL::NEGATIVE;
  }
  return sp > 0 && sn > 0 && tp > 0 && tn > 0;  // a proper crossing, not a touch
}

void check_surfaces(const MeshArrays& m, Verdict& v) {
  std::vector<Tri> tris;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    if (dimension(m.cell_types[c]) != 2) continue;
    const auto n = m.cell(c);
    if (n.size() == 3) {
      tris.push_back({{pt(m.points[n[0]]), pt(m.points[n[1]]), pt(m.points[n[2]])}, c});
    } else {
      const std::array<index_t, 4> ids{n[0], n[1], n[2], n[3]};
      for (const auto& t : quad_split(ids))
        tris.push_back({{pt(m.points[n[t[0]]]), pt(m.points[n[t[1]]]), pt(m.points[n[t[2]]])}, c});
    }
  }
  if (tris.empty()) return;
  std::vector<Box> boxes;
  for (std::size_t i = 0; i < tris.size(); ++i)
    boxes.emplace_back(tris[i].p[0].bbox() + tris[i].p[1].bbox() + tris[i].p[2].bbox(), i);
  std::vector<std::pair<std::size_t, std::size_t>> bad;
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& a, const Box& b) {
    const Tri &s = tris[a.info()], &t = tris[b.info()];
    if (s.cell != t.cell && triangles_overlap(s, t)) bad.push_back(std::minmax(s.cell, t.cell));
  });
  std::sort(bad.begin(), bad.end());
  bad.erase(std::unique(bad.begin(), bad.end()), bad.end());
  for (const auto& [a, b] : bad) {
    Offender o;
    o.kind = "surface_cells_overlap";
    o.cells = {static_cast<index_t>(a), static_cast<index_t>(b)};
    o.points = {centroid(m, a), centroid(m, b)};
    o.detail = fmt::format("{} {} and {} {} intersect beyond a shared vertex or edge", name(m.cell_types[a]), a,
                           name(m.cell_types[b]), b);
    v.add(std::move(o));
  }
}
}  // namespace

Verdict check_overlap(const MeshArrays& m) {
  Verdict v;
  v.oracle = "overlap";
  check_volumes(m, v);
  check_surfaces(m, v);
  return v;
}

}  // namespace nhmd::ref
