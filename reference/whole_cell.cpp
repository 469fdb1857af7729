// whole_cell.hpp: Lagrange samples of the Jacobian -> Bezier coefficients -> subdivision, in
// CGAL's Interval_nt (certified filter) and Exact_rational. Shares no code with src/geometry.
//
// Degrees (the Lagrange grid of each type): the hexahedron's J is tri-quadratic on [0,1]^3 (3 x
// 3 x 3 points at 0, 1/2, 1); the prism's is linear on its triangle (x_xi and x_eta do not
// vary across it, x_zeta does linearly) and quadratic along its height (3 triangle corners x 3
// heights); the pyramid's (Gmsh's rational map, reference base [-1,1]^2 at zeta = 0, apex at
// zeta = 1) is bi-quadratic in the base coordinates and the same at every height along the
// lines to the apex, so it is sampled on the base (3 x 3 points at -1, 0, 1).
#include "reference/whole_cell.hpp"

#include <CGAL/Exact_rational.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace nhmd::ref {
namespace {

using Q = CGAL::Exact_rational;
using I = CGAL::Interval_nt<false>;  // needs CGAL::Protect_FPU_rounding around its use

template <class NT>
using V3 = std::array<NT, 3>;

template <class NT>
NT det(const V3<NT>& a, const V3<NT>& b, const V3<NT>& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

/// J at one reference point from the derivatives (dN/dr, dN/ds, dN/dt) of every shape function.
template <class NT>
using Derivatives = std::array<std::array<NT, 3>, 8>;  // dN_i/d(r, s, t) of up to 8 nodes

template <class NT>
NT jacobian(const std::vector<V3<NT>>& p, const Derivatives<NT>& dN) {
  V3<NT> d[3] = {{NT(0), NT(0), NT(0)}, {NT(0), NT(0), NT(0)}, {NT(0), NT(0), NT(0)}};
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) d[r][k] += dN[i][r] * p[i][k];
  return det(d[0], d[1], d[2]);
}

/// The grid of Bezier coefficients: n0 x n1 x n2, `split` along the quadratic directions.
template <class NT>
struct Grid {
  int n[3] = {1, 1, 1};
  bool split[3] = {false, false, false};
  std::vector<NT> c;
  [[nodiscard]] int at(int i, int j, int k) const { return (i * n[1] + j) * n[2] + k; }
};

/// Shape-function derivatives at a point, in Gmsh's node order and reference cells.
template <class NT>
Derivatives<NT> hex_dN(const NT& u, const NT& v, const NT& w) {
  static constexpr int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                       {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  Derivatives<NT> d;
  for (int i = 0; i < 8; ++i) {
    const NT fu = corner[i][0] ? u : NT(1) - u, fv = corner[i][1] ? v : NT(1) - v, fw = corner[i][2] ? w : NT(1) - w;
    const NT gu(corner[i][0] ? 1 : -1), gv(corner[i][1] ? 1 : -1), gw(corner[i][2] ? 1 : -1);
    d[i] = {gu * fv * fw, fu * gv * fw, fu * fv * gw};
  }
  return d;
}
template <class NT>
Derivatives<NT> prism_dN(const NT& r, const NT& s, const NT& t) {
  const NT lam[3] = {NT(1) - r - s, r, s};
  const int dr[3] = {-1, 1, 0}, ds[3] = {-1, 0, 1};
  Derivatives<NT> d;
  for (int a = 0; a < 3; ++a) {
    d[a] = {NT(dr[a]) * (NT(1) - t), NT(ds[a]) * (NT(1) - t), -lam[a]};
    d[a + 3] = {NT(dr[a]) * t, NT(ds[a]) * t, lam[a]};
  }
  return d;
}
/// Gmsh's linear pyramid, N_i = (1 + a_i xi - zeta)(1 + b_i eta - zeta) / (4 (1 - zeta)) for
/// the base, N_4 = zeta, at zeta = 0.
template <class NT>
Derivatives<NT> pyramid_base_dN(const NT& xi, const NT& eta) {
  static constexpr int sg[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  Derivatives<NT> d;
  for (int i = 0; i < 4; ++i) {
    const NT A = NT(1) + NT(sg[i][0]) * xi, B = NT(1) + NT(sg[i][1]) * eta;
    // d/dzeta at zeta = 0 of A' B' / (4 c), A' = A - zeta, B' = B - zeta, c = 1 - zeta: (A B - A - B) / 4.
    d[i] = {NT(sg[i][0]) * B / NT(4), NT(sg[i][1]) * A / NT(4), (A * B - A - B) / NT(4)};
  }
  d[4] = {NT(0), NT(0), NT(1)};
  return d;
}

/// Lagrange values (f0, f_half, f1) of a quadratic -> Bernstein coefficients, in place along dir d.
/// Calls f(at) for every line of the grid along direction d (the grid is quadratic along d):
/// at[k] is the index of the line's k-th coefficient.
template <class NT, class F>
void for_each_line(const Grid<NT>& g, int d, F&& f) {
  const int o1 = (d + 1) % 3, o2 = (d + 2) % 3;
  for (int x = 0; x < g.n[o1]; ++x)
    for (int y = 0; y < g.n[o2]; ++y) {
      int ix[3];
      ix[o1] = x;
      ix[o2] = y;
      int at[3];
      for (int k = 0; k < 3; ++k) {
        ix[d] = k;
        at[k] = g.at(ix[0], ix[1], ix[2]);
      }
      f(at);
    }
}

template <class NT>
void lagrange_to_bezier(Grid<NT>& g, int d) {
  for_each_line(g, d, [&](const int* at) {
    g.c[at[1]] = NT(2) * g.c[at[1]] - (g.c[at[0]] + g.c[at[2]]) / NT(2);
  });
}

template <class NT>
Grid<NT> bezier_grid(CellType type, std::span<const std::array<double, 3>> nodes) {
  std::vector<V3<NT>> p;
  for (const auto& q : nodes) p.push_back({NT(q[0]), NT(q[1]), NT(q[2])});
  Grid<NT> g;
  const NT half = NT(1) / NT(2);
  const NT lag[3] = {NT(0), half, NT(1)};
  if (type == CellType::hexahedron) {
    g.n[0] = g.n[1] = g.n[2] = 3;
    g.split[0] = g.split[1] = g.split[2] = true;
    g.c.resize(27);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) g.c[g.at(i, j, k)] = jacobian(p, hex_dN(lag[i], lag[j], lag[k]));
  } else if (type == CellType::prism) {
    g.n[0] = 3;
    g.n[1] = 3;
    g.split[1] = true;
    g.c.resize(9);
    const NT tri[3][2] = {{NT(0), NT(0)}, {NT(1), NT(0)}, {NT(0), NT(1)}};
    for (int a = 0; a < 3; ++a)
      for (int k = 0; k < 3; ++k) g.c[g.at(a, k, 0)] = jacobian(p, prism_dN(tri[a][0], tri[a][1], lag[k]));
  } else {  // pyramid
    g.n[0] = g.n[1] = 3;
    g.split[0] = g.split[1] = true;
    g.c.resize(9);
    const NT base[3] = {NT(-1), NT(0), NT(1)};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) g.c[g.at(i, j, 0)] = jacobian(p, pyramid_base_dN(base[i], base[j]));
  }
  for (int d = 0; d < 3; ++d)
    if (g.split[d]) lagrange_to_bezier(g, d);
  return g;
}

/// de Casteljau at 1/2 along d: (a, b, c) -> (a, (a+b)/2, m), (m, (b+c)/2, c).
template <class NT>
void bisect(const Grid<NT>& g, int d, Grid<NT>& lo, Grid<NT>& hi) {
  lo = g;
  hi = g;
  const NT half = NT(1) / NT(2);
  for_each_line(g, d, [&](const int* at) {
    const NT ab = (g.c[at[0]] + g.c[at[1]]) * half, bc = (g.c[at[1]] + g.c[at[2]]) * half, m = (ab + bc) * half;
    lo.c[at[1]] = ab;
    lo.c[at[2]] = m;
    hi.c[at[0]] = m;
    hi.c[at[1]] = bc;
  });
}

template <class NT>
std::vector<Grid<NT>> children(const Grid<NT>& g) {
  std::vector<Grid<NT>> parts{g};
  for (int d = 0; d < 3; ++d) {
    if (!g.split[d]) continue;
    std::vector<Grid<NT>> next;
    for (const auto& q : parts) {
      Grid<NT> lo, hi;
      bisect(q, d, lo, hi);
      next.push_back(std::move(lo));
      next.push_back(std::move(hi));
    }
    parts = std::move(next);
  }
  return parts;
}

/// A coefficient that is a value J takes (a corner of the box along every split direction).
template <class NT>
bool is_value(const Grid<NT>& g, int index) {
  const int ix[3] = {index / (g.n[1] * g.n[2]), (index / g.n[2]) % g.n[1], index % g.n[2]};
  for (int d = 0; d < 3; ++d)
    if (g.split[d] && ix[d] == 1) return false;
  return true;
}

// Certain signs: +1, -1, 0 (exactly zero), 2 (the number type cannot tell).
int certain_sign(const Q& x) { return CGAL::sign(x); }
int certain_sign(const I& x) {
  if (CGAL::certainly(x > 0)) return 1;
  if (CGAL::certainly(x < 0)) return -1;
  return 2;
}

template <class NT>
WholeCell decide(const Grid<NT>& root) {
  struct Box {
    Grid<NT> g;
    int depth;
  };
  std::vector<Box> todo{{root, 0}};
  bool undecided = false;
  int boxes = 0;
  while (!todo.empty()) {
    Box b = std::move(todo.back());
    todo.pop_back();
    if (++boxes > whole_cell_max_boxes) return WholeCell::undecided;
    bool positive = true;
    for (std::size_t i = 0; i < b.g.c.size(); ++i) {
      const int s = certain_sign(b.g.c[i]);
      if (s != 1) positive = false;
      if ((s == -1 || s == 0) && is_value(b.g, static_cast<int>(i))) return WholeCell::invalid;
    }
    if (positive) continue;
    if (b.depth == whole_cell_max_depth) {
      undecided = true;
      continue;
    }
    for (auto& c : children(b.g)) todo.push_back({std::move(c), b.depth + 1});
  }
  return undecided ? WholeCell::undecided : WholeCell::valid;
}

/// Lower bound of min J, refined where the coefficients lie more than tol below a value J takes.
double min_lower_bound(const Grid<double>& root, double tol) {
  struct Box {
    Grid<double> g;
    int depth;
  };
  std::vector<Box> todo{{root, 0}};
  double taken = INFINITY, lower = INFINITY;
  int boxes = 0;
  while (!todo.empty()) {
    Box b = std::move(todo.back());
    todo.pop_back();
    double m = INFINITY;
    for (std::size_t i = 0; i < b.g.c.size(); ++i) {
      m = std::min(m, b.g.c[i]);
      if (is_value(b.g, static_cast<int>(i))) taken = std::min(taken, b.g.c[i]);
    }
    if (m >= taken - tol || b.depth == whole_cell_max_depth || ++boxes > whole_cell_max_boxes) {
      lower = std::min(lower, m);
      continue;
    }
    for (auto& c : children(b.g)) todo.push_back({std::move(c), b.depth + 1});
  }
  return lower;
}

double ratio_of(const Grid<double>& g, double no_refine_above) {
  Grid<double> neg = g;
  double scale = 0, lo0 = INFINITY, hi0 = -INFINITY;
  for (double& x : neg.c) {
    scale = std::max(scale, std::fabs(x));
    lo0 = std::min(lo0, x);
    hi0 = std::max(hi0, x);
    x = -x;
  }
  if (scale == 0) return 0;
  if (hi0 > 0 && lo0 / hi0 >= no_refine_above) return lo0 / hi0;
  const double lo = min_lower_bound(g, 1e-4 * scale), hi = -min_lower_bound(neg, 1e-4 * scale);
  return hi > 0 ? lo / hi : -1.0;
}

}  // namespace

