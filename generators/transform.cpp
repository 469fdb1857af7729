#include "generators/transform.hpp"

#include <algorithm>
#include <stdexcept>

#include "generators/rng.hpp"

namespace nhmd::gen {

Vec3 Rotation::apply(const Vec3& p) const {
  Vec3 q{};
  for (int i = 0; i < 3; ++i) q[i] = m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2];
  return q;
}

Rotation rotation_from_quaternion(int a, int b, int c, int d) {
  const long long n = 1LL * a * a + 1LL * b * b + 1LL * c * c + 1LL * d * d;
  if (n == 0) throw std::invalid_argument("rotation_from_quaternion: zero quaternion");
  const long long q[3][3] = {{1LL * a * a + b * b - c * c - d * d, 2LL * (b * c - a * d), 2LL * (b * d + a * c)},
                             {2LL * (b * c + a * d), 1LL * a * a - b * b + c * c - d * d, 2LL * (c * d - a * b)},
                             {2LL * (b * d - a * c), 2LL * (c * d + a * b), 1LL * a * a - b * b - c * c + d * d}};
  Rotation r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = static_cast<double>(q[i][j]) / static_cast<double>(n);
  return r;
}

Rotation seeded_rotation(std::uint64_t seed) {
  Rng rng(mix64(seed ^ 0x726f746174696f6eULL));
  auto nonzero = [&] {
    const int v = 1 + static_cast<int>(rng.below(5));
    return rng.below(2) ? v : -v;
  };
  const int a = static_cast<int>(rng.below(11)) - 5;
  return rotation_from_quaternion(a, nonzero(), nonzero(), nonzero());
}

void rotate(MeshArrays& m, const Rotation& r, const Vec3& c) {
  for (auto& p : m.points) {
    const Vec3 q = r.apply({p[0] - c[0], p[1] - c[1], p[2] - c[2]});
    p = {c[0] + q[0], c[1] + q[1], c[2] + q[2]};
  }
}

void translate(MeshArrays& m, const Vec3& t) {
  for (auto& p : m.points)
    for (int i = 0; i < 3; ++i) p[i] += t[i];
}

void scale(MeshArrays& m, const Vec3& s, const Vec3& c) {
  for (auto& p : m.points)
    for (int i = 0; i < 3; ++i) p[i] = c[i] + s[i] * (p[i] - c[i]);
}

void append(MeshArrays& a, const MeshArrays& b) {
  const auto shift = static_cast<index_t>(a.points.size());
  const std::size_t a_cells = a.num_cells();
  a.points.insert(a.points.end(), b.points.begin(), b.points.end());
  for (std::size_t c = 0; c < b.num_cells(); ++c) {
    a.cell_types.push_back(b.cell_types[c]);
    for (index_t v : b.cell(c)) a.connectivity.push_back(v + shift);
    a.offsets.push_back(static_cast<index_t>(a.connectivity.size()));
  }
  for (auto& [key, values] : a.cell_data) {
    auto it = b.cell_data.find(key);
    if (it != b.cell_data.end()) values.insert(values.end(), it->second.begin(), it->second.end());
    else values.resize(a.num_cells(), 0);
  }
  for (const auto& [key, values] : b.cell_data) {
    if (a.cell_data.count(key)) continue;
    auto& v = a.cell_data[key];
    v.assign(a_cells, 0);
    v.insert(v.end(), values.begin(), values.end());
  }
}

Box3 bounding_box(const MeshArrays& m) {
  Box3 b;
  if (m.points.empty()) return b;
  b.lo = b.hi = m.points.front();
  for (const auto& p : m.points)
    for (int i = 0; i < 3; ++i) {
      b.lo[i] = std::min(b.lo[i], p[i]);
      b.hi[i] = std::max(b.hi[i], p[i]);
    }
  return b;
}

}  // namespace nhmd::gen
