// Exact fallbacks of the predicates: the determinants evaluated in GMP rationals (every
// finite double is a dyadic rational, so mpq_set_d is exact), with per-thread scratch values.
#include "geometry/predicates.hpp"

#include <gmp.h>

#include <atomic>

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

}  // namespace

int orient2d_exact(const Point2& a, const Point2& b, const Point2& c) {
  // Exact zeros that are common in structured meshes and on degenerate rays (a repeated
  // point, three points on one axis-parallel line) are decided without rationals.
  if (a == b || b == c || c == a) return 0;
  if ((a[0] == b[0] && b[0] == c[0]) || (a[1] == b[1] && b[1] == c[1])) return 0;
  g_exact2.fetch_add(1, std::memory_order_relaxed);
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
