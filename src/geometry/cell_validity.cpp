// Whole-cell validity (see cell_validity.hpp): the Bezier coefficients of the Jacobian
// determinant of hexahedra, prisms and pyramids, and their subdivision.
//
// The determinant J = det(x_u, x_v, x_w) is a product of three vector factors, each a
// Bernstein polynomial of degree 0 or 1 per parameter whose control vectors are differences of
// nodes. The product of Bernstein polynomials of degrees 0/1/1 along a parameter is one of
// degree 2 whose coefficient i is the sum of the products of factor coefficients whose indices
// add up to i, divided by binomial(2, i). So every Bezier coefficient of J is 2^-s times a sum
// of at most 8 determinants of node differences (s = number of parameters with index 1).
#include "geometry/cell_validity.hpp"

#include <gmpxx.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/predicates.hpp"

namespace nhmd::geo {
namespace {

/// A control vector of a factor: p[hi] - p[lo].
struct Diff {
  std::uint8_t hi, lo;
};
/// One determinant of a coefficient: det(a, b, c).
struct Term {
  Diff a, b, c;
};
struct Coefficient {
  std::array<Term, 8> terms{};
  std::uint8_t num_terms = 0;
  std::uint8_t shift = 0;  // the coefficient is 2^-shift * sum of the determinants
};

/// The Bezier coefficients of J of one cell type on a grid of n[0] x n[1] x n[2] entries.
/// Along a `split` parameter the entries are the Bernstein coefficients of degree 2 (three),
/// subdivided by de Casteljau; the prism's first parameter is instead its triangle, on which J
/// is linear: its entries are J at the three triangle corners and are never subdivided.
struct Layout {
  std::array<int, 3> n{1, 1, 1};
  std::array<bool, 3> split{false, false, false};
  int count = 0;
  std::array<Coefficient, 27> c{};
  [[nodiscard]] int index(int i, int j, int k) const { return (i * n[1] + j) * n[2] + k; }
};

// Reference coordinates (0/1 per parameter) -> local node, in Gmsh's order (cell_type.hpp):
// hexahedron 0 (0,0,0), 1 (1,0,0), 2 (1,1,0), 3 (0,1,0), then 4..7 the same at w = 1;
// pyramid base 0..3 as the hexahedron's bottom, apex 4; prism triangle 0, 1, 2 at the bottom
// (node 1 along u, node 2 along v) and 3, 4, 5 above them.
constexpr std::uint8_t quad_node(int u, int v) { return static_cast<std::uint8_t>(v ? (u ? 2 : 3) : (u ? 1 : 0)); }
constexpr std::uint8_t hex_node(int u, int v, int w) { return static_cast<std::uint8_t>(quad_node(u, v) + 4 * w); }

Layout hex_layout() {
  Layout L;
  L.n = {3, 3, 3};
  L.split = {true, true, true};
  L.count = 27;
  // x_u is constant in u and bilinear in (v, w): control vectors Xu[v][w]; likewise Xv[u][w], Xw[u][v].
  const auto Xu = [](int v, int w) { return Diff{hex_node(1, v, w), hex_node(0, v, w)}; };
  const auto Xv = [](int u, int w) { return Diff{hex_node(u, 1, w), hex_node(u, 0, w)}; };
  const auto Xw = [](int u, int v) { return Diff{hex_node(u, v, 1), hex_node(u, v, 0)}; };
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        Coefficient& c = L.c[L.index(i, j, k)];
        c.shift = static_cast<std::uint8_t>((i == 1) + (j == 1) + (k == 1));
        // u index: alpha (of Xv) + beta (of Xw) = i; v: gamma (Xu) + delta (Xw) = j;
        // w: eps (Xu) + zeta (Xv) = k.
        for (int alpha = 0; alpha < 2; ++alpha)
          for (int gamma = 0; gamma < 2; ++gamma)
            for (int eps = 0; eps < 2; ++eps) {
              const int beta = i - alpha, delta = j - gamma, zeta = k - eps;
              if (beta < 0 || beta > 1 || delta < 0 || delta > 1 || zeta < 0 || zeta > 1) continue;
              c.terms[c.num_terms++] = {Xu(gamma, eps), Xv(alpha, zeta), Xw(beta, delta)};
            }
      }
  return L;
}

// Pyramid: x(u, v, w) = (1 - w) B(u, v) + w p4 with B the bilinear base. In the reference
// coordinates of Gmsh's rational pyramid, xi = (2u - 1)(1 - w), eta = (2v - 1)(1 - w), zeta = w,
// the determinant is det(B_u, B_v, p4 - B) / 4: bi-quadratic in (u, v), constant in w.
Layout pyramid_layout() {
  Layout L;
  L.n = {3, 3, 1};
  L.split = {true, true, false};
  L.count = 9;
  const auto Bu = [](int v) { return Diff{quad_node(1, v), quad_node(0, v)}; };
  const auto Bv = [](int u) { return Diff{quad_node(u, 1), quad_node(u, 0)}; };
  const auto P = [](int u, int v) { return Diff{4, quad_node(u, v)}; };
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      Coefficient& c = L.c[L.index(i, j, 0)];
      c.shift = static_cast<std::uint8_t>((i == 1) + (j == 1));
      // u index: alpha (of Bv) + beta (of P) = i; v index: gamma (of Bu) + delta (of P) = j.
      for (int alpha = 0; alpha < 2; ++alpha)
        for (int gamma = 0; gamma < 2; ++gamma) {
          const int beta = i - alpha, delta = j - gamma;
          if (beta < 0 || beta > 1 || delta < 0 || delta > 1) continue;
          c.terms[c.num_terms++] = {Bu(gamma), Bv(alpha), P(beta, delta)};
        }
    }
  return L;
}

