// Test cells for whole-cell validity, shared by the src and the reference tests: reference
// cells, a seeded finder of hexes folded inside with positive corners, the corpus's folded
// hex, the turned prism, and a dense floating-point sampling of the Jacobian determinant
// written here from the shape functions (Gmsh's reference cells; the pyramid's rational
// Bergot basis), sharing no code with src/geometry or reference/. Floating point: a finder
// and a cross-check, never the verdict under test.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "mesh/cell_type.hpp"

namespace nhmd::test {

using P3 = std::array<double, 3>;

inline std::vector<P3> reference_cell(CellType t) {
  switch (t) {
    case CellType::hexahedron:
      return {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    case CellType::prism: return {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
    case CellType::pyramid: return {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 0.5}};
    case CellType::tetrahedron: return {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    default: return {};
  }
}

inline double det3(const P3& a, const P3& b, const P3& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

/// Jacobian determinant of the cell's map at reference point (r, s, t): hexahedron [0,1]^3
/// (node i at the corner given by its Gmsh position), prism triangle (r, s) x height t in
/// [0,1], pyramid Gmsh's reference (base [-1,1]^2 at t = 0, apex at t = 1, |r|,|s| <= 1 - t).
inline double jacobian_at(CellType type, const std::vector<P3>& p, double r, double s, double t) {
  P3 d[3] = {};
  const auto acc = [&](int node, double dr, double ds, double dt) {
    for (int k = 0; k < 3; ++k) {
      d[0][k] += dr * p[node][k];
      d[1][k] += ds * p[node][k];
      d[2][k] += dt * p[node][k];
    }
  };
  if (type == CellType::hexahedron) {
    static constexpr int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                         {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    for (int i = 0; i < 8; ++i) {
      const double fr = corner[i][0] ? r : 1 - r, fs = corner[i][1] ? s : 1 - s, ft = corner[i][2] ? t : 1 - t;
      const double gr = corner[i][0] ? 1 : -1, gs = corner[i][1] ? 1 : -1, gt = corner[i][2] ? 1 : -1;
      acc(i, gr * fs * ft, fr * gs * ft, fr * fs * gt);
    }
  } else if (type == CellType::prism) {
    const double lam[3] = {1 - r - s, r, s}, dlr[3] = {-1, 1, 0}, dls[3] = {-1, 0, 1};
    for (int a = 0; a < 3; ++a) {
      acc(a, dlr[a] * (1 - t), dls[a] * (1 - t), -lam[a]);
      acc(a + 3, dlr[a] * t, dls[a] * t, lam[a]);
    }
  } else if (type == CellType::pyramid) {
    static constexpr int sg[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    const double c = 1 - t;
    for (int i = 0; i < 4; ++i) {
      const double A = 1 + sg[i][0] * r - t, B = 1 + sg[i][1] * s - t;
      acc(i, sg[i][0] * B / (4 * c), sg[i][1] * A / (4 * c), (A * B - (A + B) * c) / (4 * c * c));
    }
    acc(4, 0, 0, 1);
  } else {
    return det3({p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]},
                {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]},
                {p[3][0] - p[0][0], p[3][1] - p[0][1], p[3][2] - p[0][2]});
  }
  return det3(d[0], d[1], d[2]);
}

/// Calls f(J) on an n^3 grid of the reference cell (the pyramid's apex itself excluded).
template <class F>
void sample_jacobian(CellType type, const std::vector<P3>& p, int n, F&& f) {
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k) {
        const double a = double(i) / n, b = double(j) / n, c = double(k) / n;
        if (type == CellType::prism) {
          if (a + b > 1) continue;
          f(jacobian_at(type, p, a, b, c));
        } else if (type == CellType::pyramid) {
          if (k == n) continue;
          const double h = 1 - c;
          f(jacobian_at(type, p, (2 * a - 1) * h, (2 * b - 1) * h, c));
        } else {
          f(jacobian_at(type, p, a, b, c));
        }
      }
}
inline double jacobian_sample_min(CellType type, const std::vector<P3>& p, int n) {
  double m = INFINITY;
  sample_jacobian(type, p, n, [&](double j) { m = std::min(m, j); });
  return m;
}
inline double jacobian_sample_max(CellType type, const std::vector<P3>& p, int n) {
  double m = -INFINITY;
  sample_jacobian(type, p, n, [&](double j) { m = std::max(m, j); });
  return m;
}

/// Hexes near the unit cube (Gaussian node noise, sigma 0.35 per coordinate, from `seed`; about
/// 1 in 140 of the trials: uniform noise in [-0.35, 0.35] gives none in 20000)
/// whose eight corner Jacobians are positive (by a margin of 1e-6) and whose sampled Jacobian is
/// negative (below -1e-6) somewhere inside.
inline std::vector<std::vector<P3>> folded_hexes(unsigned seed, int trials) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0, 0.35);
  std::vector<std::vector<P3>> out;
  for (int trial = 0; trial < trials; ++trial) {
    auto p = reference_cell(CellType::hexahedron);
    for (P3& q : p)
      for (double& x : q) x += noise(rng);
    bool corners = true;
    for (int u = 0; u < 2; ++u)
      for (int v = 0; v < 2; ++v)
        for (int w = 0; w < 2; ++w) corners = corners && jacobian_at(CellType::hexahedron, p, u, v, w) > 1e-6;
    if (corners && jacobian_sample_min(CellType::hexahedron, p, 12) < -1e-6) out.push_back(p);
  }
  return out;
}

/// The folded hex of corpus/cases/folded-hex.vtk (`nhmd generate folded-hex --seed 1`, pinned
/// by tests/generators): every corner positive (Verdict's minimum scaled Jacobian 0.052), the
/// Jacobian negative inside (min/max -0.0328).
inline std::vector<P3> corpus_folded_hex() {
  return {{0.126, -0.241, 0.292},  {1.3, 0.069, 0.278},   {1.061, 1.031, 0.068}, {0.14, 0.906, -0.275},
          {-0.275, -0.461, 0.667}, {0.798, 0.456, 1.029}, {1.328, 0.528, 0.626}, {-0.044, 0.635, 1.41}};
}

/// A hex whose top face is its bottom face turned by 180 degrees and doubled: x = (1 - 3w) B(u, v)
/// + w h e_z, so J = (1 - 3w)^2 det(B_u, B_v) h >= 0, zero on the whole plane w = 1/3 (not a
/// dyadic parameter, so no subdivision box corner lands on it). Corners positive; neither
/// valid nor invalid is provable by bounds: the verdict is `undecided`.
inline std::vector<P3> touching_hex() {
  return {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {2, 2, 1}, {-2, 2, 1}, {-2, -2, 1}, {2, -2, 1}};
}

/// A prism with an equilateral base (circumradius 1) and height 1 whose top triangle is the
/// base turned by `degrees` about the prism's axis.
inline std::vector<P3> turned_prism(double degrees) {
  std::vector<P3> p(6);
  const double pi = 3.14159265358979323846, turn = degrees * pi / 180;
  for (int a = 0; a < 3; ++a) {
    const double phi = pi / 2 + a * 2 * pi / 3;
    p[a] = {std::cos(phi), std::sin(phi), 0};
    p[a + 3] = {std::cos(phi + turn), std::sin(phi + turn), 1};
  }
  return p;
}

}  // namespace nhmd::test
