// Overlap oracle (see overlap.hpp). One CGAL translation unit.
//
// Every cell is a union of relatively open simplices (its "pieces"), and two cells overlap when
// a piece of one meets a piece of the other. Two relatively open simplices A, B are disjoint
// iff a plane separates them properly: A on one closed side, B on the other, not both inside it
// (Rockafellar, Convex Analysis, Thm 11.3). The candidate planes are the facet planes of the
// Minkowski difference A - B: face planes of A and B, planes through an edge of one parallel
// to an edge of the other; when A and B lie in one plane, the lines of their edges in it; when
// they lie on one line, the order of their ends. Every sign is an exact predicate (Epick's
// filtered orientation and coplanar_orientation; a floating-point filter, then Epeck, for the
// edge-edge planes, whose normal is a construction).
#include "reference/overlap.hpp"
#include "reference/heartbeat.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <span>
#include <thread>

#include "reference/cell_tables.hpp"

namespace nhmd::ref {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using EK = CGAL::Exact_predicates_exact_constructions_kernel;
using P3 = K::Point_3;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::uint32_t>;
using Tet = std::array<P3, 4>;
using Pts = std::span<const P3>;

P3 pt(const std::array<double, 3>& p) { return {p[0], p[1], p[2]}; }

/// Exact orientation of x against the plane (p,q,r); a point equal to p, q or r is 0 without
/// calling the predicate (its floating-point filter fails on exact zeros).
int orient(const P3& p, const P3& q, const P3& r, const P3& x) {
  if (x == p || x == q || x == r) return 0;
  return static_cast<int>(CGAL::orientation(p, q, r, x));
}

struct Range {
  int lo = 1, hi = -1;
  void add(int s) { lo = std::min(lo, s), hi = std::max(hi, s); }
  [[nodiscard]] bool zero() const { return lo == 0 && hi == 0; }
};

/// The signs separate weakly: A on one closed side, B on the other.
bool weakly(const Range& a, const Range& b) { return (a.hi <= 0 && b.lo >= 0) || (a.lo >= 0 && b.hi <= 0); }
/// ... and properly: not every point on the plane.
bool properly(const Range& a, const Range& b) { return weakly(a, b) && !(a.zero() && b.zero()); }

/// The plane (p,q,r) with its normal in doubles, for a semi-static filter: the sign of
/// n . (x - p) is certain when its magnitude exceeds 1e-14 * mx * my * mz (mx: the largest
/// |x| component of q-p, r-p, x-p, ...), about twice the bound CGAL's own static filter of
/// orientation uses for the same products; else CGAL::orientation decides (exactly).
struct Plane {
  const P3 &p, &q, &r;
  double n[3], m[3];
  Plane(const P3& p_, const P3& q_, const P3& r_) : p(p_), q(q_), r(r_) {
    const double u[3] = {q.x() - p.x(), q.y() - p.y(), q.z() - p.z()};
    const double v[3] = {r.x() - p.x(), r.y() - p.y(), r.z() - p.z()};
    n[0] = u[1] * v[2] - u[2] * v[1];
    n[1] = u[2] * v[0] - u[0] * v[2];
    n[2] = u[0] * v[1] - u[1] * v[0];
    for (int k = 0; k < 3; ++k) m[k] = std::max(std::abs(u[k]), std::abs(v[k]));
  }
  [[nodiscard]] int side(const P3& x) const {
    if (x == p || x == q || x == r) return 0;
    const double w[3] = {x.x() - p.x(), x.y() - p.y(), x.z() - p.z()};
    const double mx = std::max(m[0], std::abs(w[0])), my = std::max(m[1], std::abs(w[1])),
                 mz = std::max(m[2], std::abs(w[2]));
    const double lo = std::min({mx, my, mz}), hi = std::max({mx, my, mz});
    if (lo > 1e-95 && hi < 1e100) {
      const double d = n[0] * w[0] + n[1] * w[1] + n[2] * w[2];
      const double eps = 1e-14 * mx * my * mz;
      if (d > eps) return 1;
      if (d < -eps) return -1;
    }
    return static_cast<int>(CGAL::orientation(p, q, r, x));
  }
};

/// Sign ranges of A and B against the plane (p,q,r). Stops early once B has both signs.
void plane_ranges(const P3& p, const P3& q, const P3& r, Pts a, Pts b, Range& ra, Range& rb) {
  const Plane h(p, q, r);
  for (const P3& x : a) ra.add(h.side(x));
  if (ra.lo < 0 && ra.hi > 0) return;
  for (const P3& x : b) {
    rb.add(h.side(x));
    if (rb.lo < 0 && rb.hi > 0) return;
  }
}

EK::Point_3 ept(const P3& p) { return {p.x(), p.y(), p.z()}; }

/// Sign ranges of A and B against the plane through edge e parallel to edge f: a floating-point
/// filter first (as Plane's), exact Epeck arithmetic when a sign is uncertain. An e and an f that
/// share an end span the plane of three input points (exact Epick orientation). Returns false
/// if e and f are parallel (no plane).
bool edge_plane_ranges(const P3& e0, const P3& e1, const P3& f0, const P3& f1, Pts a, Pts b, Range& ra, Range& rb) {
  if (f0 == e0 || f0 == e1 || f1 == e0 || f1 == e1) {
    const P3& r = f0 == e0 || f0 == e1 ? f1 : f0;
    if (CGAL::collinear(e0, e1, r)) return false;
    plane_ranges(e0, e1, r, a, b, ra, rb);
    return true;
  }
  // det(e1 - e0, f1 - f0, x - e0): the same products as an orientation, so the same filter.
  const double u[3] = {e1.x() - e0.x(), e1.y() - e0.y(), e1.z() - e0.z()};
  const double v[3] = {f1.x() - f0.x(), f1.y() - f0.y(), f1.z() - f0.z()};
  const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  double m[3];
  for (int k = 0; k < 3; ++k) m[k] = std::max(std::abs(u[k]), std::abs(v[k]));
  bool certain = true;
  Range ia, ib;
  auto fsign = [&](const P3& x, Range& out) {
    if (x == e0 || x == e1) {  // on the plane by construction
      out.add(0);
      return;
    }
    const double w[3] = {x.x() - e0.x(), x.y() - e0.y(), x.z() - e0.z()};
    const double mx = std::max(m[0], std::abs(w[0])), my = std::max(m[1], std::abs(w[1])),
                 mz = std::max(m[2], std::abs(w[2]));
    const double lo = std::min({mx, my, mz}), hi = std::max({mx, my, mz});
    const double d = n[0] * w[0] + n[1] * w[1] + n[2] * w[2];
    const double eps = 1e-14 * mx * my * mz;
    if (lo > 1e-95 && hi < 1e100 && (d > eps || d < -eps)) out.add(d > 0 ? 1 : -1);
    else certain = false;
  };
  for (const P3& x : a)
    if (certain) fsign(x, ia);
  for (const P3& x : b)
    if (certain) fsign(x, ib);
  if (certain) {
    ra = ia, rb = ib;
    return true;
  }
  const EK::Vector_3 en = CGAL::cross_product(ept(e1) - ept(e0), ept(f1) - ept(f0));
  if (en == CGAL::NULL_VECTOR) return false;
  const EK::Point_3 o = ept(e0);
  for (const P3& x : a) ra.add(x == e0 || x == e1 ? 0 : static_cast<int>(CGAL::sign(en * (ept(x) - o))));
  for (const P3& x : b) rb.add(x == e0 || x == e1 ? 0 : static_cast<int>(CGAL::sign(en * (ept(x) - o))));
  return true;
}

constexpr int kEdges2[1][2] = {{0, 1}};
constexpr int kEdges3[3][2] = {{0, 1}, {1, 2}, {2, 0}};
constexpr int kEdges4[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
constexpr int kFaces4[4][3] = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};

std::span<const int[2]> edges_of(std::size_t n) {
  if (n == 2) return kEdges2;
  if (n == 3) return kEdges3;
  return kEdges4;
}

/// Relative interiors of A and B (both in one plane, not both on one line) meet: no line of an
/// edge of A or B, in that plane, separates them properly (coherent coplanar orientations).
bool coplanar_relints_meet(Pts a, Pts b) {
  for (int pass = 0; pass < 2; ++pass) {
    const Pts s = pass == 0 ? a : b;
    for (const auto& e : edges_of(s.size())) {
      const P3 &u = s[e[0]], &w = s[e[1]];
      Range ra, rb;
      auto side = [&](const P3& x) {
        return x == u || x == w ? 0 : static_cast<int>(CGAL::coplanar_orientation(u, w, x));
      };
      for (const P3& x : a) ra.add(side(x));
      for (const P3& x : b) rb.add(side(x));
      if (properly(ra, rb)) return false;
    }
  }
  return true;
}

/// Two segments on one line: their open intervals overlap (lexicographic order is the order
/// along the line).
bool collinear_relints_meet(Pts a, Pts b) {
  const P3 alo = std::min(a[0], a[1]), ahi = std::max(a[0], a[1]);
  const P3 blo = std::min(b[0], b[1]), bhi = std::max(b[0], b[1]);
  return std::max(alo, blo) < std::min(ahi, bhi);
}

/// A and B in one plane: the in-plane test, or the 1D one when all their points are collinear.
bool flat_relints_meet(Pts a, Pts b) {
  bool line = true;
  for (std::size_t i = 2; i < a.size() && line; ++i) line = CGAL::collinear(a[0], a[1], a[i]);
  for (std::size_t i = 0; i < b.size() && line; ++i) line = CGAL::collinear(a[0], a[1], b[i]);
  return line ? collinear_relints_meet(a, b) : coplanar_relints_meet(a, b);
}

/// Proper separation by the face planes of a (a tet or a triangle). Sets flat when a is a
/// triangle and b lies in its plane.
bool face_planes_separate(Pts a, Pts b, bool& flat) {
  if (a.size() == 3) {
    Range ra, rb;
    ra.add(0);
    for (const P3& x : b) rb.add(orient(a[0], a[1], a[2], x));
    if (rb.zero()) {
      flat = true;
      return false;
    }
    return properly(ra, rb);
  }
  if (a.size() != 4) return false;
  for (const auto& f : kFaces4) {
    Range ra, rb;
    plane_ranges(a[f[0]], a[f[1]], a[f[2]], a, b, ra, rb);
    if (properly(ra, rb)) return true;
  }
  return false;
}
bool edge_planes_separate(Pts a, Pts b);

/// Relative interiors of two non-degenerate simplices (2 to 4 points each) meet.
bool relative_interiors_meet(Pts a, Pts b) {
  if (a.size() == 2 && b.size() == 2) {
    if (orient(a[0], a[1], b[0], b[1]) != 0) return false;  // skew lines never meet
    return flat_relints_meet(a, b);
  }
  bool flat = false;
  if (face_planes_separate(a, b, flat)) return false;
  if (flat) return flat_relints_meet(a, b);
  if (face_planes_separate(b, a, flat)) return false;
  if (flat) return flat_relints_meet(a, b);
  if (edge_planes_separate(a, b)) return false;
  // Not in one plane (a triangle's plane would have said so, a tet is never flat): A - B is
  // full-dimensional or lies in a plane off the origin, and no facet plane separates.
  return true;
}

/// Interiors of two non-degenerate tets meet: no face plane or edge-edge plane separates them
/// weakly (both are full-dimensional, so weak separation is proper).
bool tets_meet(const Tet& a, const Tet& b) { return relative_interiors_meet(a, b); }

// --- cells as pieces --------------------------------------------------------------------------
/// A 3D cell: its faces (quads split along the diagonal through the smallest node id, as the
/// neighbour splits them) and the cone of those triangles from the centroid of its nodes. No
/// heap allocation: this is built for every candidate pair.
struct Solid {
  std::array<P3, 9> v;                            // nodes, then the centroid (not for a tet)
  int nv = 0, nodes = 0;
  std::array<std::array<std::uint8_t, 3>, 12> f;  // outward triangles, indices into v
  int nf = 0;
  bool is_tet = false;
  [[nodiscard]] Pts vertices() const { return {v.data(), static_cast<std::size_t>(nv)}; }
  [[nodiscard]] const P3& apex() const { return v[nodes]; }
};

Solid make_solid(const MeshArrays& m, std::size_t c) {
  Solid s;
  const auto n = m.cell(c);
  const RefCell rc = ref_cell(m.cell_types[c]);
  double g[3] = {0, 0, 0};
  for (index_t i : n) {
    s.v[s.nv++] = pt(m.points[i]);
    for (int k = 0; k < 3; ++k) g[k] += m.points[i][k];
  }
  s.nodes = s.nv;
  for (const RefFace& f : rc.faces) {
    if (f.size == 3) {
      s.f[s.nf++] = {f.n[0], f.n[1], f.n[2]};
    } else {
      const std::array<index_t, 4> ids{n[f.n[0]], n[f.n[1]], n[f.n[2]], n[f.n[3]]};
      for (const auto& t : quad_split(ids)) s.f[s.nf++] = {f.n[t[0]], f.n[t[1]], f.n[t[2]]};
    }
  }
  s.is_tet = m.cell_types[c] == CellType::tetrahedron;
  if (!s.is_tet) {
    for (double& x : g) x /= static_cast<double>(n.size());
    s.v[s.nv++] = P3(g[0], g[1], g[2]);
  }
  return s;
}

/// The non-degenerate tets of the cone (the tet itself for a tet).
int cone_tets(const Solid& s, std::array<Tet, 12>& out) {
  if (s.is_tet) {
    out[0] = {s.v[0], s.v[1], s.v[2], s.v[3]};
    return 1;
  }
  int k = 0;
  for (int i = 0; i < s.nf; ++i) {
    Tet t{s.v[s.f[i][0]], s.v[s.f[i][1]], s.v[s.f[i][2]], s.apex()};
    if (!CGAL::coplanar(t[0], t[1], t[2], t[3])) out[k++] = t;
  }
  return k;
}

/// A face plane of the solid with all its vertices on one closed side and all of `other` on
/// the other: the solid's interior (open, on the strict side) misses `other`'s convex hull.
/// Faces whose nodes all belong to `other` (a shared face) are tried first.
bool solid_face_separates(const Solid& s, Pts other) {
  std::uint32_t shared = 0;  // bit i: node i of s is a point of `other`
  for (int i = 0; i < s.nodes; ++i)
    if (std::find(other.begin(), other.end(), s.v[i]) != other.end()) shared |= 1u << i;
  auto test = [&](const std::array<std::uint8_t, 3>& f) {
    Range rs, ro;
    plane_ranges(s.v[f[0]], s.v[f[1]], s.v[f[2]], s.vertices(), other, rs, ro);
    return weakly(rs, ro) && !(rs.zero());
  };
  // Faces with the most nodes in `other` first: a shared face (or the faces around a shared
  // edge) of a conforming neighbour separates it, at the cost of one or two orientations.
  // Among those, for a tet, the face opposite its node farthest from `other`'s centroid first:
  // it faces `other` (only the order of the exact tests depends on this rounded guess).
  int by_shared[4][12], n_by[4] = {0, 0, 0, 0};
  int far = -1;
  if (s.is_tet) {
    double c[3] = {0, 0, 0}, best = -1;
    for (const P3& x : other)
      for (int k = 0; k < 3; ++k) c[k] += x[k];
    for (double& x : c) x /= static_cast<double>(other.size());
    for (int i = 0; i < 4; ++i) {
      const double dx = s.v[i].x() - c[0], dy = s.v[i].y() - c[1], dz = s.v[i].z() - c[2];
      const double d = dx * dx + dy * dy + dz * dz;
      if (d > best) best = d, far = i;
    }
  }
  for (int i = 0; i < s.nf; ++i) {
    const int k = ((shared >> s.f[i][0]) & 1) + ((shared >> s.f[i][1]) & 1) + ((shared >> s.f[i][2]) & 1);
    const bool facing = far >= 0 && s.f[i][0] != far && s.f[i][1] != far && s.f[i][2] != far;
    by_shared[k][n_by[k]++] = i;
    if (facing) std::swap(by_shared[k][0], by_shared[k][n_by[k] - 1]);
  }
  for (int k = 3; k >= 0; --k)
    for (int j = 0; j < n_by[k]; ++j)
      if (test(s.f[by_shared[k][j]])) return true;
  return false;
}

/// A plane through an edge of a parallel to an edge of b separates them properly.
bool edge_planes_separate(Pts a, Pts b) {
  for (const auto& e : edges_of(a.size()))
    for (const auto& f : edges_of(b.size())) {
      Range ra, rb;
      if (edge_plane_ranges(a[e[0]], a[e[1]], b[f[0]], b[f[1]], a, b, ra, rb) && properly(ra, rb)) return true;
    }
  return false;
}

bool solids_overlap(const Solid& a, const Solid& b) {
  if (solid_face_separates(a, b.vertices()) || solid_face_separates(b, a.vertices())) return false;
  if (a.is_tet && b.is_tet) return !edge_planes_separate(a.vertices(), b.vertices());  // face planes done
  std::array<Tet, 12> ta, tb;
  const int na = cone_tets(a, ta), nb = cone_tets(b, tb);
  for (int i = 0; i < na; ++i)
    for (int j = 0; j < nb; ++j)
      if (tets_meet(ta[i], tb[j])) return true;
  return false;
}

/// A 1D or 2D cell as relatively open pieces: a segment; a triangle; a quad's two triangles
/// (split along the diagonal through its smallest node id) and the open diagonal between them.
struct Low {
  std::array<P3, 4> v;
  int nv = 0;
  std::array<std::array<std::uint8_t, 3>, 3> piece;  // local indices, piece_n[i] of them used
  std::array<int, 3> piece_n{};
  int np = 0;
  [[nodiscard]] Pts vertices() const { return {v.data(), static_cast<std::size_t>(nv)}; }
};

bool degenerate(Pts s) {
  if (s.size() == 2) return s[0] == s[1];
  if (s.size() == 3) return CGAL::collinear(s[0], s[1], s[2]);
  return CGAL::coplanar(s[0], s[1], s[2], s[3]);
}

Low make_low(const MeshArrays& m, std::size_t c) {
  Low l;
  const auto n = m.cell(c);
  for (index_t i : n) l.v[l.nv++] = pt(m.points[i]);
  auto add = [&](std::initializer_list<std::uint8_t> ids) {
    std::array<P3, 3> p;
    int k = 0;
    for (std::uint8_t i : ids) p[k++] = l.v[i];
    if (degenerate({p.data(), static_cast<std::size_t>(k)})) return;
    std::copy(ids.begin(), ids.end(), l.piece[l.np].begin());
    l.piece_n[l.np++] = k;
  };
  if (l.nv == 2) add({0, 1});
  else if (l.nv == 3) add({0, 1, 2});
  else {
    const std::array<index_t, 4> ids{n[0], n[1], n[2], n[3]};
    const auto t = quad_split(ids);
    add({t[0][0], t[0][1], t[0][2]});
    add({t[1][0], t[1][1], t[1][2]});
    add({t[0][0], t[0][2]});  // the diagonal
  }
  return l;
}

template <class F>
void for_each_piece(const Low& l, F&& f) {
  for (int i = 0; i < l.np; ++i) {
    std::array<P3, 3> p;
    for (int k = 0; k < l.piece_n[i]; ++k) p[k] = l.v[l.piece[i][k]];
    if (f(Pts(p.data(), static_cast<std::size_t>(l.piece_n[i])))) return;
  }
}

/// The interior of a 3D cell as relatively open pieces: the open cone tets; for a cone (not a
/// tet), also the open triangles (centroid, u, v) between two cone tets, for every edge uv of
/// the face triangulation, and the open segments (centroid, node). A lower-dimensional cell can
/// lie in those (a quad through a hex's diagonal plane) without meeting any open cone tet.
template <class F>
void for_each_solid_piece(const Solid& s, F&& f) {
  std::array<Tet, 12> t;
  const int nt = cone_tets(s, t);
  for (int i = 0; i < nt; ++i)
    if (f(Pts(t[i].data(), 4))) return;
  if (s.is_tet) return;
  std::array<std::pair<std::uint8_t, std::uint8_t>, 36> edges;
  int ne = 0;
  for (int i = 0; i < s.nf; ++i)
    for (int k = 0; k < 3; ++k) {
      const std::uint8_t x = s.f[i][k], y = s.f[i][(k + 1) % 3];
      const std::pair<std::uint8_t, std::uint8_t> e{std::min(x, y), std::max(x, y)};
      if (std::find(edges.begin(), edges.begin() + ne, e) == edges.begin() + ne) edges[ne++] = e;
    }
  for (int i = 0; i < ne; ++i) {
    const std::array<P3, 3> tri{s.apex(), s.v[edges[i].first], s.v[edges[i].second]};
    if (!degenerate(tri) && f(Pts(tri.data(), 3))) return;
  }
  for (int i = 0; i < s.nodes; ++i) {
    const std::array<P3, 2> seg{s.apex(), s.v[i]};
    if (!degenerate(seg) && f(Pts(seg.data(), 2))) return;
  }
}

bool low_solid_overlap(const Low& l, const Solid& s) {
  if (l.np == 0 || solid_face_separates(s, l.vertices())) return false;
  bool hit = false;
  for_each_piece(l, [&](Pts a) {
    for_each_solid_piece(s, [&](Pts b) { return hit = relative_interiors_meet(a, b); });
    return hit;
  });
  return hit;
}

bool lows_overlap(const Low& x, const Low& y) {
  bool hit = false;
  for_each_piece(x, [&](Pts a) {
    for_each_piece(y, [&](Pts b) { return hit = relative_interiors_meet(a, b); });
    return hit;
  });
  return hit;
}

CGAL::Bbox_3 cell_box(const MeshArrays& m, std::size_t c) {
  const auto n = m.cell(c);
  const auto& p0 = m.points[n[0]];
  double lo[3] = {p0[0], p0[1], p0[2]}, hi[3] = {p0[0], p0[1], p0[2]};
  for (index_t i : n)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], m.points[i][k]), hi[k] = std::max(hi[k], m.points[i][k]);
  return {lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]};
}

