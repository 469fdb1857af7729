// TetGen inside oracle (see inside.hpp): plain C++ over tetgen_wrap (no CGAL here, so the
// two opinions share no code but the Surface they are given).
#include <algorithm>
#include <cmath>
#include <deque>
#include <fmt/format.h>
#include <stdexcept>
#include <unordered_set>

#include "mesh/error.hpp"
#include "reference/inside.hpp"
#include "reference/tetgen_wrap.hpp"

namespace nhmd::ref {
namespace {
std::uint64_t face_key(std::array<int, 3> f) {
  std::sort(f.begin(), f.end());
  return (static_cast<std::uint64_t>(f[0]) << 42) ^ (static_cast<std::uint64_t>(f[1]) << 21) ^
         static_cast<std::uint64_t>(f[2]);
}
int sgn(double x) { return (x > 0) - (x < 0); }
// The sign of det(b - a, c - a, d - a) by TetGen's (Shewchuk's) exact orient3d, whose sign is
// the opposite.
int tetgen_orientation(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c,
                       const std::array<double, 3>& d) {
  return -sgn(tetgen::orient3d(a, b, c, d));
}
}  // namespace

struct TetgenInside::Impl {
  tetgen::TetMesh tm;
  std::vector<Side> cls;  // per tet: inside or outside
  // Bucket grid over the tets' boxes for point location.
  std::array<double, 3> lo{}, h{};
  std::array<int, 3> n{};
  std::vector<std::vector<int>> buckets;
  Surface slivers;  // for the warped-quad rule

  int index(int axis, double x) const {
    const double t = std::floor((x - lo[axis]) / h[axis]);
    return static_cast<int>(std::clamp(t, 0.0, static_cast<double>(n[axis] - 1)));
  }
};

TetgenInside::TetgenInside(const Surface& s) : impl_(std::make_unique<Impl>()) {
  if (s.triangles.empty()) throw InputError("empty tool surface");
  impl_->slivers.slivers = s.slivers;
  impl_->slivers.sliver_max_dx = s.sliver_max_dx;
  tetgen::Plc plc;
  plc.points = s.points;
  plc.triangles = s.triangles;
  plc.markers.assign(s.triangles.size(), 1);
  std::array<double, 3> lo = s.points[0], hi = s.points[0];
  for (const auto& p : s.points)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  double size = 0;
  for (int k = 0; k < 3; ++k) size = std::max(size, hi[k] - lo[k]);
  std::array<double, 3> blo, bhi;
  for (int k = 0; k < 3; ++k) {
    const double c = 0.5 * (lo[k] + hi[k]), r = 0.5 * (hi[k] - lo[k]) + 0.5 * size + 1.0;
    blo[k] = c - 2 * r;
    bhi[k] = c + 2 * r;
  }
  const index_t b0 = static_cast<index_t>(plc.points.size());
  for (int i = 0; i < 8; ++i) plc.points.push_back({i & 1 ? bhi[0] : blo[0], i & 2 ? bhi[1] : blo[1], i & 4 ? bhi[2] : blo[2]});
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    plc.triangles.push_back({b0 + q[0], b0 + q[1], b0 + q[2]});
    plc.triangles.push_back({b0 + q[0], b0 + q[2], b0 + q[3]});
    plc.markers.push_back(2);
    plc.markers.push_back(2);
  }
  Impl& I = *impl_;
  try {
    I.tm = tetgen::tetrahedralize(plc, "pYMnQz");
  } catch (const std::runtime_error& e) {
    throw InputError(fmt::format("TetGen cannot tetrahedralize the tool surface ({}): is it self-intersecting?",
                                 e.what()));
  }
  const auto& tm = I.tm;
  std::unordered_set<std::uint64_t> tool_faces;
  for (std::size_t f = 0; f < tm.subfaces.size(); ++f)
    if (tm.subface_markers[f] == 1) tool_faces.insert(face_key(tm.subfaces[f]));
  // 0-1 BFS from the tets on the box: crossing a tool face flips the side.
  const std::size_t nt = tm.tets.size();
  std::vector<int> level(nt, -1);
  std::deque<std::pair<int, int>> q;
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 4; ++k)
      if (tm.neighbors[t][k] < 0) q.push_back({static_cast<int>(t), 0});
  while (!q.empty()) {
    const auto [t, l] = q.front();
    q.pop_front();
    if (level[t] >= 0 && level[t] <= l) continue;
    level[t] = l;
    for (int k = 0; k < 4; ++k) {
      const int u = tm.neighbors[t][k];
      if (u < 0 || level[u] >= 0) continue;
      std::array<int, 3> f;
      for (int i = 0, j = 0; i < 4; ++i)
        if (i != k) f[j++] = tm.tets[t][i];
      if (tool_faces.count(face_key(f))) q.push_back({u, l + 1});
      else q.push_front({u, l});
    }
  }
  I.cls.resize(nt);
  for (std::size_t t = 0; t < nt; ++t) I.cls[t] = level[t] % 2 == 1 ? Side::inside : Side::outside;
  // Buckets.
  const int per_axis = std::max(1, static_cast<int>(std::cbrt(static_cast<double>(nt) / 4)));
  for (int k = 0; k < 3; ++k) {
    I.lo[k] = blo[k];
    I.n[k] = per_axis;
    I.h[k] = (bhi[k] - blo[k]) / per_axis;
  }
  I.buckets.resize(static_cast<std::size_t>(per_axis) * per_axis * per_axis);
  for (std::size_t t = 0; t < nt; ++t) {
    std::array<int, 3> a{I.n[0], I.n[1], I.n[2]}, b{-1, -1, -1};
    for (int v : tm.tets[t])
      for (int k = 0; k < 3; ++k) {
        const int i = I.index(k, tm.points[v][k]);
        a[k] = std::min(a[k], i);
        b[k] = std::max(b[k], i);
      }
    for (int z = a[2]; z <= b[2]; ++z)
      for (int y = a[1]; y <= b[1]; ++y)
        for (int x = a[0]; x <= b[0]; ++x)
          I.buckets[(static_cast<std::size_t>(z) * I.n[1] + y) * I.n[0] + x].push_back(static_cast<int>(t));
  }
}

