// Closed test surfaces for the inside-test and tool-surface tests, built here (independently
// of src/insert) with outward orientation: quad box surfaces (like cube.off, subdivided),
// tetrahedra, octahedra and tori, plus exact references for the convex ones.
#pragma once
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <vector>

#include "geometry/predicates.hpp"
#include "mesh/mesh_arrays.hpp"

namespace nhmd::test {

using Tri = std::array<index_t, 3>;

struct TriSurface {
  std::vector<std::array<double, 3>> points;
  std::vector<Tri> triangles;
};

/// The closed surface of the box [lo, hi] as n x n quads per face, outward (MeshArrays of quads).
inline MeshArrays quad_box_surface(std::array<double, 3> lo, std::array<double, 3> hi, int n) {
  MeshArrays m;
  std::map<std::array<int, 3>, index_t> id;
  auto node = [&](std::array<int, 3> g) {
    auto [it, fresh] = id.try_emplace(g, static_cast<index_t>(m.points.size()));
    if (fresh) {
      std::array<double, 3> p;
      for (int k = 0; k < 3; ++k) p[k] = g[k] == n ? hi[k] : lo[k] + (hi[k] - lo[k]) * g[k] / n;
      m.points.push_back(p);
    }
    return it->second;
  };
  for (int k = 0; k < 3; ++k) {
    const int u = (k + 1) % 3, v = (k + 2) % 3;
    for (int side = 0; side < 2; ++side)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          auto g = [&](int di, int dj) {
            std::array<int, 3> c{};
            c[k] = side * n;
            c[u] = i + di;
            c[v] = j + dj;
            return node(c);
          };
          // (u, v) turn counter-clockwise seen from +k: outward on the hi side.
          if (side == 1) m.add_cell(CellType::quadrilateral, {g(0, 0), g(1, 0), g(1, 1), g(0, 1)});
          else m.add_cell(CellType::quadrilateral, {g(0, 0), g(0, 1), g(1, 1), g(1, 0)});
        }
  }
  return m;
}

/// A positive tetrahedron's four outward faces.
inline TriSurface tetra(std::array<double, 3> a, std::array<double, 3> b, std::array<double, 3> c,
                        std::array<double, 3> d) {
  if (geo::orient3d(a, b, c, d) < 0) std::swap(a, b);
  return {{a, b, c, d}, {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}}};
}

/// The octahedron with vertices c +- r_k e_k, outward.
inline TriSurface octahedron(std::array<double, 3> c, std::array<double, 3> r) {
  TriSurface s;
  for (int k = 0; k < 3; ++k)
    for (int sign : {1, -1}) {
      auto p = c;
      p[k] += sign * r[k];
      s.points.push_back(p);
    }
  // Points: 0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z. Faces (x, y, z) with ccw order seen from out.
  for (index_t x : {0u, 1u})
    for (index_t y : {2u, 3u})
      for (index_t z : {4u, 5u}) {
        const int parity = (x == 1) + (y == 3) + (z == 5);
        if (parity % 2 == 0) s.triangles.push_back({x, y, z});
        else s.triangles.push_back({x, z, y});
      }
  return s;
}

/// Torus around the z axis (major radius R, tube radius r), `nu` x `nv` quads split in two.
inline TriSurface torus(double R, double r, int nu, int nv) {
  TriSurface s;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * std::numbers::pi * i / nu, v = 2 * std::numbers::pi * j / nv;
      s.points.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
    }
  auto id = [&](int i, int j) { return static_cast<index_t>(((i + nu) % nu) * nv + (j + nv) % nv); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return s;
}

/// Triangles of a quad MeshArrays split (0 1 2) (0 2 3): a reference split for the tests.
inline TriSurface split_quads(const MeshArrays& m) {
  TriSurface s{m.points, {}};
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const auto n = m.cell(c);
    s.triangles.push_back({n[0], n[1], n[2]});
    if (n.size() == 4) s.triangles.push_back({n[0], n[2], n[3]});
  }
  return s;
}

/// Side of p for a CONVEX closed surface with outward planar triangles: exact plane tests.
/// 0 outside, 1 inside, 2 boundary (the values of insert::Side).
inline int convex_side(const TriSurface& s, const std::array<double, 3>& p) {
  bool on = false;
  for (const Tri& t : s.triangles) {
    const int o = geo::orient3d(s.points[t[0]], s.points[t[1]], s.points[t[2]], p);
    if (o > 0) return 0;
    on |= o == 0;
  }
  return on ? 2 : 1;
}

inline void append(TriSurface& s, const TriSurface& o) {
  const auto base = static_cast<index_t>(s.points.size());
  s.points.insert(s.points.end(), o.points.begin(), o.points.end());
  for (Tri t : o.triangles) s.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

}  // namespace nhmd::test