WholeCell whole_cell_validity(CellType type, std::span<const std::array<double, 3>> nodes) {
  {
    CGAL::Protect_FPU_rounding<true> guard;
    const WholeCell v = decide(bezier_grid<I>(type, nodes));
    if (v != WholeCell::undecided) return v;
  }
  return decide(bezier_grid<Q>(type, nodes));
}

double jacobian_ratio(CellType type, std::span<const std::array<double, 3>> nodes, double no_refine_above) {
  return ratio_of(bezier_grid<double>(type, nodes), no_refine_above);
}

std::pair<WholeCell, double> whole_cell_validity_and_ratio(CellType type, std::span<const std::array<double, 3>> nodes,
                                                           double no_refine_above) {
  WholeCell v;
  Grid<double> mid;
  {
    CGAL::Protect_FPU_rounding<true> guard;
    const Grid<I> g = bezier_grid<I>(type, nodes);
    v = decide(g);
    mid.c.resize(g.c.size());
    for (int d = 0; d < 3; ++d) {
      mid.n[d] = g.n[d];
      mid.split[d] = g.split[d];
    }
    for (std::size_t i = 0; i < g.c.size(); ++i) mid.c[i] = 0.5 * (g.c[i].inf() + g.c[i].sup());
  }
  if (v == WholeCell::undecided) v = decide(bezier_grid<Q>(type, nodes));
  return {v, ratio_of(mid, v == WholeCell::valid ? no_refine_above : INFINITY)};
}

}  // namespace nhmd::ref