// Prism: x = sum_a lambda_a ((1 - w) p_a + w p_{a+3}). x_xi, x_eta are constant on the triangle
// and linear in w; x_w = p_{a+3} - p_a at triangle corner a. J is linear on the triangle: entry
// (a, k) is the k-th Bernstein coefficient (degree 2 in w) of J at triangle corner a.
Layout prism_layout() {
  Layout L;
  L.n = {3, 3, 1};
  L.split = {false, true, false};
  L.count = 9;
  const Diff Xxi[2] = {{1, 0}, {4, 3}}, Xeta[2] = {{2, 0}, {5, 3}};
  for (int a = 0; a < 3; ++a)
    for (int k = 0; k < 3; ++k) {
      Coefficient& c = L.c[L.index(a, k, 0)];
      c.shift = static_cast<std::uint8_t>(k == 1);
      const Diff Z{static_cast<std::uint8_t>(a + 3), static_cast<std::uint8_t>(a)};
      for (int alpha = 0; alpha < 2; ++alpha) {
        const int beta = k - alpha;
        if (beta < 0 || beta > 1) continue;
        c.terms[c.num_terms++] = {Xxi[alpha], Xeta[beta], Z};
      }
    }
  return L;
}

const Layout& layout(CellType t) {
  static const Layout hex = hex_layout(), prism = prism_layout(), pyramid = pyramid_layout();
  switch (t) {
    case CellType::hexahedron: return hex;
    case CellType::prism: return prism;
    case CellType::pyramid: return pyramid;
    default: break;
  }
  throw std::logic_error("cell_validity: no Bezier layout for " + std::string(name(t)));
}

void check_arguments(CellType type, std::span<const Vec3> nodes, const char* who) {
  if (dimension(type) != 3)
    throw std::invalid_argument(std::string(who) + ": " + std::string(name(type)) + " is not a 3D cell type");
  if (nodes.size() != static_cast<std::size_t>(num_nodes(type)))
    throw std::invalid_argument(std::string(who) + ": " + std::string(name(type)) + " needs " +
                                std::to_string(num_nodes(type)) + " nodes, got " + std::to_string(nodes.size()));
}

// ---------------------------------------------------------------------------------------------
// Corners. The value of J at a corner of the reference cell is one determinant of the three
// edge vectors there (a corner Bezier coefficient), so its sign is one orient3d.

