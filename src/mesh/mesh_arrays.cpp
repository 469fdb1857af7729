#include "mesh/mesh_arrays.hpp"

#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include "mesh/error.hpp"

namespace nhmd {

void MeshArrays::add_cell(CellType type, std::span<const index_t> nodes) {
  if (static_cast<int>(nodes.size()) != num_nodes(type))
    throw std::invalid_argument(fmt::format("add_cell: {} needs {} nodes, got {}", name(type),
                                            num_nodes(type), nodes.size()));
  cell_types.push_back(type);
  connectivity.insert(connectivity.end(), nodes.begin(), nodes.end());
  offsets.push_back(static_cast<index_t>(connectivity.size()));
}

std::string MeshArrays::typed_cell_name(std::size_t c) const {
  const std::string type(name(cell_types[c]));
  if (!file_ids.cells.applies(num_cells())) return entity_name(file_ids.cells, num_cells(), c, type.c_str());
  return type + " " + cell_name(c);
}

int MeshArrays::dimension() const {
  int d = 0;
  for (CellType t : cell_types) d = std::max(d, nhmd::dimension(t));
  return d;
}

std::array<std::size_t, 7> MeshArrays::count_by_type() const {
  std::array<std::size_t, 7> n{};
  for (CellType t : cell_types) ++n[static_cast<int>(t)];
  return n;
}

void validate_arrays(const MeshArrays& m, const std::string& source) {
  if (m.offsets.size() != m.cell_types.size() + 1 || m.offsets.front() != 0 ||
      m.offsets.back() != m.connectivity.size())
    throw InputError(fmt::format("{}: inconsistent cell offsets", source));
  for (std::size_t c = 0; c < m.cell_types.size(); ++c) {
    if (static_cast<int>(m.cell_types[c]) >= num_cell_types)
      throw InputError(fmt::format("{}: cell {}: unknown cell type", source, c));
    if (m.offsets[c + 1] - m.offsets[c] != static_cast<index_t>(num_nodes(m.cell_types[c])))
      throw InputError(fmt::format("{}: cell {}: {} needs {} nodes, has {}", source, c,
                                   name(m.cell_types[c]), num_nodes(m.cell_types[c]),
                                   m.offsets[c + 1] - m.offsets[c]));
    for (index_t v : m.cell(c))
      if (v >= m.points.size())
        throw InputError(fmt::format("{}: cell {}: node index {} out of range (mesh has {} nodes)",
                                     source, c, v, m.points.size()));
  }
  for (std::size_t i = 0; i < m.points.size(); ++i)
    for (double x : m.points[i])
      if (!std::isfinite(x))
        throw InputError(fmt::format("{}: node {}: coordinate is not finite ({})", source, i, x));
  for (const auto& [key, values] : m.cell_data)
    if (values.size() != m.cell_types.size())
      throw InputError(fmt::format("{}: cell data '{}' has {} values for {} cells", source, key,
                                   values.size(), m.cell_types.size()));
  auto check_fields = [&](const std::map<std::string, DataArray>& fields, std::size_t n, const char* what) {
    for (const auto& [key, a] : fields)
      if (a.components < 1 || a.values.size() != n * static_cast<std::size_t>(a.components))
        throw InputError(fmt::format("{}: {} data '{}' has {} values for {} {}s of {} component(s)", source, what,
                                     key, a.values.size(), n, what, a.components));
  };
  check_fields(m.point_data, m.points.size(), "point");
  check_fields(m.cell_fields, m.cell_types.size(), "cell");
}

}  // namespace nhmd
