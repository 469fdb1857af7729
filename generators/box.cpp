#include "generators/box.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "generators/centered_split.hpp"
#include "generators/rng.hpp"

namespace nhmd::gen {
namespace {

void check_spec(const BoxSpec& s) {
  for (int a = 0; a < 3; ++a) {
    if (s.cells[a] < 1) throw std::invalid_argument("box: cells per axis must be >= 1");
    if (!(s.hi[a] > s.lo[a])) throw std::invalid_argument("box: hi must exceed lo on every axis");
  }
  if (!(s.jitter >= 0 && s.jitter <= max_box_jitter))
    throw std::invalid_argument("box: jitter must be in [0, 0.1]");
}

struct Grid {
  int nx, ny, nz;
  [[nodiscard]] index_t id(int i, int j, int k) const {
    return static_cast<index_t>(i + (nx + 1) * (j + (ny + 1) * k));
  }
  /// The 8 hex nodes of cell (i,j,k) in internal order.
  [[nodiscard]] std::array<index_t, 8> hex(int i, int j, int k) const {
    return {id(i, j, k),     id(i + 1, j, k),     id(i + 1, j + 1, k),     id(i, j + 1, k),
            id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)};
  }
};

// Local unit-cube positions of the hex nodes, to orient the tets of a split exactly.
constexpr int kUnit[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

std::array<int, 4> oriented_tet(std::array<int, 4> t) {
  int e[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) e[r][c] = kUnit[t[r + 1]][c] - kUnit[t[0]][c];
  const int det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) - e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                  e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
  if (det == 0) throw std::logic_error("tet split: degenerate local tet");
  if (det < 0) std::swap(t[1], t[2]);
  return t;
}

void add_split(MeshArrays& m, const std::array<index_t, 8>& h, std::initializer_list<std::array<int, 4>> tets) {
  for (const auto& t : tets) {
    const auto o = oriented_tet(t);
    m.add_cell(CellType::tetrahedron, {h[o[0]], h[o[1]], h[o[2]], h[o[3]]});
  }
}

MeshArrays empty_with_grid(const BoxSpec& s) {
  MeshArrays m;
  m.points = box_grid_points(s);
  return m;
}

}  // namespace

std::vector<std::array<double, 3>> box_grid_points(const BoxSpec& s) {
  check_spec(s);
  const int nx = s.cells[0], ny = s.cells[1], nz = s.cells[2];
  std::vector<std::array<double, 3>> pts;
  pts.reserve(static_cast<std::size_t>(nx + 1) * (ny + 1) * (nz + 1));
  auto coord = [&](int axis, int i, int n) {
    // Exact at both ends: the last plane is hi, not lo + n*h.
    return i == n ? s.hi[axis] : s.lo[axis] + (s.hi[axis] - s.lo[axis]) * (static_cast<double>(i) / n);
  };
  Rng rng(mix64(s.seed));
  const int n[3] = {nx, ny, nz};
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        std::array<double, 3> p{coord(0, i, nx), coord(1, j, ny), coord(2, k, nz)};
        const int ijk[3] = {i, j, k};
        bool interior = true;
        for (int a = 0; a < 3; ++a) interior = interior && ijk[a] > 0 && ijk[a] < n[a];
        if (s.jitter > 0 && interior)
          for (int a = 0; a < 3; ++a) p[a] += rng.uniform(-s.jitter, s.jitter) * (s.hi[a] - s.lo[a]) / n[a];
        pts.push_back(p);
      }
  return pts;
}

MeshArrays hex_box(const BoxSpec& s) {
  MeshArrays m = empty_with_grid(s);
  const Grid g{s.cells[0], s.cells[1], s.cells[2]};
  const std::size_t ncells = static_cast<std::size_t>(g.nx) * g.ny * g.nz;
  m.cell_types.reserve(ncells);
  m.connectivity.reserve(8 * ncells);
  m.offsets.reserve(ncells + 1);
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) m.add_cell(CellType::hexahedron, g.hex(i, j, k));
  return m;
}

MeshArrays tet_box(const BoxSpec& s, int split) {
  if (split != 5 && split != 6) throw std::invalid_argument("tet_box: split must be 5 or 6");
  MeshArrays m = empty_with_grid(s);
  const Grid g{s.cells[0], s.cells[1], s.cells[2]};
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const auto h = g.hex(i, j, k);
        if (split == 6)  // Kuhn: the six monotone paths from corner 0 to corner 6
          add_split(m, h, {{0, 1, 2, 6}, {0, 1, 5, 6}, {0, 3, 2, 6}, {0, 3, 7, 6}, {0, 4, 5, 6}, {0, 4, 7, 6}});
        else if ((i + j + k) % 2 == 0)
          add_split(m, h, {{0, 1, 3, 4}, {1, 2, 3, 6}, {1, 4, 5, 6}, {3, 4, 6, 7}, {1, 3, 4, 6}});
        else
          add_split(m, h, {{0, 1, 2, 5}, {0, 2, 3, 7}, {0, 4, 5, 7}, {2, 5, 6, 7}, {0, 2, 5, 7}});
      }
  return m;
}

MeshArrays prism_box(const BoxSpec& s) {
  MeshArrays m = empty_with_grid(s);
  const Grid g{s.cells[0], s.cells[1], s.cells[2]};
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const auto h = g.hex(i, j, k);
        m.add_cell(CellType::prism, {h[0], h[1], h[2], h[4], h[5], h[6]});
        m.add_cell(CellType::prism, {h[0], h[2], h[3], h[4], h[6], h[7]});
      }
  return m;
}

MeshArrays hybrid_box(const BoxSpec& s) {
  if (s.cells[0] < 3) throw std::invalid_argument("hybrid_box: needs at least 3 cells along x");
  if (s.jitter > max_hybrid_jitter)
    throw std::invalid_argument(fmt::format("hybrid_box: jitter {} exceeds {} (its centred pyramids must stay "
                                            "star-shaped, box.hpp)",
                                            s.jitter, max_hybrid_jitter));
  const MeshArrays hexes = hex_box(s);
  const Grid g{s.cells[0], s.cells[1], s.cells[2]};
  const std::uint64_t salt = mix64(s.seed ^ 0x687962726964ULL);
  std::vector<CellKind> kinds;
  kinds.reserve(hexes.num_cells());
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        if (3 * i < g.nx) kinds.push_back(CellKind::hexahedron);
        else if (3 * i < 2 * g.nx) kinds.push_back(CellKind::prism_pair);
        else {
          const auto cell = static_cast<std::uint64_t>(i + g.nx * (j + g.ny * k));
          kinds.push_back(mix64(salt + cell) % 4 == 0 ? CellKind::hexahedron : CellKind::centered);
        }
      }
  return split_hexes(hexes, kinds, [salt](const std::array<index_t, 4>& face) {
    const std::uint64_t key = (std::uint64_t{face[0]} << 40) ^ (std::uint64_t{face[1]} << 20) ^ face[2] ^
                              (std::uint64_t{face[3]} << 60);
    return mix64(salt ^ key) % 4 == 0;  // a quarter of the free faces stay quads (pyramids)
  });
}

}  // namespace nhmd::gen
