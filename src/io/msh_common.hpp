// Internal to the Gmsh MSH reader and writer (msh.cpp, msh_write.cpp): the Gmsh element type
// ids nhmd knows about (the seven linear cells, the point, and names of the higher-order ones
// for error messages) and the map from sparse Gmsh node tags to dense node indices.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mesh/index.hpp"

namespace nhmd::io::msh {

/// Gmsh's point element (one node). nhmd drops these cells on read (the node stays).
inline constexpr int gmsh_point_type = 15;

/// Nodes per element of Gmsh type `id` for the types nhmd reads (1..7 and 15); 0 for others.
[[nodiscard]] int supported_type_nodes(int id);

/// A second-order Gmsh type nhmd reads with --linear (io/high_order.hpp): its node count and the
/// linear type of its corners (the first num_nodes(linear) nodes, in that type's order).
struct HighOrderType {
  int nodes = 0;
  int linear = 0;  // Gmsh id of the linear type
};
/// Types 8-14 and 16-19 (line3, tri6, quad9, tet10, hex27, prism18, pyramid14, quad8, hex20,
/// prism15, pyramid13); nullopt for others.
[[nodiscard]] std::optional<HighOrderType> high_order_type(std::int64_t id);

/// Gmsh's name of a type id for messages ("10-node second-order tetrahedron", "unknown type").
[[nodiscard]] const char* type_name(std::int64_t id);

/// "element type 11 (10-node second-order tetrahedron) is not supported: ..." for any id
/// that supported_type_nodes() and high_order_type() reject.
[[nodiscard]] std::string unsupported_type_message(std::int64_t id);

/// "element type 11 (10-node second-order tetrahedron) is second order: nhmd holds ... --linear".
[[nodiscard]] std::string second_order_message(std::int64_t id);

/// Sparse Gmsh node tags (any positive integers, any order) -> dense indices 0..n-1 in file
/// order. Dense lookup table when the largest tag is small next to n, sorted pairs otherwise,
/// so memory stays proportional to n whatever the tags are.
class NodeTagMap {
 public:
  /// tags[i] is the tag of node i. Returns the first duplicated tag, if any (map then unusable).
  [[nodiscard]] std::optional<std::uint64_t> build(const std::vector<std::uint64_t>& tags);
  /// Index of `tag`, or invalid_index if no node has it.
  [[nodiscard]] index_t find(std::uint64_t tag) const;
  [[nodiscard]] std::size_t size() const { return size_; }

 private:
  std::size_t size_ = 0;
  std::vector<index_t> dense_;                              // tag -> index (invalid_index: none)
  std::vector<std::pair<std::uint64_t, index_t>> sorted_;  // used when dense_ is empty
};

}  // namespace nhmd::io::msh