std::array<double, 3> centroid(const MeshArrays& m, std::size_t c) {
  std::array<double, 3> g{0, 0, 0};
  const auto n = m.cell(c);
  for (index_t i : n)
    for (int k = 0; k < 3; ++k) g[k] += m.points[i][k] / static_cast<double>(n.size());
  return g;
}

using Pair = std::pair<std::uint32_t, std::uint32_t>;

/// Collects candidate pairs from the box callbacks and decides them in chunks, on two threads
/// (the caller's and one more) once a chunk is full: memory stays bounded (a million tets give
/// some 45 million candidate pairs) and the order of the result does not depend on the threads.
template <class Decide>
class PairSink {
 public:
  explicit PairSink(Decide decide) : decide_(std::move(decide)) { buf_.reserve(kChunk); }
  void add(std::uint32_t a, std::uint32_t b) {
    buf_.emplace_back(a, b);
    if (buf_.size() == kChunk) flush();
  }
  void flush() {
    heartbeat("candidate pairs decided", candidates_ & ~std::size_t{4095});
    candidates_ += buf_.size();
    const std::size_t nthreads = buf_.size() >= 20000 ? 2 : 1;
    std::vector<Pair> found[2];
    auto work = [&](std::size_t t) {
      const std::size_t b = buf_.size() * t / nthreads, e = buf_.size() * (t + 1) / nthreads;
      for (std::size_t i = b; i < e; ++i)
        if (decide_(buf_[i].first, buf_[i].second)) found[t].push_back(buf_[i]);
    };
    if (nthreads == 1) {
      work(0);
    } else {
      std::thread th(work, 1);
      work(0);
      th.join();
    }
    for (auto& f : found) bad_.insert(bad_.end(), f.begin(), f.end());
    buf_.clear();
  }
  /// The overlapping pairs, sorted (after the last flush).
  std::vector<Pair> result() {
    flush();
    std::sort(bad_.begin(), bad_.end());
    bad_.erase(std::unique(bad_.begin(), bad_.end()), bad_.end());
    return bad_;
  }
  [[nodiscard]] std::size_t candidates() const { return candidates_; }

