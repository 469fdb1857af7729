#include "io/high_order.hpp"

#include <string>

namespace nhmd::io {

void Linearizer::add(std::span<const index_t> others) {
  ++cells_;
  others_.insert(others_.end(), others.begin(), others.end());
}

ReadReport Linearizer::finish(MeshArrays& m) const {
  ReadReport r;
  r.linearized_cells = cells_;
  if (others_.empty()) return r;
  const std::size_t n = m.points.size();
  std::vector<char> drop(n, 0);
  for (index_t v : others_)
    if (v < n) drop[v] = 1;
  for (index_t v : m.connectivity)
    if (v < n) drop[v] = 0;  // a corner of some cell: kept
  std::vector<index_t> new_index(n, invalid_index);
  std::size_t kept = 0;
  for (std::size_t v = 0; v < n; ++v)
    if (!drop[v]) new_index[v] = static_cast<index_t>(kept++);
  r.dropped_nodes = n - kept;
  if (r.dropped_nodes == 0) return r;

  for (index_t& v : m.connectivity)
    if (v < n) v = new_index[v];
  std::vector<std::array<double, 3>> points;
  points.reserve(kept);
  for (std::size_t v = 0; v < n; ++v)
    if (!drop[v]) points.push_back(m.points[v]);
  m.points = std::move(points);
  for (auto& [name, a] : m.point_data) {
    const auto k = static_cast<std::size_t>(a.components);
    if (a.values.size() != n * k) continue;  // validate_arrays reports it
    std::vector<double> values;
    values.reserve(kept * k);
    for (std::size_t v = 0; v < n; ++v)
      if (!drop[v]) values.insert(values.end(), a.values.begin() + v * k, a.values.begin() + (v + 1) * k);
    a.values = std::move(values);
  }
  Numbering& ids = m.file_ids.nodes;
  if (ids.applies(n)) {
    const std::string word = ids.word(0);
    std::vector<std::int64_t> file_ids;
    file_ids.reserve(kept);
    for (std::size_t v = 0; v < n; ++v)
      if (!drop[v]) file_ids.push_back(ids.id(v));
    ids = Numbering::from_ids(word, std::move(file_ids));
  }
  return r;
}

}  // namespace nhmd::io
