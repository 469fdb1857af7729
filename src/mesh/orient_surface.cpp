// `nhmd orient`'s core (rules in orient_surface.hpp).
#include "mesh/orient_surface.hpp"

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <span>
#include <tuple>

#include "mesh/cell_type.hpp"

namespace nhmd {
namespace {

void reverse_cell(MeshArrays& m, std::size_t c) {
  // Keep the first node: reverse the others.
  std::reverse(m.connectivity.begin() + static_cast<std::ptrdiff_t>(m.offsets[c]) + 1,
               m.connectivity.begin() + static_cast<std::ptrdiff_t>(m.offsets[c + 1]));
}

/// The triangles of 2D cell c (a quad by quad_split), with the cell's current node order.
void triangles_of(const MeshArrays& m, std::size_t c, std::vector<std::array<index_t, 3>>& out) {
  const auto n = m.cell(c);
  if (n.size() == 3) {
    out.push_back({n[0], n[1], n[2]});
  } else if (n.size() == 4) {
    for (const auto& t : quad_split(std::span<const index_t, 4>(n.data(), 4))) out.push_back({n[t[0]], n[t[1]], n[t[2]]});
  }
}

}  // namespace

const char* kind_name(OrientComponent::Kind k) {
  switch (k) {
    case OrientComponent::Kind::closed: return "closed";
    case OrientComponent::Kind::open: return "open";
    case OrientComponent::Kind::unbalanced: return "unbalanced";
    case OrientComponent::Kind::non_orientable: return "non_orientable";
    case OrientComponent::Kind::zero_volume: return "zero_volume";
  }
  return "?";
}

bool OrientResult::ok() const {
  return std::none_of(components.begin(), components.end(), [](const OrientComponent& c) {
    return c.kind == OrientComponent::Kind::non_orientable || c.kind == OrientComponent::Kind::zero_volume;
  });
}

int enclosed_volume_sign(const std::vector<std::array<double, 3>>& p, const std::vector<std::array<index_t, 3>>& tris,
                         const std::array<double, 3>& o) {
  // Floating point first: each term as orient3d's filter computes it, whose error is at most
  // (7 + 56 eps) eps times its permanent (Shewchuk), then the recursive sum's error, at most
  // (n - 1) eps times the sum of the terms' magnitudes, plus a slack for gradual underflow.
  constexpr double eps = 0x1p-53;
  double sum = 0, perm = 0, mag = 0;
  bool finite = true;
  for (const auto& t : tris) {
    const auto &a = p[t[0]], &b = p[t[1]], &c = p[t[2]];
    const double ax = a[0] - o[0], ay = a[1] - o[1], az = a[2] - o[2];
    const double bx = b[0] - o[0], by = b[1] - o[1], bz = b[2] - o[2];
    const double cx = c[0] - o[0], cy = c[1] - o[1], cz = c[2] - o[2];
    const double d = ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx);
    perm += std::fabs(ax) * (std::fabs(by * cz) + std::fabs(bz * cy)) +
            std::fabs(ay) * (std::fabs(bz * cx) + std::fabs(bx * cz)) +
            std::fabs(az) * (std::fabs(bx * cy) + std::fabs(by * cx));
    mag += std::fabs(d);
    sum += d;
  }
  finite = std::isfinite(sum) && std::isfinite(perm) && std::isfinite(mag);
  const double n = static_cast<double>(tris.size());
  const double bound = (7.0 + 56.0 * eps) * eps * perm * 1.0000001 + 1.0000001 * n * eps * (mag + perm) +
                       n * 0x1p-1000;
  if (finite && sum > bound) return 1;
  if (finite && -sum > bound) return -1;
  // Exactly: every double is a dyadic rational, so mpq_class(double) is exact.
  mpq_class total = 0;
  const mpq_class ox(o[0]), oy(o[1]), oz(o[2]);
  for (const auto& t : tris) {
    const auto &a = p[t[0]], &b = p[t[1]], &c = p[t[2]];
    const mpq_class ax = mpq_class(a[0]) - ox, ay = mpq_class(a[1]) - oy, az = mpq_class(a[2]) - oz;
    const mpq_class bx = mpq_class(b[0]) - ox, by = mpq_class(b[1]) - oy, bz = mpq_class(b[2]) - oz;
    const mpq_class cx = mpq_class(c[0]) - ox, cy = mpq_class(c[1]) - oy, cz = mpq_class(c[2]) - oz;
    total += ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx);
  }
  return sgn(total);
}

