// Lookup tables derived at compile time from the descriptor tables of cell_type.hpp (they add
// no node order of their own): from the local positions at which a query's nodes sit in a
// cell to the local edge or face they span, and from a local position to the edges, faces and
// neighbouring positions through it. The NHMD queries know those positions without reading
// the cell's row: a CJ entry minus the cell's first CI entry is the node's local position.
// tests/mesh/cell_lookup_test.cpp checks every table against the descriptors.
#pragma once
#include <array>
#include <cstdint>

#include "mesh/cell_type.hpp"

namespace nhmd::lookup {

inline constexpr std::uint8_t none = 0xFF;

struct TypeLookup {
  /// edge_of_pair[i][j]: the local edge joining local nodes i and j (either order), or none.
  std::array<std::array<std::uint8_t, 8>, 8> edge_of_pair{};
  /// face_of_mask[m]: the local face whose local nodes are exactly the set bits of m, or none.
  std::array<std::uint8_t, 256> face_of_mask{};
  /// Bits of the local edges / local faces that contain local node i.
  std::array<std::uint16_t, 8> edges_at{};
  std::array<std::uint8_t, 8> faces_at{};
  /// Bits of the local nodes joined to local node i by an edge.
  std::array<std::uint8_t, 8> neighbours{};
  /// Bits of each local face's local nodes.
  std::array<std::uint8_t, 6> face_mask{};
};

constexpr TypeLookup make_lookup(const CellDescriptor& d) {
  TypeLookup t{};
  for (auto& row : t.edge_of_pair)
    for (auto& x : row) x = none;
  for (auto& x : t.face_of_mask) x = none;
  for (int e = 0; e < d.num_edges; ++e) {
    const int i = d.edges[e][0], j = d.edges[e][1];
    t.edge_of_pair[i][j] = t.edge_of_pair[j][i] = static_cast<std::uint8_t>(e);
    t.edges_at[i] = static_cast<std::uint16_t>(t.edges_at[i] | (1u << e));
    t.edges_at[j] = static_cast<std::uint16_t>(t.edges_at[j] | (1u << e));
    t.neighbours[i] = static_cast<std::uint8_t>(t.neighbours[i] | (1u << j));
    t.neighbours[j] = static_cast<std::uint8_t>(t.neighbours[j] | (1u << i));
  }
  if (d.dimension >= 2) {
    for (int f = 0; f < d.num_faces; ++f) {
      unsigned m = 0;
      for (int k = 0; k < d.faces[f].size; ++k) m |= 1u << d.faces[f].nodes[k];
      t.face_mask[f] = static_cast<std::uint8_t>(m);
      t.face_of_mask[m] = static_cast<std::uint8_t>(f);
      for (int k = 0; k < d.faces[f].size; ++k)
        t.faces_at[d.faces[f].nodes[k]] = static_cast<std::uint8_t>(t.faces_at[d.faces[f].nodes[k]] | (1u << f));
    }
  }
  return t;
}

inline constexpr std::array<TypeLookup, 7> kLookup = {
    make_lookup(descriptor(CellType::hexahedron)),    make_lookup(descriptor(CellType::prism)),
    make_lookup(descriptor(CellType::pyramid)),       make_lookup(descriptor(CellType::tetrahedron)),
    make_lookup(descriptor(CellType::quadrilateral)), make_lookup(descriptor(CellType::triangle)),
    make_lookup(descriptor(CellType::line))};

[[nodiscard]] constexpr const TypeLookup& of(CellType t) { return kLookup[static_cast<int>(t)]; }
[[nodiscard]] constexpr const TypeLookup& of(int t) { return kLookup[t]; }

}  // namespace nhmd::lookup
