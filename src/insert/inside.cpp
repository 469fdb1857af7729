// The ray-parity inside test (see inside.hpp for the method and why it is exact).
#include "insert/inside.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

#include "geometry/intersect.hpp"
#include "geometry/predicates.hpp"

namespace nhmd::insert {
namespace {

using geo::Point2;
using geo::Point3;

enum class Hit { none, crossing, on_surface };

template <class Tri>
Tri make_tri(const Point3& a, const Point3& b, const Point3& c) {
  Tri t{0, 0, 0, 0, 0, 0, {a, b, c}};
  t.xmin = std::min({a[0], b[0], c[0]});
  t.xmax = std::max({a[0], b[0], c[0]});
  t.ymin = std::min({a[1], b[1], c[1]});
  t.ymax = std::max({a[1], b[1], c[1]});
  t.zmin = std::min({a[2], b[2], c[2]});
  t.zmax = std::max({a[2], b[2], c[2]});
  return t;
}

/// Sign of orient2d(a, b, q) in (y, z), with the Simulation-of-Simplicity tie-break of
/// orient2d_perturbed_query when the exact sign `r` is 0.
inline int perturbed(int r, const Point2& a, const Point2& b) {
  if (r != 0) return r;
  if (a[1] != b[1]) return a[1] > b[1] ? 1 : -1;
  return (b[0] > a[0]) - (b[0] < a[0]);
}

/// How the +x ray from p (moved to y + e, z + e^2) meets triangle v: not at all, one
/// transversal crossing, or p is on the triangle. The caller has checked that (p.y, p.z) is
/// in the triangle's closed (y, z) box and that p.x <= xmax.
template <class Tri>
Hit ray_hit(const Tri& t, const Point3& p) {
  const Point2 q{p[1], p[2]};
  const Point2 a{t.v[0][1], t.v[0][2]}, b{t.v[1][1], t.v[1][2]}, c{t.v[2][1], t.v[2][2]};
  const int r1 = geo::orient2d(a, b, q), r2 = geo::orient2d(b, c, q), r3 = geo::orient2d(c, a, q);
  const bool pos = r1 > 0 || r2 > 0 || r3 > 0, neg = r1 < 0 || r2 < 0 || r3 < 0;
  if (pos && neg) return Hit::none;  // q strictly outside the projected triangle
  if (!pos && !neg) {
    // All zero: the projection is a segment (the triangle is parallel to x, the paper's
    // tangent case) with q on its line. The perturbed ray misses it; p may still lie on it.
    return p[0] >= t.xmin && geo::point_on_triangle(p, t.v[0], t.v[1], t.v[2]) ? Hit::on_surface : Hit::none;
  }
  // Now the projection is a proper triangle and q is in its closure, so p is on the triangle
  // iff it is in the triangle's plane.
  const int s1 = perturbed(r1, a, b), s2 = perturbed(r2, b, c), s3 = perturbed(r3, c, a);
  const bool crossed = s1 == s2 && s2 == s3;  // then s1 = sign of the normal's x component
  if (p[0] < t.xmin) return crossed ? Hit::crossing : Hit::none;  // hit at x >= xmin > p.x
  const int o = geo::orient3d(t.v[0], t.v[1], t.v[2], p);
  if (o == 0) return Hit::on_surface;
  // p + s*(1,0,0) meets the plane at s = -o/n_x (in sign): ahead of p iff o and n_x differ.
  return crossed && o != s1 ? Hit::crossing : Hit::none;
}

template <class Tri>
inline bool candidate(const Tri& t, const Point3& p) {
  return p[0] <= t.xmax && t.ymin <= p[1] && p[1] <= t.ymax && t.zmin <= p[2] && p[2] <= t.zmax;
}

}  // namespace

std::string_view to_string(Side s) {
  switch (s) {
    case Side::outside: return "outside";
    case Side::inside: return "inside";
    case Side::boundary: return "boundary";
  }
  return "?";
}

InsideTest::InsideTest(std::span<const geo::Point3> points, std::span<const std::array<index_t, 3>> triangles,
                       double cell_scale) {
  tris_.reserve(triangles.size());
  double wy = 0, wz = 0;  // sums of the triangles' projected box sizes
  for (const auto& t : triangles) {
    tris_.push_back(make_tri<Tri>(points[t[0]], points[t[1]], points[t[2]]));
    wy += tris_.back().ymax - tris_.back().ymin;
    wz += tris_.back().zmax - tris_.back().zmin;
    for (int k = 0; k < 3; ++k) box_.extend(points[t[k]]);
  }
  if (tris_.empty()) {
    cell_begin_.assign(2, 0);
    return;
  }
  // Grid over (y, z) with cells about the size of the mean projected triangle box (times
  // cell_scale), at most 4 cells per triangle; coarsened while large triangles would make
  // the cell lists much longer than the triangle count.
  const double n = static_cast<double>(tris_.size());
  const double ly = box_.hi[1] - box_.lo[1], lz = box_.hi[2] - box_.lo[2];
  const double sy = std::max(wy / n * cell_scale, ly / 8192), sz = std::max(wz / n * cell_scale, lz / 8192);
  double fy = sy > 0 ? ly / sy : 1, fz = sz > 0 ? lz / sz : 1;
  if (const double excess = fy * fz / (4 * n + 1024); excess > 1) {
    fy /= std::sqrt(excess);
    fz /= std::sqrt(excess);
  }
  auto clamp_cells = [](double f) { return static_cast<std::size_t>(std::clamp(f, 1.0, 8192.0)); };
  ny_ = clamp_cells(fy);
  nz_ = clamp_cells(fz);
  for (;;) {
    inv_dy_ = ly > 0 ? static_cast<double>(ny_) / ly : 0.0;
    inv_dz_ = lz > 0 ? static_cast<double>(nz_) / lz : 0.0;
    std::size_t entries = 0;
    for (const Tri& t : tris_)
      entries += (cell_y(t.ymax) - cell_y(t.ymin) + 1) * (cell_z(t.zmax) - cell_z(t.zmin) + 1);
    if (entries <= 16 * tris_.size() + 4096 || (ny_ == 1 && nz_ == 1)) break;
    ny_ = std::max<std::size_t>(1, ny_ / 2);
    nz_ = std::max<std::size_t>(1, nz_ / 2);
  }
  cell_begin_.assign(ny_ * nz_ + 1, 0);
  for (const Tri& t : tris_)
    for (std::size_t j = cell_z(t.zmin); j <= cell_z(t.zmax); ++j)
      for (std::size_t i = cell_y(t.ymin); i <= cell_y(t.ymax); ++i) ++cell_begin_[i + ny_ * j + 1];
  for (std::size_t k = 1; k < cell_begin_.size(); ++k) cell_begin_[k] += cell_begin_[k - 1];
  cell_tris_.resize(cell_begin_.back());
  std::vector<index_t> fill(cell_begin_.begin(), cell_begin_.end() - 1);
  for (std::size_t id = 0; id < tris_.size(); ++id) {
    const Tri& t = tris_[id];
    for (std::size_t j = cell_z(t.zmin); j <= cell_z(t.zmax); ++j)
      for (std::size_t i = cell_y(t.ymin); i <= cell_y(t.ymax); ++i)
        cell_tris_[fill[i + ny_ * j]++] = static_cast<index_t>(id);
  }
}

// Monotone in y (subtraction, a positive scale and floor are monotone), so a point inside a
// triangle's closed y-range maps into the range of cells the triangle was listed in.
// A NaN (an overflowing difference times a zero scale) goes to cell 0 like every other value
// of that axis, which keeps the map monotone.
std::size_t InsideTest::cell_y(double y) const {
  const double f = std::floor((y - box_.lo[1]) * inv_dy_);
  return f > 0 ? static_cast<std::size_t>(std::min(f, static_cast<double>(ny_ - 1))) : 0;
}
std::size_t InsideTest::cell_z(double z) const {
  const double f = std::floor((z - box_.lo[2]) * inv_dz_);
  return f > 0 ? static_cast<std::size_t>(std::min(f, static_cast<double>(nz_ - 1))) : 0;
}

InsideTest::InsideTest(const ToolSurface& surface) : InsideTest(surface.points, surface.triangles) {
  std::vector<geo::Box3> boxes;
  for (const auto& q : surface.warped_quads) {
    std::array<geo::Point3, 4> t{surface.points[q[0]], surface.points[q[1]], surface.points[q[2]], surface.points[q[3]]};
    if (geo::orient3d(t[0], t[1], t[2], t[3]) < 0) std::swap(t[1], t[2]);
    slivers_.push_back(t);
    boxes.push_back(geo::bounding_box(std::span<const geo::Point3>(t.data(), 4)));
  }
  if (!slivers_.empty()) sliver_tree_ = geo::BoxTree(boxes);
}

Side InsideTest::sliver_side(const geo::Point3& p) const {
  Side out = Side::outside;
  sliver_tree_.for_each_overlap(geo::Box3{p, p}, [&](index_t i) {
    if (out == Side::inside) return;
    const auto& [a, b, c, d] = slivers_[i];
    const int s[4] = {geo::orient3d(p, b, c, d), geo::orient3d(a, p, c, d), geo::orient3d(a, b, p, d),
                      geo::orient3d(a, b, c, p)};
    if (s[0] < 0 || s[1] < 0 || s[2] < 0 || s[3] < 0) return;
    out = s[0] > 0 && s[1] > 0 && s[2] > 0 && s[3] > 0 ? Side::inside : Side::boundary;
  });
  return out;
}

Side InsideTest::classify(const geo::Point3& p) const {
  if (!box_.contains(p)) return Side::outside;
  return classify_in_cell(p, cell_y(p[1]) + ny_ * cell_z(p[2]));
}

Side InsideTest::classify_in_cell(const geo::Point3& p, std::size_t k) const {
  if (!slivers_.empty())
    if (const Side w = sliver_side(p); w != Side::outside) return w;
  bool odd = false;
  for (index_t e = cell_begin_[k]; e < cell_begin_[k + 1]; ++e) {
    const Tri& t = tris_[cell_tris_[e]];
    if (!candidate(t, p)) continue;
    const Hit h = ray_hit(t, p);
    if (h == Hit::on_surface) return Side::boundary;
    odd ^= h == Hit::crossing;
  }
  return odd ? Side::inside : Side::outside;
}

void InsideTest::classify(std::span<const geo::Point3> points, std::span<Side> out, unsigned threads) const {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t n = points.size();
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(1, n / 4096)));
  // A large batch is visited grid cell by grid cell (a counting sort of the points by cell):
  // the triangles of a cell and of its neighbours are then read from cache, not memory, for
  // most points. The answers do not depend on the order (each point is classified alone).
  std::vector<index_t> order, key;
  const std::size_t cells = ny_ * nz_;
  if (n >= 4096 && cells <= 2 * n + 65536 && cells + 2 < static_cast<std::size_t>(invalid_index)) {
    key.resize(n);  // 1 + cell, 0 outside the box
    std::vector<index_t> start(cells + 2, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const geo::Point3& p = points[i];
      key[i] = box_.contains(p) ? static_cast<index_t>(1 + cell_y(p[1]) + ny_ * cell_z(p[2])) : 0;
      ++start[key[i] + 1];
    }
    for (std::size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
    order.resize(n);
    for (std::size_t i = 0; i < n; ++i) order[start[key[i]]++] = static_cast<index_t>(i);
  }
  auto run = [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) {
      if (order.empty()) {
        out[i] = classify(points[i]);
        continue;
      }
      const std::size_t at = order[i];
      out[at] = key[at] == 0 ? Side::outside : classify_in_cell(points[at], key[at] - 1);
    }
  };
  if (threads <= 1) {
    run(0, n);
    return;
  }
  std::vector<std::thread> pool;
  const std::size_t chunk = (n + threads - 1) / threads;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(run, std::min(n, t * chunk), std::min(n, (t + 1) * chunk));
  for (auto& th : pool) th.join();
}

std::vector<Side> InsideTest::classify(std::span<const geo::Point3> points, unsigned threads) const {
  std::vector<Side> out(points.size());
  classify(points, out, threads);
  return out;
}

Side classify_brute_force(std::span<const geo::Point3> points, std::span<const std::array<index_t, 3>> triangles,
                          const geo::Point3& p) {
  struct Tri {
    double xmin, xmax, ymin, ymax, zmin, zmax;
    geo::Point3 v[3];
  };
  bool odd = false;
  for (const auto& tr : triangles) {
    const Tri t = make_tri<Tri>(points[tr[0]], points[tr[1]], points[tr[2]]);
    if (!candidate(t, p)) continue;
    const Hit h = ray_hit(t, p);
    if (h == Hit::on_surface) return Side::boundary;
    odd ^= h == Hit::crossing;
  }
  return odd ? Side::inside : Side::outside;
}

}  // namespace nhmd::insert