 private:
  static constexpr std::size_t kChunk = 1 << 20;
  Decide decide_;
  std::vector<Pair> buf_, bad_;
  std::size_t candidates_ = 0;
};

void report(const MeshArrays& m, Verdict& v, const std::vector<Pair>& bad, const char* kind, const char* what) {
  for (const auto& [a, b] : bad) {
    Offender o;
    o.kind = kind;
    o.cells = {static_cast<index_t>(a), static_cast<index_t>(b)};
    o.points = {centroid(m, a), centroid(m, b)};
    o.detail = fmt::format("{} {} and {} intersect", what, m.typed_cell_name(a), m.typed_cell_name(b));
    v.add(std::move(o));
  }
}
}  // namespace

bool cells_overlap(const MeshArrays& m, std::size_t a, std::size_t b) {
  if (a == b) return false;
  const int da = dimension(m.cell_types[a]), db = dimension(m.cell_types[b]);
  if (da < db) return cells_overlap(m, b, a);
  if (da == 3 && db == 3) return solids_overlap(make_solid(m, a), make_solid(m, b));
  if (da == 3) return low_solid_overlap(make_low(m, b), make_solid(m, a));
  return lows_overlap(make_low(m, a), make_low(m, b));
}

std::vector<std::pair<std::size_t, std::size_t>> overlapping_pairs(const MeshArrays& m, const std::vector<char>* side,
                                                                   std::size_t* candidates) {
  // 3D cells: half-open boxes, so that cells whose interiors meet have boxes whose interiors
  // meet, and neighbours that only touch (a grid) are not even proposed. Lower-dimensional
  // cells: closed boxes (a flat cell's half-open box is empty). With sides, only boxes of
  // different sides are intersected.
  std::vector<Box> solids[3], lows[3];  // by side (0 when there are no sides)
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const int sd = side ? (*side)[c] : 0;
    if (side && sd != 1 && sd != 2) continue;
    (dimension(m.cell_types[c]) == 3 ? solids : lows)[sd].emplace_back(cell_box(m, c), static_cast<std::uint32_t>(c));
  }
  PairSink sink([&m](std::size_t a, std::size_t b) { return cells_overlap(m, a, b); });
  auto keep = [&](const Box& a, const Box& b) {
    const std::uint32_t ia = a.info(), ib = b.info();
    sink.add(std::min(ia, ib), std::max(ia, ib));
  };
  const std::ptrdiff_t cutoff = 10;
  using CGAL::Box_intersection_d::CLOSED;
  using CGAL::Box_intersection_d::HALF_OPEN;
  auto cross = [&](std::vector<Box>& a, std::vector<Box>& b, CGAL::Box_intersection_d::Topology t) {
    if (!a.empty() && !b.empty()) CGAL::box_intersection_d(a.begin(), a.end(), b.begin(), b.end(), keep, cutoff, t);
  };
  if (!side) {
    CGAL::box_self_intersection_d(solids[0].begin(), solids[0].end(), keep, cutoff, HALF_OPEN);
    CGAL::box_self_intersection_d(lows[0].begin(), lows[0].end(), keep, cutoff, CLOSED);
    cross(lows[0], solids[0], CLOSED);
  } else {
    cross(solids[1], solids[2], HALF_OPEN);
    cross(lows[1], lows[2], CLOSED);
    cross(lows[1], solids[2], CLOSED);
    cross(lows[2], solids[1], CLOSED);
  }
  const auto bad = sink.result();
  if (candidates) *candidates = sink.candidates();
  return {bad.begin(), bad.end()};
}

Verdict check_overlap(const MeshArrays& m, std::size_t max_offenders) {
  Verdict v;
  v.max_offenders = max_offenders;
  v.oracle = "overlap";
  std::size_t candidates = 0;
  const auto bad = overlapping_pairs(m, nullptr, &candidates);
  v.tallies["candidate_pairs"] = candidates;
  std::vector<Pair> solid, mixed, low;
  for (const auto& [a, b] : bad) {
    const int da = dimension(m.cell_types[a]), db = dimension(m.cell_types[b]);
    (da == 3 && db == 3 ? solid : da == 3 || db == 3 ? mixed : low)
        .emplace_back(static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b));
  }
  report(m, v, solid, "cells_overlap", "the interiors of");
  report(m, v, mixed, "cell_crosses_volume", "the relative interior and the interior of");
  report(m, v, low, "surface_cells_overlap", "the relative interiors of");
  return v;
}

}  // namespace nhmd::ref
