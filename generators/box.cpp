#include "generators/box.hpp"

#include <stdexcept>

namespace nhmd::gen {

MeshArrays hex_box(const BoxSpec& s) {
  const int nx = s.cells[0], ny = s.cells[1], nz = s.cells[2];
  if (nx < 1 || ny < 1 || nz < 1) throw std::invalid_argument("hex_box: cells per axis must be >= 1");
  MeshArrays m;
  m.points.reserve(static_cast<std::size_t>(nx + 1) * (ny + 1) * (nz + 1));
  auto coord = [&](int axis, int i, int n) {
    // Exact at both ends: the last plane is hi, not lo + n*h.
    return i == n ? s.hi[axis] : s.lo[axis] + (s.hi[axis] - s.lo[axis]) * (static_cast<double>(i) / n);
  };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) m.points.push_back({coord(0, i, nx), coord(1, j, ny), coord(2, k, nz)});
  auto id = [&](int i, int j, int k) { return static_cast<index_t>(i + (nx + 1) * (j + (ny + 1) * k)); };
  const std::size_t ncells = static_cast<std::size_t>(nx) * ny * nz;
  m.cell_types.reserve(ncells);
  m.connectivity.reserve(8 * ncells);
  m.offsets.reserve(ncells + 1);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        m.add_cell(CellType::hexahedron, {id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                                          id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                                          id(i, j + 1, k + 1)});
  return m;
}

}  // namespace nhmd::gen