/// Exact sign of J at every corner, as Verdict's corner tets: +1 all positive, 0 one flat, -1 one negative.
int corner_sign(CellType t, std::span<const Vec3> p) {
  int worst = 1;
  const auto take = [&](int s) { worst = std::min(worst, s); };
  switch (t) {
    case CellType::tetrahedron: take(orient3d(p[0], p[1], p[2], p[3])); break;
    case CellType::hexahedron:
      for (int u = 0; u < 2; ++u)
        for (int v = 0; v < 2; ++v)
          for (int w = 0; w < 2; ++w) {
            // Edge vectors along +u, +v, +w are +-(neighbour - corner): det picks the sign of each.
            const int s = (u ? -1 : 1) * (v ? -1 : 1) * (w ? -1 : 1);
            take(s * orient3d(p[hex_node(u, v, w)], p[hex_node(1 - u, v, w)], p[hex_node(u, 1 - v, w)],
                              p[hex_node(u, v, 1 - w)]));
          }
      break;
    case CellType::pyramid:
      for (int u = 0; u < 2; ++u)
        for (int v = 0; v < 2; ++v) {
          const int s = (u ? -1 : 1) * (v ? -1 : 1);
          take(s * orient3d(p[quad_node(u, v)], p[quad_node(1 - u, v)], p[quad_node(u, 1 - v)], p[4]));
        }
      break;
    case CellType::prism:
      // det(p1 - p0, p2 - p0, .) = det(p_{a+1} - p_a, p_{a+2} - p_a, .) for a cyclic triangle order.
      for (int a = 0; a < 3; ++a) {
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        take(orient3d(p[a], p[b], p[c], p[a + 3]));
        take(orient3d(p[a + 3], p[c + 3], p[b + 3], p[a]));
      }
      break;
    default: break;
  }
  return worst;
}

// ---------------------------------------------------------------------------------------------
// Floating-point coefficients with an error bound.
//
// Proof of the bound (Higham's gamma_n = n eps / (1 - n eps), eps = 2^-53). A coefficient is
// 2^-s sum of at most 8 determinants, i.e. of n <= 48 signed triple products a_i b_j c_k of node
// differences. Each difference is rounded once and each product twice: the computed product is
// t (1 + theta_5). Recursive summation of n terms adds theta_{n-1}: |S^ - S| <= gamma_{n+4} sum|t|,
// and sum|t| <= P^ / ((1 - gamma_{n-1})(1 - gamma_5)) with P^ the computed sum of |t^|. For
// n = 48 this is below 53 eps (1 + 1e-13) P^ <= 2^-47 P^ (64 eps), and 2^-47 P^ is exact.
// This assumes no underflow or overflow: with every coordinate 0 or of magnitude in
// [2^-200, 2^200], non-zero differences are multiples of 2^-252 and at most 2^201, products lie
// in [2^-757, 2^604], and the subdivision below stays far from both ends (48 halvings).
struct Bounded {
  double v = 0, e = 0;  // |exact - v| <= e
};
constexpr double kEps = 0x1p-53;

bool filter_range_ok(std::span<const Vec3> p) {
  for (const Vec3& q : p)
    for (double x : q) {
      const double m = std::fabs(x);
      if (!(m == 0 || (m >= 0x1p-200 && m <= 0x1p200))) return false;
    }
  return true;
}

Bounded float_coefficient(const Coefficient& c, std::span<const Vec3> p) {
  double s = 0, perm = 0;
  for (int t = 0; t < c.num_terms; ++t) {
    const Term& term = c.terms[t];
    const Vec3 a = sub(p[term.a.hi], p[term.a.lo]), b = sub(p[term.b.hi], p[term.b.lo]),
               d = sub(p[term.c.hi], p[term.c.lo]);
    const double prods[6] = {(a[0] * b[1]) * d[2], (a[0] * b[2]) * d[1], (a[1] * b[2]) * d[0],
                             (a[1] * b[0]) * d[2], (a[2] * b[0]) * d[1], (a[2] * b[1]) * d[0]};
    s += prods[0];
    s -= prods[1];
    s += prods[2];
    s -= prods[3];
    s += prods[4];
    s -= prods[5];
    for (double x : prods) perm += std::fabs(x);
  }
  const double w = std::ldexp(1.0, -c.shift);
  return {s * w, perm * 0x1p-47 * w};
}

