#include "generators/det_math.hpp"

namespace nhmd::gen {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

// Taylor series on |x| <= pi/4: 12 terms are far below one ulp there.
double sin_small(double x) {
  const double x2 = x * x;
  double term = x, sum = x;
  for (int n = 1; n < 12; ++n) {
    term *= -x2 / static_cast<double>((2 * n) * (2 * n + 1));
    sum += term;
  }
  return sum;
}
double cos_small(double x) {
  const double x2 = x * x;
  double term = 1.0, sum = 1.0;
  for (int n = 1; n < 12; ++n) {
    term *= -x2 / static_cast<double>((2 * n - 1) * (2 * n));
    sum += term;
  }
  return sum;
}

}  // namespace

std::pair<double, double> cos_sin_turns(double t) {
  // Reduce to [0, 1) turns, then to an octant r in [-1/8, 1/8] around a quarter q.
  double f = t - static_cast<double>(static_cast<long long>(t));
  if (f < 0) f += 1.0;
  const double scaled = f * 4.0;                       // quarters, exact
  long long q = static_cast<long long>(scaled + 0.5);  // nearest quarter
  const double r = (scaled - static_cast<double>(q)) * 0.25;  // turns in [-1/8, 1/8]
  q &= 3;
  const double x = r * kTwoPi;
  const double c = r == 0 ? 1.0 : cos_small(x);
  const double s = r == 0 ? 0.0 : sin_small(x);
  switch (q) {
    case 0: return {c, s};
    case 1: return {-s, c};
    case 2: return {-c, -s};
    default: return {s, -c};
  }
}

}  // namespace nhmd::gen
