// Random hybrid meshes of all seven cell types for the NHMD properties: random cells over a
// shared node pool, many built on an existing face (shared and duplicated faces, non-manifold
// edges and faces), isolated nodes, and optionally cells that repeat a node (degenerate).
// Topology only: coordinates are random and cells are not meant to be geometrically valid.
#pragma once
#include <array>
#include <cstdint>
#include <span>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::gen {

struct RandomHybridSpec {
  std::size_t nodes = 24;      // size of the node pool (>= 1)
  std::size_t isolated = 2;    // how many pool nodes no cell may use (< nodes)
  std::size_t cells = 16;
  double on_face = 0.6;        // probability that a cell is built on a face of an earlier cell
  double duplicate = 0.1;      // probability that a cell repeats an earlier cell's node set
  bool degenerate = false;     // allow a cell to use the same node twice
  std::array<bool, 7> types{true, true, true, true, true, true, true};  // paper order
};

/// A deterministic mesh for (seed, spec): the same arguments give the same arrays.
/// Throws std::invalid_argument if no type is allowed or the pool is empty.
[[nodiscard]] MeshArrays random_hybrid(std::uint64_t seed, const RandomHybridSpec& spec);

/// The sub-mesh made of the given cells of m (in that order), all nodes kept.
[[nodiscard]] MeshArrays keep_cells(const MeshArrays& m, std::span<const std::size_t> cells);

/// m without the nodes that no cell uses; the others keep their relative order.
[[nodiscard]] MeshArrays drop_unused_nodes(const MeshArrays& m);

/// m with its cells in a random order (seeded) and, if renumber, its nodes renumbered randomly.
[[nodiscard]] MeshArrays shuffle_mesh(const MeshArrays& m, std::uint64_t seed, bool renumber);

}  // namespace nhmd::gen