// The arithmetic of the subdivision, for the two number types.
struct FloatOps {
  using Num = Bounded;
  /// +1 / -1 certainly positive / negative, 2 unknown (never an exact 0 claimed).
  static int sign(const Num& x) { return x.v > x.e ? 1 : (-x.v > x.e ? -1 : 2); }
  static Num mid(const Num& x, const Num& y) {
    Num r;
    r.v = (x.v + y.v) * 0.5;  // |fl - (x+y)/2| <= eps |r.v|: add it, then round the bound up
    r.e = ((x.e + y.e) * 0.5 + 2 * kEps * std::fabs(r.v)) * (1 + 4 * kEps);
    return r;
  }
  /// de Casteljau at 1/2 on one quadratic: (a, b, c) -> left (a, ab, m), right (m, bc, c).
  static void split3(const Num& a, const Num& b, const Num& c, Num* left, Num* right) {
    const Num ab = mid(a, b), bc = mid(b, c), m = mid(ab, bc);
    left[0] = a, left[1] = ab, left[2] = m;
    right[0] = m, right[1] = bc, right[2] = c;
  }
};
struct ExactOps {
  using Num = mpz_class;
  static int sign(const Num& x) { return sgn(x); }
  /// The same subdivision scaled by 4 (a uniform positive factor per box keeps every sign).
  static void split3(const Num& a, const Num& b, const Num& c, Num* left, Num* right) {
    const Num m = a + 2 * b + c;
    left[0] = 4 * a, left[1] = 2 * (a + b), left[2] = m;
    right[0] = m, right[1] = 2 * (b + c), right[2] = 4 * c;
  }
};

template <class Ops>
using Coefficients = std::array<typename Ops::Num, 27>;

/// Splits box `c` along parameter d into two.
template <class Ops>
void split_along(const Layout& L, int d, const Coefficients<Ops>& c, Coefficients<Ops>& lo, Coefficients<Ops>& hi) {
  lo = c;
  hi = c;
  const int other1 = (d + 1) % 3, other2 = (d + 2) % 3;
  for (int x = 0; x < L.n[other1]; ++x)
    for (int y = 0; y < L.n[other2]; ++y) {
      std::array<int, 3> ix{};
      ix[other1] = x;
      ix[other2] = y;
      int at[3];
      for (int k = 0; k < 3; ++k) {
        ix[d] = k;
        at[k] = L.index(ix[0], ix[1], ix[2]);
      }
      typename Ops::Num l[3], r[3];
      Ops::split3(c[at[0]], c[at[1]], c[at[2]], l, r);
      for (int k = 0; k < 3; ++k) {
        lo[at[k]] = l[k];
        hi[at[k]] = r[k];
      }
    }
}

/// True if entry g is a value of J at a point (a corner of the box along every split parameter).
bool is_corner(const Layout& L, int g) {
  const int idx[3] = {g / (L.n[1] * L.n[2]), (g / L.n[2]) % L.n[1], g % L.n[2]};
  for (int d = 0; d < 3; ++d)
    if (L.split[d] && idx[d] == 1) return false;
  return true;
}

/// Positivity of J by subdivision. For FloatOps an `undecided` means "the floating-point
/// bounds did not decide" (the caller then goes exact).
template <class Ops>
CellValidity subdivide(const Layout& L, const Coefficients<Ops>& root) {
  struct Box {
    Coefficients<Ops> c;
    int depth;
  };
  std::vector<Box> stack;
  stack.push_back({root, 0});
  bool undecided = false;
  int boxes = 0;
  while (!stack.empty()) {
    Box box = std::move(stack.back());
    stack.pop_back();
    if (++boxes > kMaxSubdivisionBoxes) return CellValidity::undecided;
    bool all_positive = true;
    for (int g = 0; g < L.count; ++g) {
      const int s = Ops::sign(box.c[g]);
      if (s != 1) all_positive = false;
      if ((s == 0 || s == -1) && is_corner(L, g)) return CellValidity::invalid;  // J <= 0 at a point
    }
    if (all_positive) continue;
    if (box.depth == kMaxSubdivisionDepth) {
      undecided = true;
      continue;
    }
    std::vector<Coefficients<Ops>> parts{box.c};
    for (int d = 0; d < 3; ++d) {
      if (!L.split[d]) continue;
      std::vector<Coefficients<Ops>> next(parts.size() * 2);
      for (std::size_t q = 0; q < parts.size(); ++q) split_along<Ops>(L, d, parts[q], next[2 * q], next[2 * q + 1]);
      parts = std::move(next);
    }
    for (auto& part : parts) stack.push_back({std::move(part), box.depth + 1});
  }
  return undecided ? CellValidity::undecided : CellValidity::valid;
}

