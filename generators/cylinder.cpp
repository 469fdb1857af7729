#include "generators/cylinder.hpp"

#include <stdexcept>

#include "generators/centered_split.hpp"
#include "generators/det_math.hpp"
#include "generators/rng.hpp"

namespace nhmd::gen {
namespace {

// A planar cross-section in the xy plane: 2D points and counter-clockwise quads.
struct Section {
  std::vector<std::array<double, 2>> points;
  std::vector<std::array<index_t, 4>> quads;
};

void check(const CylinderSpec& s) {
  if (s.axis < 0 || s.axis > 2) throw std::invalid_argument("cylinder: axis must be 0, 1 or 2");
  if (!(s.radius > 0 && s.length > 0)) throw std::invalid_argument("cylinder: radius and length must be > 0");
  if (s.block < 1 || s.rings < 1 || s.layers < 1) throw std::invalid_argument("cylinder: block, rings, layers must be >= 1");
}

// The O-grid: a central square of half-side a = 0.45 r cut into block x block quads, then `rings` layers blending each square boundary node into the
// circle point at the matching angle (-135 deg + 90 deg * t / block).
Section o_grid(const CylinderSpec& s) {
  Section sec;
  const int m = s.block, nr = s.rings;
  const double a = 0.45 * s.radius;
  auto sq = [&](int i) { return -a + 2 * a * (static_cast<double>(i) / m); };
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= m; ++i) sec.points.push_back({i == m ? a : sq(i), j == m ? a : sq(j)});
  auto inner = [&](int i, int j) { return static_cast<index_t>(i + (m + 1) * j); };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) sec.quads.push_back({inner(i, j), inner(i + 1, j), inner(i + 1, j + 1), inner(i, j + 1)});
  // Square boundary, counter-clockwise from (-a,-a): bottom, right, top, left.
  std::vector<index_t> boundary;
  for (int i = 0; i < m; ++i) boundary.push_back(inner(i, 0));
  for (int j = 0; j < m; ++j) boundary.push_back(inner(m, j));
  for (int i = m; i > 0; --i) boundary.push_back(inner(i, m));
  for (int j = m; j > 0; --j) boundary.push_back(inner(0, j));
  const int n = 4 * m;
  std::vector<std::vector<index_t>> ring(nr + 1, std::vector<index_t>(n));
  ring[0] = boundary;
  for (int r = 1; r <= nr; ++r)
    for (int t = 0; t < n; ++t) {
      const auto [c, sn] = cos_sin_turns(-0.375 + static_cast<double>(t) / n);
      const auto& p = sec.points[boundary[t]];
      const double w = static_cast<double>(r) / nr;
      const std::array<double, 2> q{s.radius * c, s.radius * sn};
      ring[r][t] = static_cast<index_t>(sec.points.size());
      sec.points.push_back(r == nr ? q : std::array<double, 2>{p[0] + w * (q[0] - p[0]), p[1] + w * (q[1] - p[1])});
    }
  for (int r = 0; r < nr; ++r)
    for (int t = 0; t < n; ++t) {
      const int u = (t + 1) % n;
      sec.quads.push_back({ring[r][t], ring[r + 1][t], ring[r + 1][u], ring[r][u]});
    }
  return sec;
}

Section annulus(const CylinderSpec& s) {
  if (!(s.inner_radius > 0 && s.inner_radius < s.radius)) throw std::invalid_argument("tube: need 0 < inner_radius < radius");
  if (s.around < 3) throw std::invalid_argument("tube: around must be >= 3");
  Section sec;
  for (int r = 0; r <= s.rings; ++r) {
    const double rho = r == s.rings ? s.radius : s.inner_radius + (s.radius - s.inner_radius) * (static_cast<double>(r) / s.rings);
    for (int t = 0; t < s.around; ++t) {
      const auto [c, sn] = cos_sin_turns(static_cast<double>(t) / s.around);
      sec.points.push_back({rho * c, rho * sn});
    }
  }
  auto id = [&](int r, int t) { return static_cast<index_t>((t % s.around) + s.around * r); };
  for (int r = 0; r < s.rings; ++r)
    for (int t = 0; t < s.around; ++t) sec.quads.push_back({id(r, t), id(r + 1, t), id(r + 1, t + 1), id(r, t + 1)});
  return sec;
}

// Sweeps the section along +z (layers), places it at spec.base along spec.axis.
MeshArrays sweep(const Section& sec, const CylinderSpec& s, bool prisms) {
  MeshArrays m;
  const auto np = static_cast<index_t>(sec.points.size());
  for (int k = 0; k <= s.layers; ++k) {
    const double z = k == s.layers ? s.length : s.length * (static_cast<double>(k) / s.layers);
    for (const auto& p : sec.points) m.points.push_back({p[0], p[1], z});
  }
  for (int k = 0; k < s.layers; ++k) {
    const index_t lo = np * static_cast<index_t>(k), hi = lo + np;
    for (const auto& q : sec.quads) {
      if (prisms) {
        m.add_cell(CellType::prism, {lo + q[0], lo + q[1], lo + q[2], hi + q[0], hi + q[1], hi + q[2]});
        m.add_cell(CellType::prism, {lo + q[0], lo + q[2], lo + q[3], hi + q[0], hi + q[2], hi + q[3]});
      } else {
        m.add_cell(CellType::hexahedron,
                   {lo + q[0], lo + q[1], lo + q[2], lo + q[3], hi + q[0], hi + q[1], hi + q[2], hi + q[3]});
      }
    }
  }
  align_z_to_axis(m, s.axis, {0, 0, 0});
  for (auto& p : m.points)
    for (int a = 0; a < 3; ++a) p[a] += s.base[a];
  return m;
}

}  // namespace

void align_z_to_axis(MeshArrays& m, int axis, const std::array<double, 3>& o) {
  if (axis == 2) return;
  for (auto& p : m.points) {
    const std::array<double, 3> d{p[0] - o[0], p[1] - o[1], p[2] - o[2]};
    std::array<double, 3> q{};
    q[axis] = d[2];
    q[(axis + 1) % 3] = d[0];
    q[(axis + 2) % 3] = d[1];
    p = {o[0] + q[0], o[1] + q[1], o[2] + q[2]};
  }
}

MeshArrays hex_cylinder(const CylinderSpec& s) {
  check(s);
  return sweep(o_grid(s), s, false);
}

MeshArrays hex_tube(const CylinderSpec& s) {
  check(s);
  return sweep(annulus(s), s, false);
}

MeshArrays prism_cylinder(const CylinderSpec& s) {
  check(s);
  return sweep(o_grid(s), s, true);
}

MeshArrays pyramid_tet_cylinder(const CylinderSpec& s, std::uint64_t seed) {
  const MeshArrays hexes = hex_cylinder(s);
  const std::vector<CellKind> kinds(hexes.num_cells(), CellKind::centered);
  const std::uint64_t salt = mix64(seed ^ 0x7079726574ULL);
  return split_hexes(hexes, kinds, [salt](const std::array<index_t, 4>& f) {
    return mix64(salt ^ mix64(f[0] ^ (std::uint64_t{f[1]} << 21) ^ (std::uint64_t{f[2]} << 42)) ^ f[3]) % 2 == 0;
  });
}

}  // namespace nhmd::gen
