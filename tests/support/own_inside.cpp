#include "support/own_inside.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>

#include "geometry/predicates.hpp"
#include "reference/cell_tables.hpp"

namespace nhmd::test {

OwnSurface own_tool_surface(const MeshArrays& tool) {
  OwnSurface s;
  s.points = tool.points;
  bool volume = false;
  for (CellType t : tool.cell_types) volume = volume || ref::ref_cell(t).dim == 3;
  std::map<std::vector<index_t>, std::vector<std::vector<index_t>>> by_key;
  for (std::size_t c = 0; c < tool.num_cells(); ++c) {
    const ref::RefCell rc = ref::ref_cell(tool.cell_types[c]);
    if (rc.dim != (volume ? 3 : 2)) continue;
    const auto n = tool.cell(c);
    for (const ref::RefFace& f : rc.faces) {
      std::vector<index_t> face;
      for (int i = 0; i < f.size; ++i) face.push_back(n[f.n[i]]);
      if (!volume) {
        s.faces.push_back(face);
        continue;
      }
      auto key = face;
      std::sort(key.begin(), key.end());
      by_key[key].push_back(face);
    }
  }
  for (const auto& [key, faces] : by_key)
    if (faces.size() == 1) s.faces.push_back(faces[0]);
  for (const auto& f : s.faces) {
    if (f.size() == 3) {
      s.triangles.push_back({f[0], f[1], f[2]});
      continue;
    }
    const std::array<index_t, 4> q{f[0], f[1], f[2], f[3]};
    for (const auto& t : ref::quad_split(q)) s.triangles.push_back({q[t[0]], q[t[1]], q[t[2]]});
  }
  return s;
}

const char* side_name(OwnSide s) {
  switch (s) {
    case OwnSide::outside: return "outside";
    case OwnSide::inside: return "inside";
    case OwnSide::boundary: return "on the boundary of";
  }
  return "?";
}

OwnInside::OwnInside(const OwnSurface& s, std::uint64_t seed) {
  lo_ = {INFINITY, INFINITY, INFINITY};
  hi_ = {-INFINITY, -INFINITY, -INFINITY};
  for (const auto& t : s.triangles) {
    Tri r{s.points[t[0]], s.points[t[1]], s.points[t[2]], 0, 0, 0, 0};
    r.ylo = std::min({r.a[1], r.b[1], r.c[1]});
    r.yhi = std::max({r.a[1], r.b[1], r.c[1]});
    r.zlo = std::min({r.a[2], r.b[2], r.c[2]});
    r.zhi = std::max({r.a[2], r.b[2], r.c[2]});
    for (const auto* p : {&r.a, &r.b, &r.c})
      for (int k = 0; k < 3; ++k) {
        lo_[k] = std::min(lo_[k], (*p)[k]);
        hi_[k] = std::max(hi_[k], (*p)[k]);
      }
    tris_.push_back(r);
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> tilt(-1e-3, 1e-3);
  for (int i = 0; i < 64; ++i) dirs_.push_back({tilt(rng), tilt(rng)});
  g_ = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(tris_.size()) / 4)));
  cells_.assign(static_cast<std::size_t>(g_) * g_, {});
  for (std::size_t i = 0; i < tris_.size(); ++i) {
    const auto r = [&](double v, int k) {
      const double w = hi_[k] - lo_[k];
      return w > 0 ? std::clamp(static_cast<int>((v - lo_[k]) / w * g_), 0, g_ - 1) : 0;
    };
    for (int y = r(tris_[i].ylo, 1); y <= r(tris_[i].yhi, 1); ++y)
      for (int z = r(tris_[i].zlo, 2); z <= r(tris_[i].zhi, 2); ++z) cells_[y * g_ + z].push_back(i);
  }
}

std::vector<std::size_t> OwnInside::candidates(double ylo, double yhi, double zlo, double zhi) const {
  // Triangles whose (y, z) box meets [ylo, yhi] x [zlo, zhi] (the grid only narrows the
  // search; the exact box comparison decides).
  const auto r = [&](double v, int k) {
    const double w = hi_[k] - lo_[k];
    if (!(w > 0)) return 0;
    const double f = (v - lo_[k]) / w * g_;
    return f < 0 ? 0 : f >= g_ ? g_ - 1 : static_cast<int>(f);
  };
  std::vector<std::size_t> out;
  for (int y = r(ylo, 1); y <= r(yhi, 1); ++y)
    for (int z = r(zlo, 2); z <= r(zhi, 2); ++z)
      for (std::size_t i : cells_[y * g_ + z])
        if (tris_[i].ylo <= yhi && ylo <= tris_[i].yhi && tris_[i].zlo <= zhi && zlo <= tris_[i].zhi) out.push_back(i);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

OwnSide OwnInside::side(const std::array<double, 3>& p) const {
  using geo::orient3d;
  // On the surface: in the plane of a triangle and inside it (closed), exactly.
  for (std::size_t i : candidates(p[1], p[1], p[2], p[2])) {
    const Tri& t = tris_[i];
    if (p[0] < std::min({t.a[0], t.b[0], t.c[0]}) || p[0] > std::max({t.a[0], t.b[0], t.c[0]})) continue;
    if (orient3d(t.a, t.b, t.c, p) != 0) continue;
    for (int axis = 0; axis < 3; ++axis) {
      const int s = geo::orient2d_projected(t.a, t.b, t.c, axis);
      if (s == 0) continue;
      const int s1 = geo::orient2d_projected(t.a, t.b, p, axis) * s, s2 = geo::orient2d_projected(t.b, t.c, p, axis) * s,
                s3 = geo::orient2d_projected(t.c, t.a, p, axis) * s;
      if (s1 >= 0 && s2 >= 0 && s3 >= 0) return OwnSide::boundary;
      break;
    }
  }
  // Far end of the ray: beyond the surface's box in +x, whatever the tilt.
  double reach = 1;
  for (int k = 0; k < 3; ++k) reach += std::fabs(hi_[k] - lo_[k]) + std::fabs(p[k] - lo_[k]) + std::fabs(p[k] - hi_[k]);
  for (const auto& d : dirs_) {
    const std::array<double, 3> q{p[0] + 2 * reach, p[1] + 2 * reach * d[0], p[2] + 2 * reach * d[1]};
    int crossings = 0;
    bool degenerate = false;
    for (std::size_t i : candidates(std::min(p[1], q[1]), std::max(p[1], q[1]), std::min(p[2], q[2]), std::max(p[2], q[2]))) {
      const Tri& t = tris_[i];
      const int sp = orient3d(t.a, t.b, t.c, p), sq = orient3d(t.a, t.b, t.c, q);
      if (sp == 0 && sq == 0) {  // the ray runs in the triangle's plane
        degenerate = true;
        break;
      }
      if (sp == 0 || sq == 0 || sp == sq) continue;  // p is not on the triangle; q is far off it
      const int e1 = orient3d(p, q, t.a, t.b), e2 = orient3d(p, q, t.b, t.c), e3 = orient3d(p, q, t.c, t.a);
      if ((e1 > 0 || e2 > 0 || e3 > 0) && (e1 < 0 || e2 < 0 || e3 < 0)) continue;  // the line misses it
      if (e1 == 0 || e2 == 0 || e3 == 0) {  // through an edge or a vertex
        degenerate = true;
        break;
      }
      ++crossings;
    }
    if (!degenerate) return crossings % 2 ? OwnSide::inside : OwnSide::outside;
  }
  throw std::runtime_error("OwnInside: every ray direction meets an edge or a vertex of the surface");
}

}  // namespace nhmd::test