// ---------------------------------------------------------------------------------------------
// Exact coefficients in GMP integers: with E the smallest exponent of the cell's coordinates
// (x = m 2^e, m an integer of at most 53 bits), every coordinate is the integer x 2^-E.

std::vector<std::array<mpz_class, 3>> integer_coordinates(std::span<const Vec3> p) {
  int E = 0;
  bool any = false;
  for (const Vec3& q : p)
    for (double x : q)
      if (x != 0) {
        int k;
        std::frexp(x, &k);
        E = any ? std::min(E, k - 53) : k - 53;
        any = true;
      }
  std::vector<std::array<mpz_class, 3>> r(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int d = 0; d < 3; ++d) {
      const double x = p[i][d];
      if (x == 0) continue;
      int k;
      const double f = std::frexp(x, &k);
      mpz_class m(std::ldexp(f, 53));  // an integer below 2^53 in magnitude: exact
      mpz_mul_2exp(m.get_mpz_t(), m.get_mpz_t(), static_cast<mp_bitcnt_t>(k - 53 - E));
      r[i][d] = m;
    }
  return r;
}

/// Coefficients scaled by 2^max_shift, so that they are integers.
Coefficients<ExactOps> exact_coefficients(const Layout& L, std::span<const Vec3> p) {
  const auto P = integer_coordinates(p);
  int max_shift = 0;
  for (int g = 0; g < L.count; ++g) max_shift = std::max<int>(max_shift, L.c[g].shift);
  Coefficients<ExactOps> out;
  for (int g = 0; g < L.count; ++g) {
    const Coefficient& c = L.c[g];
    mpz_class s = 0;
    for (int t = 0; t < c.num_terms; ++t) {
      const Term& term = c.terms[t];
      mpz_class a[3], b[3], d[3];
      for (int k = 0; k < 3; ++k) {
        a[k] = P[term.a.hi][k] - P[term.a.lo][k];
        b[k] = P[term.b.hi][k] - P[term.b.lo][k];
        d[k] = P[term.c.hi][k] - P[term.c.lo][k];
      }
      s += a[0] * (b[1] * d[2] - b[2] * d[1]) + a[1] * (b[2] * d[0] - b[0] * d[2]) + a[2] * (b[0] * d[1] - b[1] * d[0]);
    }
    mpz_mul_2exp(s.get_mpz_t(), s.get_mpz_t(), static_cast<mp_bitcnt_t>(max_shift - c.shift));
    out[g] = s;
  }
  return out;
}

/// The prism exactly and completely: J is linear on the triangle, so it is positive on the
/// cell iff each of the three quadratics q_a(w) = c0 (1-w)^2 + 2 c1 w (1-w) + c2 w^2 (Bernstein
/// form, triangle corner a) is positive on [0, 1]: c0 > 0, c2 > 0 and (c1 > 0 or c1^2 < c0 c2),
/// since for c1 <= 0 the minimum is (c0 c2 - c1^2) / (c0 - 2 c1 + c2) inside (0, 1).
CellValidity exact_prism(const Layout& L, const Coefficients<ExactOps>& c) {
  for (int a = 0; a < 3; ++a) {
    const mpz_class &c0 = c[L.index(a, 0, 0)], &c1 = c[L.index(a, 1, 0)], &c2 = c[L.index(a, 2, 0)];
    if (sgn(c0) <= 0 || sgn(c2) <= 0) return CellValidity::invalid;
    if (sgn(c1) <= 0 && c1 * c1 >= c0 * c2) return CellValidity::invalid;
  }
  return CellValidity::valid;
}

// ---------------------------------------------------------------------------------------------
// The measure: floating point, no error bound.

