#include "generators/surfaces.hpp"

#include <map>
#include <stdexcept>

#include "generators/det_math.hpp"

namespace nhmd::gen {
namespace {

// Nodes on the (unjittered) lattice of a box, created on first use, so planes and lines that
// cross share their nodes.
class Lattice {
 public:
  explicit Lattice(const BoxSpec& s) : s_(s) {
    for (int a = 0; a < 3; ++a)
      if (s.cells[a] < 1 || !(s.hi[a] > s.lo[a])) throw std::invalid_argument("lattice: bad box");
  }
  index_t node(MeshArrays& m, int i, int j, int k) {
    auto [it, fresh] = ids_.try_emplace({i, j, k}, static_cast<index_t>(m.points.size()));
    if (fresh) m.points.push_back({coord(0, i), coord(1, j), coord(2, k)});
    return it->second;
  }

 private:
  [[nodiscard]] double coord(int a, int i) const {
    const int n = s_.cells[a];
    return i == n ? s_.hi[a] : s_.lo[a] + (s_.hi[a] - s_.lo[a]) * (static_cast<double>(i) / n);
  }
  BoxSpec s_;
  std::map<std::array<int, 3>, index_t> ids_;
};

// Adds the quads of the lattice plane x[axis] = level (normal +axis).
void add_plane(MeshArrays& m, Lattice& lat, const BoxSpec& s, int axis, int level) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;  // (u, v, axis) is right-handed
  auto at = [&](int a, int b) {
    std::array<int, 3> ijk{};
    ijk[axis] = level;
    ijk[u] = a;
    ijk[v] = b;
    return lat.node(m, ijk[0], ijk[1], ijk[2]);
  };
  for (int b = 0; b < s.cells[v]; ++b)
    for (int a = 0; a < s.cells[u]; ++a) m.add_cell(CellType::quadrilateral, {at(a, b), at(a + 1, b), at(a + 1, b + 1), at(a, b + 1)});
}

}  // namespace

MeshArrays quad_plane(const BoxSpec& s, int axis) {
  if (axis < 0 || axis > 2) throw std::invalid_argument("quad_plane: axis must be 0, 1 or 2");
  if (s.cells[axis] % 2 != 0) throw std::invalid_argument("quad_plane: cells along the normal axis must be even");
  MeshArrays m;
  Lattice lat(s);
  add_plane(m, lat, s, axis, s.cells[axis] / 2);
  return m;
}

MeshArrays quad_cross(const BoxSpec& s) {
  if (s.cells[1] % 2 != 0 || s.cells[2] % 2 != 0)
    throw std::invalid_argument("quad_cross: cells along y and z must be even");
  MeshArrays m;
  Lattice lat(s);
  add_plane(m, lat, s, 2, s.cells[2] / 2);
  add_plane(m, lat, s, 1, s.cells[1] / 2);
  return m;
}

std::array<double, 2> hull_section(const HullSpec& h, double u) {
  // Smooth taper: 1 at midship (u = 0.55), 0.3/0.4 at the stern, 0.55/0.6 at the bow.
  const double w = u < 0.55 ? (0.55 - u) / 0.55 : (u - 0.55) / 0.45;
  const double w2 = w * w;
  const bool stern = u < 0.55;
  return {h.beam * (1.0 - (stern ? 0.7 : 0.45) * w2), h.depth * (1.0 - (stern ? 0.6 : 0.4) * w2)};
}

MeshArrays quad_hull(const HullSpec& h) {
  if (h.along < 1 || h.around < 2 || !(h.length > 0 && h.beam > 0 && h.depth > 0))
    throw std::invalid_argument("quad_hull: bad dimensions");
  MeshArrays m;
  for (int i = 0; i <= h.along; ++i) {
    const double u = static_cast<double>(i) / h.along;
    const auto [b, d] = hull_section(h, u);
    for (int j = 0; j <= h.around; ++j) {
      // t from -1/4 to +1/4 turn: starboard deck edge, keel, port deck edge.
      const auto [c, sn] = cos_sin_turns(-0.25 + 0.5 * static_cast<double>(j) / h.around);
      m.points.push_back({h.length * u, b * sn, -d * c});
    }
  }
  auto id = [&](int i, int j) { return static_cast<index_t>(j + (h.around + 1) * i); };
  // (i,j) -> (i,j+1) runs around the section (towards +y at the keel), (i+1) along +x: the
  // normal (section-dir) x (x-dir) is -z at the keel, away from the hull's inside.
  for (int i = 0; i < h.along; ++i)
    for (int j = 0; j < h.around; ++j)
      m.add_cell(CellType::quadrilateral, {id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i + 1, j)});
  return m;
}

MeshArrays line_network(const BoxSpec& s, int spacing) {
  if (spacing < 1) throw std::invalid_argument("line_network: spacing must be >= 1");
  MeshArrays m;
  Lattice lat(s);
  const int n[3] = {s.cells[0], s.cells[1], s.cells[2]};
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int b = 0; b <= n[v]; b += spacing)
      for (int a = 0; a <= n[u]; a += spacing)
        for (int t = 0; t < n[axis]; ++t) {
          std::array<int, 3> p{}, q{};
          p[u] = q[u] = a;
          p[v] = q[v] = b;
          p[axis] = t;
          q[axis] = t + 1;
          m.add_cell(CellType::line, {lat.node(m, p[0], p[1], p[2]), lat.node(m, q[0], q[1], q[2])});
        }
  }
  return m;
}

}  // namespace nhmd::gen