TetgenInside::~TetgenInside() = default;
std::size_t TetgenInside::num_tets() const { return impl_->tm.tets.size(); }

Side TetgenInside::side(const std::array<double, 3>& p) const {
  const Impl& I = *impl_;
  if (const auto w = sliver_side(I.slivers, p, &tetgen_orientation)) return *w;
  for (int k = 0; k < 3; ++k)
    if (!(p[k] > I.lo[k] && p[k] < I.lo[k] + I.n[k] * I.h[k])) return Side::outside;
  const auto& bucket =
      I.buckets[(static_cast<std::size_t>(I.index(2, p[2])) * I.n[1] + I.index(1, p[1])) * I.n[0] + I.index(0, p[0])];
  bool seen[2] = {false, false};
  for (int t : bucket) {
    const auto& v = I.tm.tets[t];
    const auto& a = I.tm.points[v[0]];
    const auto& b = I.tm.points[v[1]];
    const auto& c = I.tm.points[v[2]];
    const auto& d = I.tm.points[v[3]];
    const int o = sgn(tetgen::orient3d(a, b, c, d));
    if (o == 0) continue;
    const int s[4] = {sgn(tetgen::orient3d(p, b, c, d)), sgn(tetgen::orient3d(a, p, c, d)),
                      sgn(tetgen::orient3d(a, b, p, d)), sgn(tetgen::orient3d(a, b, c, p))};
    bool in = true;
    for (int x : s) in = in && (x == o || x == 0);
    if (in) seen[I.cls[t] == Side::inside] = true;
  }
  if (seen[0] && seen[1]) return Side::boundary;
  return seen[1] ? Side::inside : Side::outside;
}

}  // namespace nhmd::ref