OrientResult orient_surface(const MeshArrays& mesh) {
  OrientResult r;
  r.mesh = mesh;
  std::vector<index_t> cell_of;
  const Polygons polys = polygons_of_2d_cells(mesh, &cell_of);
  const std::size_t np = polys.size();
  // Every use of every edge: (low node, high node, polygon, 1 if it runs low -> high).
  std::vector<std::tuple<index_t, index_t, index_t, std::uint8_t>> uses;
  for (std::size_t i = 0; i < np; ++i) {
    const auto n = polys[i];
    for (std::size_t k = 0; k < n.size(); ++k) {
      const index_t u = n[k], v = n[(k + 1) % n.size()];
      if (u != v) uses.emplace_back(std::min(u, v), std::max(u, v), static_cast<index_t>(i), static_cast<std::uint8_t>(u < v));
    }
  }
  std::sort(uses.begin(), uses.end());
  // Manifold edges as adjacency: (other polygon, the two run the edge alike, the edge).
  struct Adj { index_t other; bool same; index_t a, b; };
  std::vector<std::vector<Adj>> adj(np);
  std::vector<std::pair<std::size_t, std::size_t>> groups;  // [begin, end) of each edge in uses
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && std::get<0>(uses[j]) == std::get<0>(uses[i]) && std::get<1>(uses[j]) == std::get<1>(uses[i])) ++j;
    groups.emplace_back(i, j);
    if (j - i == 2) {
      const auto& [a, b, p, dp] = uses[i];
      const auto& q = std::get<2>(uses[i + 1]);
      const bool same = dp == std::get<3>(uses[i + 1]);
      adj[p].push_back({q, same, a, b});
      adj[q].push_back({p, same, a, b});
    }
    i = j;
  }
  // Propagate: flip[q] = flip[p] xor not same, so that the two run the edge oppositely.
  constexpr index_t none = invalid_index;
  std::vector<index_t> comp(np, none);
  std::vector<std::uint8_t> flip(np, 0);
  for (std::size_t s = 0; s < np; ++s) {
    if (comp[s] != none) continue;
    const index_t id = static_cast<index_t>(r.components.size());
    OrientComponent oc;
    oc.first_cell = cell_of[s];
    comp[s] = id;
    std::deque<index_t> queue{static_cast<index_t>(s)};
    while (!queue.empty()) {
      const index_t p = queue.front();
      queue.pop_front();
      ++oc.cells;
      for (const Adj& e : adj[p]) {
        const std::uint8_t want = flip[p] ^ (e.same ? 1 : 0);
        if (comp[e.other] == none) {
          comp[e.other] = id;
          flip[e.other] = want;
          queue.push_back(e.other);
        } else if (flip[e.other] != want && oc.kind != OrientComponent::Kind::non_orientable) {
          oc.kind = OrientComponent::Kind::non_orientable;
          oc.witness = {e.a, e.b, 2, 0, p, e.other};
        }
      }
    }
    r.components.push_back(oc);
  }
  // Per component and edge: uses by its own cells in each direction (after the flips).
  for (const auto& [b, e] : groups) {
    std::vector<std::tuple<index_t, std::uint32_t, std::uint32_t>> per;  // (component, forward, backward)
    for (std::size_t u = b; u < e; ++u) {
      const index_t p = std::get<2>(uses[u]);
      const bool fwd = (std::get<3>(uses[u]) != 0) != (flip[p] != 0);
      auto it = std::find_if(per.begin(), per.end(), [&](const auto& x) { return std::get<0>(x) == comp[p]; });
      if (it == per.end()) per.emplace_back(comp[p], fwd ? 1 : 0, fwd ? 0 : 1);
      else ++(fwd ? std::get<1>(*it) : std::get<2>(*it));
    }
    for (const auto& [c, f, k] : per) {
      OrientComponent& oc = r.components[c];
      const SurfaceEdge edge{std::get<0>(uses[b]), std::get<1>(uses[b]), f + k, f, none, none};
      if ((f + k) % 2 == 1) {
        if (oc.odd_edges++ == 0 && oc.kind != OrientComponent::Kind::non_orientable) {
          oc.kind = OrientComponent::Kind::open;
          oc.witness = edge;
        }
      } else if (f != k && oc.kind == OrientComponent::Kind::closed) {
        oc.kind = OrientComponent::Kind::unbalanced;
        oc.witness = edge;
      }
    }
  }
  // Decide each component's side, then reverse its cells.
  std::vector<std::vector<index_t>> members(r.components.size());
  for (std::size_t p = 0; p < np; ++p) members[comp[p]].push_back(static_cast<index_t>(p));
  for (std::size_t c = 0; c < r.components.size(); ++c) {
    OrientComponent& oc = r.components[c];
    if (oc.kind == OrientComponent::Kind::non_orientable) continue;
    std::size_t flips = 0;
    for (index_t p : members[c]) flips += flip[p];
    bool all = false;  // reverse the whole component's choice
    if (oc.kind == OrientComponent::Kind::closed) {
      MeshArrays& m = r.mesh;
      std::vector<std::array<index_t, 3>> tris;
      for (index_t p : members[c]) {
        const std::size_t before = tris.size();
        triangles_of(mesh, cell_of[p], tris);
        if (flip[p])
          for (std::size_t t = before; t < tris.size(); ++t) std::swap(tris[t][1], tris[t][2]);
      }
      const int s = enclosed_volume_sign(m.points, tris, mesh.points[mesh.cell(oc.first_cell)[0]]);
      if (s == 0) {
        oc.kind = OrientComponent::Kind::zero_volume;
        continue;
      }
      all = s < 0;
    } else {
      all = 2 * flips > oc.cells;
    }
    for (index_t p : members[c]) {
      const bool rev = (flip[p] != 0) != all;
      if (!rev) continue;
      reverse_cell(r.mesh, cell_of[p]);
      ++oc.reversed;
    }
    r.reversed += oc.reversed;
  }
  if (!r.ok()) {
    r.mesh = mesh;
    r.reversed = 0;
    for (auto& oc : r.components) oc.reversed = 0;
  }
  return r;
}

}  // namespace nhmd
