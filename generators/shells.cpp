#include "generators/shells.hpp"

#include <cmath>
#include <map>
#include <stdexcept>

#include "generators/det_math.hpp"

namespace nhmd::gen {
namespace {

using P = std::array<double, 3>;

P normalized(const P& p) {
  const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  return {p[0] / n, p[1] / n, p[2] / n};
}

// Unit icosphere, faces oriented outward (checked against the face centroid).
MeshArrays unit_icosphere(int subdivisions) {
  if (subdivisions < 0 || subdivisions > 7) throw std::invalid_argument("sphere: subdivisions must be in [0, 7]");
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<P> v = {{-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0}, {0, -1, phi}, {0, 1, phi},
                      {0, -1, -phi}, {0, 1, -phi}, {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}};
  for (auto& p : v) p = normalized(p);
  std::vector<std::array<index_t, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                           {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                           {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                           {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<index_t, index_t>, index_t> mid;
    auto midpoint = [&](index_t a, index_t b) {
      auto [it, fresh] = mid.try_emplace({std::min(a, b), std::max(a, b)}, static_cast<index_t>(v.size()));
      if (fresh) v.push_back(normalized({(v[a][0] + v[b][0]) / 2, (v[a][1] + v[b][1]) / 2, (v[a][2] + v[b][2]) / 2}));
      return it->second;
    };
    std::vector<std::array<index_t, 3>> g;
    g.reserve(4 * f.size());
    for (const auto& t : f) {
      const index_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      g.push_back({t[0], ab, ca});
      g.push_back({ab, t[1], bc});
      g.push_back({ca, bc, t[2]});
      g.push_back({ab, bc, ca});
    }
    f = std::move(g);
  }
  MeshArrays m;
  m.points = v;
  for (auto t : f) {
    const P &a = v[t[0]], &b = v[t[1]], &c = v[t[2]];
    const P e1{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e2{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const P n{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    if (n[0] * (a[0] + b[0] + c[0]) + n[1] * (a[1] + b[1] + c[1]) + n[2] * (a[2] + b[2] + c[2]) < 0)
      std::swap(t[1], t[2]);
    m.add_cell(CellType::triangle, {t[0], t[1], t[2]});
  }
  return m;
}

}  // namespace

MeshArrays tri_sphere(const std::array<double, 3>& c, double r, int subdivisions) {
  return tri_ellipsoid(c, {r, r, r}, subdivisions);
}

MeshArrays tri_ellipsoid(const std::array<double, 3>& c, const std::array<double, 3>& radii, int subdivisions) {
  if (!(radii[0] > 0 && radii[1] > 0 && radii[2] > 0)) throw std::invalid_argument("ellipsoid: radii must be > 0");
  MeshArrays m = unit_icosphere(subdivisions);
  for (auto& p : m.points)
    for (int a = 0; a < 3; ++a) p[a] = c[a] + radii[a] * p[a];
  return m;
}

MeshArrays tri_torus(const std::array<double, 3>& c, double major, double minor, int around, int tube) {
  if (!(minor > 0 && major > minor) || around < 3 || tube < 3)
    throw std::invalid_argument("torus: need major > minor > 0 and at least 3 segments each way");
  MeshArrays m;
  for (int i = 0; i < around; ++i) {
    const auto [cu, su] = cos_sin_turns(static_cast<double>(i) / around);
    for (int j = 0; j < tube; ++j) {
      const auto [cv, sv] = cos_sin_turns(static_cast<double>(j) / tube);
      const double rho = major + minor * cv;
      m.points.push_back({c[0] + rho * cu, c[1] + rho * su, c[2] + minor * sv});
    }
  }
  auto id = [&](int i, int j) { return static_cast<index_t>((j % tube) + tube * (i % around)); };
  // d/du x d/dv points away from the tube's centre circle (outward).
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < tube; ++j) {
      m.add_cell(CellType::triangle, {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.add_cell(CellType::triangle, {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

double submarine_radius(const SubmarineSpec& sp, double s) {
  if (s <= 0 || s >= 1) return 0;
  if (s < 0.15) {
    const double t = (0.15 - s) / 0.15;
    return sp.radius * std::sqrt(1 - t * t);
  }
  if (s <= 0.6) return sp.radius;
  const double t = (s - 0.6) / 0.4;
  return sp.radius * (1 - t * t);
}

MeshArrays tri_submarine(const SubmarineSpec& sp) {
  if (sp.along < 2 || sp.around < 3 || !(sp.length > 0 && sp.radius > 0))
    throw std::invalid_argument("submarine: bad dimensions");
  MeshArrays m;
  const P& o = sp.nose;
  m.points.push_back(o);  // bow tip, node 0
  for (int i = 1; i < sp.along; ++i) {
    const double s = static_cast<double>(i) / sp.along;
    const double r = submarine_radius(sp, s);
    for (int j = 0; j < sp.around; ++j) {
      const auto [c, sn] = cos_sin_turns(static_cast<double>(j) / sp.around);
      m.points.push_back({o[0] + sp.length * s, o[1] + r * c, o[2] + r * sn});
    }
  }
  const auto stern = static_cast<index_t>(m.points.size());
  m.points.push_back({o[0] + sp.length, o[1], o[2]});
  auto ring = [&](int i, int j) { return static_cast<index_t>(1 + (j % sp.around) + sp.around * (i - 1)); };
  // Around the ring (j) then along +x (i): (j-dir) x (x-dir) points outward.
  for (int j = 0; j < sp.around; ++j) m.add_cell(CellType::triangle, {0, ring(1, j + 1), ring(1, j)});
  for (int i = 1; i + 1 < sp.along; ++i)
    for (int j = 0; j < sp.around; ++j) {
      m.add_cell(CellType::triangle, {ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)});
      m.add_cell(CellType::triangle, {ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)});
    }
  for (int j = 0; j < sp.around; ++j)
    m.add_cell(CellType::triangle, {ring(sp.along - 1, j), ring(sp.along - 1, j + 1), stern});
  return m;
}

MeshArrays mixed_submarine(const SubmarineSpec& sp) {
  MeshArrays tri = tri_submarine(sp);  // same nodes: bow 0, rings, stern last
  MeshArrays m;
  m.points = std::move(tri.points);
  const auto stern = static_cast<index_t>(m.points.size() - 1);
  auto ring = [&](int i, int j) { return static_cast<index_t>(1 + (j % sp.around) + sp.around * (i - 1)); };
  // The orientation of tri_submarine's triangles, their pairs joined into quads.
  for (int j = 0; j < sp.around; ++j) m.add_cell(CellType::triangle, {0, ring(1, j + 1), ring(1, j)});
  for (int i = 1; i + 1 < sp.along; ++i)
    for (int j = 0; j < sp.around; ++j)
      m.add_cell(CellType::quadrilateral, {ring(i, j), ring(i, j + 1), ring(i + 1, j + 1), ring(i + 1, j)});
  for (int j = 0; j < sp.around; ++j)
    m.add_cell(CellType::triangle, {ring(sp.along - 1, j), ring(sp.along - 1, j + 1), stern});
  return m;
}

MeshArrays quad_sphere(const std::array<double, 3>& c, double r, int n) {
  if (n < 1 || n > 64 || !(r > 0)) throw std::invalid_argument("quad sphere: need 1 <= n <= 64 and radius > 0");
  MeshArrays m;
  // Nodes of the cube [-n, n]^3's surface grid (even integer steps), shared by the faces that meet.
  std::map<std::array<int, 3>, index_t> ids;
  auto node = [&](std::array<int, 3> g) {
    auto [it, fresh] = ids.try_emplace(g, static_cast<index_t>(m.points.size()));
    if (fresh) {
      const P p = normalized({static_cast<double>(g[0]), static_cast<double>(g[1]), static_cast<double>(g[2])});
      m.points.push_back({c[0] + r * p[0], c[1] + r * p[1], c[2] + r * p[2]});
    }
    return it->second;
  };
  // Face (axis a, side s): u = axis a+1, v = axis a+2 (cyclic), u x v = +e_a, so the quad
  // (i,j) (i+1,j) (i+1,j+1) (i,j+1) is outward on the + side and reversed on the - side.
  for (int a = 0; a < 3; ++a)
    for (int side : {-1, 1})
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          auto g = [&](int ii, int jj) {
            std::array<int, 3> q{};
            q[a] = side * n;
            q[(a + 1) % 3] = 2 * ii - n;
            q[(a + 2) % 3] = 2 * jj - n;
            return node(q);
          };
          const index_t p0 = g(i, j), p1 = g(i + 1, j), p2 = g(i + 1, j + 1), p3 = g(i, j + 1);
          if (side > 0) m.add_cell(CellType::quadrilateral, {p0, p1, p2, p3});
          else m.add_cell(CellType::quadrilateral, {p0, p3, p2, p1});
        }
  return m;
}

MeshArrays tri_cone(const std::array<double, 3>& b, double radius, double height, int segments) {
  if (segments < 3 || !(radius > 0 && height > 0)) throw std::invalid_argument("cone: bad dimensions");
  MeshArrays m;
  m.points.push_back(b);                                  // 0: base centre
  m.points.push_back({b[0], b[1], b[2] + height});        // 1: apex
  for (int j = 0; j < segments; ++j) {
    const auto [c, s] = cos_sin_turns(static_cast<double>(j) / segments);
    m.points.push_back({b[0] + radius * c, b[1] + radius * s, b[2]});
  }
  auto ring = [&](int j) { return static_cast<index_t>(2 + j % segments); };
  for (int j = 0; j < segments; ++j) {
    m.add_cell(CellType::triangle, {ring(j), ring(j + 1), 1});
    m.add_cell(CellType::triangle, {0, ring(j + 1), ring(j)});
  }
  return m;
}

}  // namespace nhmd::gen
