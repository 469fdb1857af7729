// The benchmark inputs: an n^3 hex grid (generators/box.hpp) with ordered or shuffled node
// numbering, and fixed-seed random node and edge queries that NHMD and VTK both answer.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::bench {

inline constexpr std::uint64_t kShuffleSeed = 0x6e686d64'0001ULL;  // node permutation
inline constexpr std::uint64_t kQuerySeed = 0x6e686d64'0002ULL;    // query nodes and edges
inline constexpr std::size_t kQueries = std::size_t(1) << 16;      // queries per batch

struct HexCase {
  int n = 0;              // hexes per axis
  bool shuffled = false;  // node ids permuted by a fixed-seed Fisher-Yates shuffle
  MeshArrays mesh;
  std::vector<index_t> node_queries;                // kQueries random node ids
  std::vector<std::array<index_t, 2>> edge_queries; // kQueries random (cell, local edge) node pairs
};

/// Builds the n^3 grid of unit-cube hexes; `shuffled` renumbers the nodes (cells keep their
/// order). Deterministic: the same (n, shuffled) gives the same arrays and queries.
[[nodiscard]] HexCase make_hex_case(int n, bool shuffled);

}  // namespace nhmd::bench
