// folded_hex.hpp: a seeded search; + - * only, so the same seed gives the same cell everywhere.
#include "generators/folded_hex.hpp"

#include <array>
#include <algorithm>
#include <stdexcept>

#include "generators/rng.hpp"

namespace nhmd::gen {
namespace {

using A3 = std::array<double, 3>;
// Gmsh/nhmd hex node order: the corner (u, v, w) of the reference cube of each node.
constexpr int kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

double jacobian(const std::array<A3, 8>& p, double u, double v, double w) {
  A3 d[3] = {};
  for (int i = 0; i < 8; ++i) {
    const double fu = kCorner[i][0] ? u : 1 - u, fv = kCorner[i][1] ? v : 1 - v, fw = kCorner[i][2] ? w : 1 - w;
    const double gu = kCorner[i][0] ? 1 : -1, gv = kCorner[i][1] ? 1 : -1, gw = kCorner[i][2] ? 1 : -1;
    for (int k = 0; k < 3; ++k) {
      d[0][k] += gu * fv * fw * p[i][k];
      d[1][k] += fu * gv * fw * p[i][k];
      d[2][k] += fu * fv * gw * p[i][k];
    }
  }
  return d[0][0] * (d[1][1] * d[2][2] - d[1][2] * d[2][1]) - d[0][1] * (d[1][0] * d[2][2] - d[1][2] * d[2][0]) +
         d[0][2] * (d[1][0] * d[2][1] - d[1][1] * d[2][0]);
}

}  // namespace

MeshArrays folded_hex(std::uint64_t seed) {
  Rng rng(mix64(seed));
  for (int trial = 0; trial < 1000000; ++trial) {
    std::array<A3, 8> p;
    for (int i = 0; i < 8; ++i)
      for (int k = 0; k < 3; ++k)
        p[i][k] = kCorner[i][k] + (static_cast<double>(rng.below(1001)) - 500) / 1000;
    bool corners = true;
    for (const auto& c : kCorner) corners = corners && jacobian(p, c[0], c[1], c[2]) > 1e-3;
    if (!corners) continue;
    double lowest = 1;
    constexpr int n = 12;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j)
        for (int k = 0; k <= n; ++k) lowest = std::min(lowest, jacobian(p, double(i) / n, double(j) / n, double(k) / n));
    if (lowest >= -1e-3) continue;
    MeshArrays m;
    m.points.assign(p.begin(), p.end());
    m.add_cell(CellType::hexahedron, {0, 1, 2, 3, 4, 5, 6, 7});
    return m;
  }
  throw std::runtime_error("folded_hex: no folded hex in 10^6 trials");
}

}  // namespace nhmd::gen