/// Lower bound of the minimum of J (refined around its smallest coefficients) and the smallest
/// value J takes at a box corner (an upper bound of its minimum).
std::pair<double, double> float_min_bound(const Layout& L, const std::array<double, 27>& root, double tol) {
  using C = std::array<double, 27>;
  struct Box {
    C c;
    int depth;
  };
  // Plain doubles through the exact-ops shape of the split (no bounds needed here).
  const auto split = [&](int d, const C& c, C& lo, C& hi) {
    lo = c;
    hi = c;
    const int o1 = (d + 1) % 3, o2 = (d + 2) % 3;
    for (int x = 0; x < L.n[o1]; ++x)
      for (int y = 0; y < L.n[o2]; ++y) {
        std::array<int, 3> ix{};
        ix[o1] = x;
        ix[o2] = y;
        int at[3];
        for (int k = 0; k < 3; ++k) {
          ix[d] = k;
          at[k] = L.index(ix[0], ix[1], ix[2]);
        }
        const double a = c[at[0]], b = c[at[1]], e = c[at[2]];
        const double ab = 0.5 * (a + b), be = 0.5 * (b + e), m = 0.5 * (ab + be);
        lo[at[0]] = a, lo[at[1]] = ab, lo[at[2]] = m;
        hi[at[0]] = m, hi[at[1]] = be, hi[at[2]] = e;
      }
  };
  double sampled = INFINITY, lower = INFINITY;
  std::vector<Box> stack{{root, 0}};
  int boxes = 0;
  while (!stack.empty()) {
    Box box = std::move(stack.back());
    stack.pop_back();
    double box_min = INFINITY;
    for (int g = 0; g < L.count; ++g) {
      box_min = std::min(box_min, box.c[g]);
      if (is_corner(L, g)) sampled = std::min(sampled, box.c[g]);
    }
    if (box_min >= sampled - tol) {
      lower = std::min(lower, box_min);
      continue;
    }
    if (box.depth == kMaxSubdivisionDepth || ++boxes > kMaxSubdivisionBoxes) {
      lower = std::min(lower, box_min);
      continue;
    }
    std::vector<C> parts{box.c};
    for (int d = 0; d < 3; ++d) {
      if (!L.split[d]) continue;
      std::vector<C> next(parts.size() * 2);
      for (std::size_t q = 0; q < parts.size(); ++q) split(d, parts[q], next[2 * q], next[2 * q + 1]);
      parts = std::move(next);
    }
    for (auto& part : parts) stack.push_back({part, box.depth + 1});
  }
  return {lower, sampled};
}

}  // namespace

CellValidity corner_validity(CellType type, std::span<const Vec3> nodes) {
  check_arguments(type, nodes, "corner_validity");
  return corner_sign(type, nodes) > 0 ? CellValidity::valid : CellValidity::invalid;
}

CellValidity whole_cell_validity(CellType type, std::span<const Vec3> nodes) {
  check_arguments(type, nodes, "whole_cell_validity");
  // J at the corners is exact and necessary; for a tet it is everything.
  if (corner_sign(type, nodes) <= 0) return CellValidity::invalid;
  if (type == CellType::tetrahedron) return CellValidity::valid;
  const Layout& L = layout(type);
  if (filter_range_ok(nodes)) {
    Coefficients<FloatOps> c;
    for (int g = 0; g < L.count; ++g) c[g] = float_coefficient(L.c[g], nodes);
    const CellValidity v = subdivide<FloatOps>(L, c);
    if (v != CellValidity::undecided) return v;
  }
  const Coefficients<ExactOps> c = exact_coefficients(L, nodes);
  if (type == CellType::prism) return exact_prism(L, c);
  return subdivide<ExactOps>(L, c);
}

double scaled_jacobian_bound(CellType type, std::span<const Vec3> nodes) {
  check_arguments(type, nodes, "scaled_jacobian_bound");
  if (type == CellType::tetrahedron) {
    const int s = orient3d(nodes[0], nodes[1], nodes[2], nodes[3]);
    return static_cast<double>(s);
  }
  const Layout& L = layout(type);
  std::array<double, 27> c{}, neg{};
  double scale = 0;
  for (int g = 0; g < L.count; ++g) {
    c[g] = float_coefficient(L.c[g], nodes).v;
    neg[g] = -c[g];
    scale = std::max(scale, std::fabs(c[g]));
  }
  if (scale == 0) return 0;
  const double tol = 1e-4 * scale;
  const double min_lower = float_min_bound(L, c, tol).first;
  const double max_upper = -float_min_bound(L, neg, tol).first;
  if (max_upper <= 0) return -1;
  return min_lower / max_upper;
}

}  // namespace nhmd::geo
