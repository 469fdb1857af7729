// Exact fallbacks of the predicates. For coordinates whose magnitudes lie in [2^-200, 2^200]
// (or are 0) the determinants are evaluated in floating-point expansions (expansion.hpp): every
// input is then a multiple of 2^-252, so no product or roundoff term of the evaluation can
// underflow, and none can overflow. Outside that range they are evaluated in GMP rationals
// (every finite double is a dyadic rational, so mpq_set_d is exact), with per-thread scratch.
#include "geometry/predicates.hpp"

#include <gmp.h>

#include <atomic>
#include <initializer_list>

#include "geometry/expansion.hpp"

namespace nhmd::geo {
namespace {

std::atomic<unsigned long long> g_exact2{0}, g_exact3{0};

/// Per-thread GMP scratch: initialised once, reused, freed at thread exit.
struct Scratch {
  mpq_t v[16];
  Scratch() {
    for (auto& q : v) mpq_init(q);
  }
  ~Scratch() {
    for (auto& q : v) mpq_clear(q);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
};
Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

// r = x - y, for doubles, exactly.
void diff(mpq_t r, double x, double y, mpq_t tmp) {
  mpq_set_d(r, x);
  mpq_set_d(tmp, y);
  mpq_sub(r, r, tmp);
}

// True if |x| is 0 or in [2^-200, 2^200] for every coordinate: the range the expansion path
// is exact in.
template <class... P>
bool expansion_safe(const P&... p) {
  bool ok = true;
  for (const auto* q : {&p...})
    for (double x : *q) {
      const double m = std::fabs(x);
      ok = ok && (m == 0 || (m >= 0x1p-200 && m <= 0x1p200));
    }
  return ok;
}

namespace ex = expansion;

// An exact difference as an expansion (1 or 2 components).
int diff_expansion(double x, double y, double* h) {
  double hi, lo;
  ex::two_diff(x, y, hi, lo);
  if (lo == 0) {
    h[0] = hi;
    return 1;
  }
  h[0] = lo;
  h[1] = hi;
  return 2;
}

// h = e * f (room for 2 * ne * nf); returns the length.
int product(const double* e, int ne, const double* f, int nf, double* h) {
  double acc[64], part[64], next[64];
  int na = ex::scale(e, ne, f[0], acc);
  for (int j = 1; j < nf; ++j) {
    const int np = ex::scale(e, ne, f[j], part);
    na = ex::sum(acc, na, part, np, next);
    for (int k = 0; k < na; ++k) acc[k] = next[k];
  }
  for (int k = 0; k < na; ++k) h[k] = acc[k];
  return na;
}

int orient2d_expansion(const Point2& a, const Point2& b, const Point2& c) {
  double ux[2], uy[2], vx[2], vy[2], l[8], r[8], d[16];
  const int nux = diff_expansion(b[0], a[0], ux), nuy = diff_expansion(b[1], a[1], uy);
  const int nvx = diff_expansion(c[0], a[0], vx), nvy = diff_expansion(c[1], a[1], vy);
  const int nl = product(ux, nux, vy, nvy, l);
  int nr = product(uy, nuy, vx, nvx, r);
  for (int k = 0; k < nr; ++k) r[k] = -r[k];
  return ex::sign(d, ex::sum(l, nl, r, nr, d));
}

int orient3d_expansion(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  double u[3][2], v[3][2], w[3][2];
  int nu[3], nv[3], nw[3];
  for (int k = 0; k < 3; ++k) {
    nu[k] = diff_expansion(b[k], a[k], u[k]);
    nv[k] = diff_expansion(c[k], a[k], v[k]);
    nw[k] = diff_expansion(d[k], a[k], w[k]);
  }
  // det(u, v, w) = sum over k of u_k (v_i w_j - v_j w_i)
  double acc[192], next[192], vw[8], wv[8], m[16], t[64];
  int na = 1;
  acc[0] = 0;
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const int n1 = product(v[i], nv[i], w[j], nw[j], vw);
    const int n2 = product(v[j], nv[j], w[i], nw[i], wv);
    for (int q = 0; q < n2; ++q) wv[q] = -wv[q];
    const int nm = ex::sum(vw, n1, wv, n2, m);
    const int nt = product(m, nm, u[k], nu[k], t);
    na = ex::sum(acc, na, t, nt, next);
    for (int q = 0; q < na; ++q) acc[q] = next[q];
  }
  return ex::sign(acc, na);
}

}  // namespace

int orient2d_exact(const Point2& a, const Point2& b, const Point2& c) {
  // Exact zeros that are common in structured meshes and on degenerate rays (a repeated
  // point, three points on one axis-parallel line) are decided without rationals.
  if (a == b || b == c || c == a) return 0;
  if ((a[0] == b[0] && b[0] == c[0]) || (a[1] == b[1] && b[1] == c[1])) return 0;
  g_exact2.fetch_add(1, std::memory_order_relaxed);
  if (expansion_safe(a, b, c)) return orient2d_expansion(a, b, c);
  Scratch& s = scratch();
  mpq_t *ux = &s.v[0], *uy = &s.v[1], *vx = &s.v[2], *vy = &s.v[3], *t = &s.v[4], *l = &s.v[5], *r = &s.v[6];
  diff(*ux, b[0], a[0], *t);
  diff(*uy, b[1], a[1], *t);
  diff(*vx, c[0], a[0], *t);
  diff(*vy, c[1], a[1], *t);
  mpq_mul(*l, *ux, *vy);
  mpq_mul(*r, *uy, *vx);
  return mpq_cmp(*l, *r) > 0 ? 1 : (mpq_cmp(*l, *r) < 0 ? -1 : 0);
}

int orient3d_exact(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  // Exact zeros without rationals: a repeated point, or four points in one axis-parallel plane.
  if (a == b || a == c || a == d || b == c || b == d || c == d) return 0;
  for (int k = 0; k < 3; ++k)
    if (a[k] == b[k] && b[k] == c[k] && c[k] == d[k]) return 0;
  g_exact3.fetch_add(1, std::memory_order_relaxed);
  if (expansion_safe(a, b, c, d)) return orient3d_expansion(a, b, c, d);
  Scratch& s = scratch();
  mpq_t* u = &s.v[0];  // b - a
  mpq_t* v = &s.v[3];  // c - a
  mpq_t* w = &s.v[6];  // d - a
  mpq_t *t = &s.v[9], *m = &s.v[10], *acc = &s.v[11];
  for (int k = 0; k < 3; ++k) {
    diff(u[k], b[k], a[k], *t);
    diff(v[k], c[k], a[k], *t);
    diff(w[k], d[k], a[k], *t);
  }
  // det(u, v, w) = u . (v x w)
  mpq_set_ui(*acc, 0, 1);
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    mpq_mul(*m, v[i], w[j]);
    mpq_mul(*t, v[j], w[i]);
    mpq_sub(*m, *m, *t);
    mpq_mul(*m, *m, u[k]);
    mpq_add(*acc, *acc, *m);
  }
  return mpq_sgn(*acc);
}

PredicateStats predicate_stats() {
  return {g_exact2.load(std::memory_order_relaxed), g_exact3.load(std::memory_order_relaxed)};
}

}  // namespace nhmd::geo
