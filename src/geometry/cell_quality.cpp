// Verdict's corner scaled Jacobian (see cell_quality.hpp), with the corner tables of
// cell_validity.cpp's corner_sign: the same corners, as floating-point ratios.
#include "geometry/cell_quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace nhmd::geo {
namespace {
constexpr int quad_node(int u, int v) { return v ? (u ? 2 : 3) : (u ? 1 : 0); }
constexpr int hex_node(int u, int v, int w) { return quad_node(u, v) + 4 * w; }

/// det(a - c, b - c, d - c) / (|a - c| |b - c| |d - c|), 0 for a zero-length edge.
double ratio(const Vec3& c, const Vec3& a, const Vec3& b, const Vec3& d) {
  const Vec3 e1 = sub(a, c), e2 = sub(b, c), e3 = sub(d, c);
  const double l = norm(e1) * norm(e2) * norm(e3);
  return l > 0 ? dot(cross(e1, e2), e3) / l : 0.0;
}
}  // namespace

double corner_scaled_jacobian(CellType t, std::span<const Vec3> p) {
  if (dimension(t) != 3 || p.size() != static_cast<std::size_t>(num_nodes(t)))
    throw std::invalid_argument("corner_scaled_jacobian: " + std::string(name(t)) + " with " +
                                std::to_string(p.size()) + " nodes");
  double worst = std::numeric_limits<double>::infinity();
  const auto take = [&](double s, double r) { worst = std::min(worst, s * r); };
  switch (t) {
    case CellType::tetrahedron: {
      // One determinant (6 V, the same at every corner) over the largest product of the three
      // edge lengths at a corner: Verdict's definition, in [-1, 1] for a positive or mirrored tet.
      const double l01 = norm(sub(p[1], p[0])), l02 = norm(sub(p[2], p[0])), l03 = norm(sub(p[3], p[0]));
      const double l12 = norm(sub(p[2], p[1])), l13 = norm(sub(p[3], p[1])), l23 = norm(sub(p[3], p[2]));
      const double l = std::max({l01 * l02 * l03, l01 * l12 * l13, l02 * l12 * l23, l03 * l13 * l23});
      if (!(l > 0)) return 0.0;
      return dot(cross(sub(p[1], p[0]), sub(p[2], p[0])), sub(p[3], p[0])) / l * std::sqrt(2.0);
    }
    case CellType::hexahedron:
      for (int u = 0; u < 2; ++u)
        for (int v = 0; v < 2; ++v)
          for (int w = 0; w < 2; ++w) {
            const double s = (u ? -1 : 1) * (v ? -1 : 1) * (w ? -1 : 1);
            take(s, ratio(p[hex_node(u, v, w)], p[hex_node(1 - u, v, w)], p[hex_node(u, 1 - v, w)],
                          p[hex_node(u, v, 1 - w)]));
          }
      return worst;
    case CellType::pyramid:
      for (int u = 0; u < 2; ++u)
        for (int v = 0; v < 2; ++v) {
          const double s = (u ? -1 : 1) * (v ? -1 : 1);
          take(s, ratio(p[quad_node(u, v)], p[quad_node(1 - u, v)], p[quad_node(u, 1 - v)], p[4]));
        }
      return std::min(1.0, worst * std::sqrt(2.0));
    case CellType::prism:
      for (int a = 0; a < 3; ++a) {
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        take(1, ratio(p[a], p[b], p[c], p[a + 3]));
        take(1, ratio(p[a + 3], p[c + 3], p[b + 3], p[a]));
      }
      return worst * 2 / std::sqrt(3.0);
    default: break;
  }
  throw std::invalid_argument("corner_scaled_jacobian: not a 3D cell");
}

}  // namespace nhmd::geo
