// Construction of the NHMD arrays (Num_Elements, CI, CJ, CK, coordinates) from MeshArrays:
// a stable counting sort of the cells by type, then a stable counting sort of CI by node.
#include <fmt/format.h>

#include <utility>

#include "mesh/error.hpp"
#include "mesh/nhmd.hpp"

namespace nhmd {

Nhmd::Nhmd(const MeshArrays& mesh) {
  validate_arrays(mesh, "mesh");
  if (mesh.connectivity.size() >= static_cast<std::size_t>(invalid_index) ||
      mesh.points.size() >= static_cast<std::size_t>(invalid_index))
    throw InputError("mesh: too large for 32-bit indices: rebuild with -DNHMD_INDEX64=ON");
  const std::size_t n_cells = mesh.num_cells();
  for (CellType t : mesh.cell_types) ++num_elements_[static_cast<int>(t)];
  for (int t = 0; t < 7; ++t) {
    nodes_per_type_[t] = static_cast<index_t>(descriptor(static_cast<CellType>(t)).num_nodes);
    cell_begin_[t + 1] = cell_begin_[t] + num_elements_[t];
    entry_begin_[t + 1] = entry_begin_[t] + num_elements_[t] * nodes_per_type_[t];
  }
  // Stable sort of the cells by type: a counting sort over the 7 types.
  to_input_.resize(n_cells);
  from_input_.resize(n_cells);
  {
    std::array<index_t, 8> next = cell_begin_;
    for (std::size_t c = 0; c < n_cells; ++c) {
      const index_t id = next[static_cast<int>(mesh.cell_types[c])]++;
      to_input_[id] = static_cast<index_t>(c);
      from_input_[c] = id;
    }
  }
  ci_.resize(mesh.connectivity.size());
  for (std::size_t id = 0; id < n_cells; ++id) {
    auto src = mesh.cell(to_input_[id]);
    std::copy(src.begin(), src.end(), ci_.begin() + first_entry(CellId(static_cast<index_t>(id))));
  }
  // CJ: positions of CI sorted by node, stable (a counting sort); CK: first position per node.
  const std::size_t n_nodes = mesh.points.size();
  ck_.assign(n_nodes, 0);
  for (index_t v : ci_) ++ck_[v];
  index_t run = 0;
  for (std::size_t i = 0; i < n_nodes; ++i) run += std::exchange(ck_[i], run);
  cj_.resize(ci_.size());
  {
    std::vector<index_t> fill(ck_);
    for (std::size_t k = 0; k < ci_.size(); ++k) cj_[fill[ci_[k]]++] = static_cast<index_t>(k);
  }
  x_.resize(n_nodes);
  y_.resize(n_nodes);
  z_.resize(n_nodes);
  for (std::size_t i = 0; i < n_nodes; ++i) {
    x_[i] = mesh.points[i][0];
    y_[i] = mesh.points[i][1];
    z_[i] = mesh.points[i][2];
  }
}

}  // namespace nhmd
