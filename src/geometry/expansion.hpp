// Exact floating-point expansion arithmetic (Shewchuk, "Adaptive Precision Floating-Point
// Arithmetic and Fast Robust Geometric Predicates", 1997): a number is held exactly as a sum of
// non-overlapping doubles in increasing magnitude, and sums and products of such sums stay
// exact. Used by the predicates' exact path (geometry/predicates.cpp) for inputs in the range
// where no intermediate can overflow or underflow; outside it the predicates use GMP.
// Requires IEEE double arithmetic with round-to-nearest (x86-64 SSE2, AArch64).
#pragma once
#include <cmath>

namespace nhmd::geo::expansion {

/// x + y == a + b exactly (x = fl(a + b)).
inline void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a, av = x - bv;
  y = (a - av) + (b - bv);
}

/// x + y == a - b exactly.
inline void two_diff(double a, double b, double& x, double& y) {
  x = a - b;
  const double bv = a - x, av = x + bv;
  y = (a - av) + (bv - b);
}

/// hi + lo == a, each with at most 26 significant bits (Dekker's split).
inline void split(double a, double& hi, double& lo) {
  constexpr double splitter = 134217729.0;  // 2^27 + 1
  const double c = splitter * a, big = c - a;
  hi = c - big;
  lo = a - hi;
}

/// x + y == a * b exactly (x = fl(a * b)).
inline void two_product(double a, double b, double& x, double& y) {
  x = a * b;
  double ahi, alo, bhi, blo;
  split(a, ahi, alo);
  split(b, bhi, blo);
  const double e1 = x - ahi * bhi, e2 = e1 - alo * bhi, e3 = e2 - ahi * blo;
  y = alo * blo - e3;
}

/// h = e + f (lengths ne, nf >= 1; h has room for ne + nf); zero components dropped; returns
/// the length of h (at least 1). Shewchuk's fast_expansion_sum_zeroelim, without reading past
/// the ends of e and f.
inline int sum(const double* e, int ne, const double* f, int nf, double* h) {
  int i = 0, j = 0, n = 0;
  auto smaller_e = [&] { return j >= nf || (i < ne && ((f[j] > e[i]) == (f[j] > -e[i]))); };
  double q;
  if (smaller_e()) q = e[i++];
  else q = f[j++];
  while (i < ne || j < nf) {
    const double next = smaller_e() ? e[i++] : f[j++];
    double qn, hh;
    two_sum(q, next, qn, hh);
    q = qn;
    if (hh != 0) h[n++] = hh;
  }
  if (q != 0 || n == 0) h[n++] = q;
  return n;
}

/// h = e * b (h has room for 2 * ne); zero components dropped; returns the length (>= 1).
/// Shewchuk's scale_expansion_zeroelim.
inline int scale(const double* e, int ne, double b, double* h) {
  int n = 0;
  double q, hh;
  two_product(e[0], b, q, hh);
  if (hh != 0) h[n++] = hh;
  for (int i = 1; i < ne; ++i) {
    double p1, p0, s;
    two_product(e[i], b, p1, p0);
    two_sum(q, p0, s, hh);
    if (hh != 0) h[n++] = hh;
    two_sum(p1, s, q, hh);  // p1 >= |s| in magnitude order: Fast_Two_Sum in Shewchuk, Two_Sum here
    if (hh != 0) h[n++] = hh;
  }
  if (q != 0 || n == 0) h[n++] = q;
  return n;
}

/// Sign of an expansion: that of its largest (last) component.
inline int sign(const double* e, int n) { return (e[n - 1] > 0) - (e[n - 1] < 0); }

}  // namespace nhmd::geo::expansion
