#include "check/self_overlap.hpp"

#include <algorithm>
#include <functional>
#include <thread>

#include "geometry/box_tree.hpp"
#include "geometry/intersect.hpp"

namespace nhmd::check {

namespace {

int sign_of_difference(double x, double y) { return (x > y) - (x < y); }  // exact for doubles

// Ray a->v lies in the closed convex sector of rays a->u1 .. a->u2 (counter-clockwise, the
// sector of a non-degenerate triangle at its corner a), in 2D.
bool ray_in_sector(const geo::Point2& a, const geo::Point2& u1, const geo::Point2& u2, const geo::Point2& v) {
  const int s1 = geo::orient2d(a, u1, v), s2 = geo::orient2d(a, v, u2);
  if (s1 < 0 || s2 < 0) return false;
  if (s1 > 0 && s2 > 0) return true;
  // On one bounding line: inside iff pointing the same way as that side (not opposite).
  const geo::Point2& u = s1 == 0 ? u1 : u2;
  for (int k = 0; k < 2; ++k)
    if (const int d = sign_of_difference(u[k], a[k]); d != 0) return d == sign_of_difference(v[k], a[k]);
  return false;
}

// Fast decision for two triangles sharing exactly the vertex s.p[i] == t.p[j]: their
// intersection is convex and contains that vertex, so they meet beyond it iff it holds a
// direction of both corners. 1: they do not meet beyond it; 0: they do; -1: not decided here.
int shared_vertex_fast(const geo::IdSimplex& s, int i, const geo::IdSimplex& t, int j) {
  const geo::Point3 &a = s.p[i], &b = s.p[(i + 1) % 3], &c = s.p[(i + 2) % 3];
  const geo::Point3 &d = t.p[(j + 1) % 3], &e = t.p[(j + 2) % 3];
  const int od = geo::orient3d(a, b, c, d), oe = geo::orient3d(a, b, c, e);
  if (od == oe && od != 0) return 1;  // t's far edge strictly on one side of s's plane
  if (od != 0 || oe != 0) return -1;
  // Coplanar: compare the corner sectors in a projection that keeps s non-degenerate.
  int axis = -1;
  for (int k = 2; k >= 0 && axis < 0; --k)
    if (geo::orient2d_projected(a, b, c, k) != 0) axis = k;
  if (axis < 0 || geo::orient2d_projected(a, d, e, axis) == 0) return -1;
  geo::Point2 A = geo::project(a, axis), B = geo::project(b, axis), C = geo::project(c, axis);
  geo::Point2 D = geo::project(d, axis), E = geo::project(e, axis);
  if (geo::orient2d(A, B, C) < 0) std::swap(B, C);
  if (geo::orient2d(A, D, E) < 0) std::swap(D, E);
  return ray_in_sector(A, B, C, D) || ray_in_sector(A, D, E, B) ? 0 : 1;
}

// Fast decision for triangles without a shared id: true if a plane of one, or (coplanar) a
// line through an edge of one, has the other strictly on its far side (then they are
// disjoint). False: not decided here.
bool separated_fast(const geo::IdSimplex& s, const geo::IdSimplex& t) {
  bool coplanar = true;
  for (const auto& pair : {std::array<const geo::IdSimplex*, 2>{&s, &t}, std::array<const geo::IdSimplex*, 2>{&t, &s}}) {
    const geo::IdSimplex &u = *pair[0], &v = *pair[1];
    int o[3];
    for (int k = 0; k < 3; ++k) o[k] = geo::orient3d(u.p[0], u.p[1], u.p[2], v.p[k]);
    if (o[0] == o[1] && o[1] == o[2] && o[0] != 0) return true;
    coplanar = coplanar && o[0] == 0 && o[1] == 0 && o[2] == 0;
  }
  if (!coplanar) return false;
  int axis = -1;
  for (int k = 2; k >= 0 && axis < 0; --k)
    if (geo::orient2d_projected(s.p[0], s.p[1], s.p[2], k) != 0) axis = k;
  if (axis < 0) return false;
  for (const auto& pair : {std::array<const geo::IdSimplex*, 2>{&s, &t}, std::array<const geo::IdSimplex*, 2>{&t, &s}}) {
    const geo::IdSimplex &u = *pair[0], &v = *pair[1];
    for (int e = 0; e < 3; ++e) {
      const geo::Point2 a = geo::project(u.p[e], axis), b = geo::project(u.p[(e + 1) % 3], axis);
      const int own = geo::orient2d(a, b, geo::project(u.p[(e + 2) % 3], axis));
      if (own == 0) return false;
      bool all_far = true;
      for (int k = 0; k < 3 && all_far; ++k) all_far = geo::orient2d(a, b, geo::project(v.p[k], axis)) == -own;
      if (all_far) return true;
    }
  }
  return false;
}

bool improper(const geo::IdSimplex& s, const geo::IdSimplex& t) {
  if (s.size == 3 && t.size == 3) {
    int si = -1, tj = -1, shared = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (s.ids[i] == t.ids[j]) ++shared, si = i, tj = j;
    if (shared == 1) {
      const int f = shared_vertex_fast(s, si, t, tj);
      if (f >= 0) return f == 0;
    }
    if (shared == 0 && separated_fast(s, t)) return false;
  }
  return geo::improper_intersection(s, t);
}

}  // namespace

std::vector<std::pair<index_t, index_t>> improper_pairs(const std::vector<OwnedSimplex>& simplices, unsigned threads) {
  const std::size_t n = simplices.size();
  std::vector<char> usable(n, 1);
  std::vector<geo::Box3> boxes(n);
  for (std::size_t i = 0; i < n; ++i) {
    const geo::IdSimplex& s = simplices[i].s;
    boxes[i] = geo::bounding_box(std::span<const geo::Point3>(s.p.data(), static_cast<std::size_t>(s.size)));
    usable[i] = s.size == 3 ? !geo::collinear(s.p[0], s.p[1], s.p[2]) : s.p[0] != s.p[1];
    if (!usable[i]) boxes[i] = geo::Box3{};  // empty: never reported
  }
  const geo::BoxTree tree(boxes);
  // Simplex i is tested against the j > i whose boxes meet its own, in chunks of i.
  auto scan = [&](std::size_t begin, std::size_t end, std::vector<std::pair<index_t, index_t>>& out) {
    for (std::size_t i = begin; i < end; ++i) {
      if (!usable[i]) continue;
      const OwnedSimplex& a = simplices[i];
      tree.for_each_overlap(boxes[i], [&](index_t j) {
        if (j <= i || !usable[j]) return;
        const OwnedSimplex& b = simplices[j];
        if (a.owner == b.owner) return;
        const std::pair<index_t, index_t> key = std::minmax(a.owner, b.owner);
        if (!out.empty() && out.back() == key) return;  // cheap repeat filter; sorted below
        if (improper(a.s, b.s)) out.emplace_back(key);
      });
    }
  };
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, 1 + n / 4096));
  std::vector<std::vector<std::pair<index_t, index_t>>> parts(threads);
  std::vector<std::thread> workers;
  for (unsigned t = 1; t < threads; ++t) workers.emplace_back(scan, n * t / threads, n * (t + 1) / threads, std::ref(parts[t]));
  scan(0, n / threads, parts[0]);
  for (auto& w : workers) w.join();
  std::vector<std::pair<index_t, index_t>> out;
  for (const auto& part : parts) out.insert(out.end(), part.begin(), part.end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace nhmd::check
