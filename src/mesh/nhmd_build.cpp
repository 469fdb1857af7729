// Construction of the NHMD arrays (Num_Elements, CI, CJ, CK, coordinates) from MeshArrays:
// a stable counting sort of the cells by type, then a stable counting sort of CI by node.
// Written for speed on large meshes (bench/links_bench.cpp): every array but CJ and CK is
// filled by appending to reserved storage, so no page is zero-filled and then overwritten,
// and runs of input cells that stay consecutive are copied into CI in one piece.
#include <fmt/format.h>

#include <algorithm>

#include "mesh/error.hpp"
#include "mesh/nhmd.hpp"

namespace nhmd {

Nhmd::Nhmd(const MeshArrays& mesh) {
  validate_arrays(mesh, "mesh");
  if (mesh.connectivity.size() >= static_cast<std::size_t>(invalid_index) ||
      mesh.points.size() >= static_cast<std::size_t>(invalid_index))
    throw InputError("mesh: too large for 32-bit indices: rebuild with -DNHMD_INDEX64=ON");
  const std::size_t n_cells = mesh.num_cells();
  const std::size_t n_nodes = mesh.points.size();
  const std::size_t nnz = mesh.connectivity.size();
  for (CellType t : mesh.cell_types) ++num_elements_[static_cast<int>(t)];
  for (int t = 0; t < 7; ++t) {
    nodes_per_type_[t] = static_cast<index_t>(descriptor(static_cast<CellType>(t)).num_nodes);
    reciprocal_[t] = ~std::uint64_t{0} / nodes_per_type_[t] + 1;
    cell_begin_[t + 1] = cell_begin_[t] + num_elements_[t];
    entry_begin_[t + 1] = entry_begin_[t] + num_elements_[t] * nodes_per_type_[t];
  }

  // Stable sort of the cells by type (a counting sort over the 7 types): from_input_ in input
  // order, to_input_ block by block with one pass over the types per type present.
  from_input_.reserve(n_cells);
  {
    std::array<index_t, 8> next = cell_begin_;
    for (CellType t : mesh.cell_types) from_input_.push_back(next[static_cast<int>(t)]++);
  }
  to_input_.reserve(n_cells);
  for (int t = 0; t < 7; ++t) {
    if (num_elements_[t] == 0) continue;
    if (num_elements_[t] == n_cells) {  // one type only: the identity
      for (std::size_t c = 0; c < n_cells; ++c) to_input_.push_back(static_cast<index_t>(c));
      break;
    }
    for (std::size_t c = 0; c < n_cells; ++c)
      if (static_cast<int>(mesh.cell_types[c]) == t) to_input_.push_back(static_cast<index_t>(c));
  }

  // CI: the cells' nodes in NHMD order. Input cells whose ids stay consecutive are contiguous
  // in mesh.connectivity too, so each such run is one copy (one in all for sorted input).
  ci_.reserve(nnz);
  for (std::size_t id = 0; id < n_cells;) {
    const index_t first = to_input_[id];
    std::size_t run = 1;
    while (id + run < n_cells && to_input_[id + run] == first + run) ++run;
    ci_.insert(ci_.end(), mesh.connectivity.begin() + mesh.offsets[first],
               mesh.connectivity.begin() + mesh.offsets[first + run]);
    id += run;
  }

  // CJ: positions of CI sorted by node, stable; CK: first position per node. Counts, then an
  // inclusive scan gives each node's end; filling from the last entry backwards decrements
  // each end to the node's start, so CK needs no second array and CJ comes out ascending.
  ck_.assign(n_nodes, 0);
  for (index_t v : ci_) ++ck_[v];
  index_t run = 0;
  for (index_t& c : ck_) c = run += c;
  cj_.resize(nnz);
  for (std::size_t k = nnz; k-- > 0;) cj_[--ck_[ci_[k]]] = static_cast<index_t>(k);

  // Coordinates: appended (a transform view would be an input range to vector::assign, which
  // then grows geometrically and copies).
  x_.reserve(n_nodes);
  y_.reserve(n_nodes);
  z_.reserve(n_nodes);
  for (const auto& p : mesh.points) {
    x_.push_back(p[0]);
    y_.push_back(p[1]);
    z_.push_back(p[2]);
  }
}

}  // namespace nhmd
