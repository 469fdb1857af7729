#include "io/msh_common.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "io/high_order.hpp"
#include "mesh/cell_type.hpp"

namespace nhmd::io::msh {

int supported_type_nodes(int id) {
  if (id == gmsh_point_type) return 1;
  if (auto t = cell_type_from_gmsh(id)) return num_nodes(*t);
  return 0;
}

std::optional<HighOrderType> high_order_type(std::int64_t id) {
  switch (id) {
    case 8: return HighOrderType{3, 1};
    case 9: return HighOrderType{6, 2};
    case 10: return HighOrderType{9, 3};
    case 11: return HighOrderType{10, 4};
    case 12: return HighOrderType{27, 5};
    case 13: return HighOrderType{18, 6};
    case 14: return HighOrderType{14, 7};
    case 16: return HighOrderType{8, 3};
    case 17: return HighOrderType{20, 5};
    case 18: return HighOrderType{15, 6};
    case 19: return HighOrderType{13, 7};
    default: return std::nullopt;
  }
}

const char* type_name(std::int64_t id) {
  // Names from Gmsh's GmshDefines.h / the MSH documentation, for the message only.
  static constexpr std::pair<int, const char*> names[] = {
      {8, "3-node second-order line"},       {9, "6-node second-order triangle"},
      {10, "9-node second-order quadrangle"}, {11, "10-node second-order tetrahedron"},
      {12, "27-node second-order hexahedron"}, {13, "18-node second-order prism"},
      {14, "14-node second-order pyramid"},   {16, "8-node second-order quadrangle"},
      {17, "20-node second-order hexahedron"}, {18, "15-node second-order prism"},
      {19, "13-node second-order pyramid"},   {20, "9-node third-order incomplete triangle"},
      {21, "10-node third-order triangle"},   {22, "12-node fourth-order incomplete triangle"},
      {23, "15-node fourth-order triangle"},  {24, "15-node fifth-order incomplete triangle"},
      {25, "21-node fifth-order triangle"},   {26, "4-node third-order edge"},
      {27, "5-node fourth-order edge"},       {28, "6-node fifth-order edge"},
      {29, "20-node third-order tetrahedron"}, {30, "35-node fourth-order tetrahedron"},
      {31, "56-node fifth-order tetrahedron"}, {92, "64-node third-order hexahedron"},
      {93, "125-node fourth-order hexahedron"},
  };
  for (const auto& [k, n] : names)
    if (k == id) return n;
  return "unknown type";
}

std::string second_order_message(std::int64_t id) {
  return fmt::format("element type {} ({}) is second order: {}", id, type_name(id), linear_option_hint);
}

std::string unsupported_type_message(std::int64_t id) {
  const char* what = type_name(id);
  return fmt::format(
      "element type {} ({}) is not supported: nhmd reads the linear Gmsh types 1-7 "
      "(line, triangle, quadrangle, tetrahedron, hexahedron, prism, pyramid), the second-order 8-14 and 16-19 "
      "with --linear, and skips points (15)",
      id, what);
}

std::optional<std::uint64_t> NodeTagMap::build(const std::vector<std::uint64_t>& tags) {
  size_ = tags.size();
  dense_.clear();
  sorted_.clear();
  std::uint64_t max_tag = 0;
  for (std::uint64_t t : tags) max_tag = std::max(max_tag, t);
  // Dense when it costs at most ~4 indices per node (plus a small constant).
  if (max_tag <= 4 * static_cast<std::uint64_t>(tags.size()) + 1024) {
    dense_.assign(static_cast<std::size_t>(max_tag) + 1, invalid_index);
    for (std::size_t i = 0; i < tags.size(); ++i) {
      if (dense_[tags[i]] != invalid_index) return tags[i];
      dense_[tags[i]] = static_cast<index_t>(i);
    }
    return std::nullopt;
  }
  sorted_.reserve(tags.size());
  for (std::size_t i = 0; i < tags.size(); ++i) sorted_.emplace_back(tags[i], static_cast<index_t>(i));
  std::sort(sorted_.begin(), sorted_.end());
  for (std::size_t i = 1; i < sorted_.size(); ++i)
    if (sorted_[i].first == sorted_[i - 1].first) return sorted_[i].first;
  return std::nullopt;
}

index_t NodeTagMap::find(std::uint64_t tag) const {
  if (!dense_.empty() || sorted_.empty()) return tag < dense_.size() ? dense_[tag] : invalid_index;
  auto it = std::lower_bound(sorted_.begin(), sorted_.end(), std::make_pair(tag, index_t{0}));
  return (it != sorted_.end() && it->first == tag) ? it->second : invalid_index;
}

}  // namespace nhmd::io::msh
