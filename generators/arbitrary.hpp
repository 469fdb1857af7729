// RapidCheck generators for random hybrid meshes (generators/random_hybrid.hpp). A case is
// drawn from a seed RapidCheck controls (it prints the seed to replay a failure) and shrinks
// by removing chunks of cells, then the nodes no cell uses, toward a minimal mesh.
// Header-only: include it after <rapidcheck.h> (or <rapidcheck/gtest.h>) in test code.
#pragma once
#include <rapidcheck.h>

#include <algorithm>
#include <numeric>
#include <ostream>
#include <vector>

#include "generators/random_hybrid.hpp"
#include "mesh/mesh_arrays.hpp"

namespace nhmd {

/// RapidCheck prints counterexamples with this (found by argument-dependent lookup).
inline void showValue(const MeshArrays& m, std::ostream& os) {
  os << "MeshArrays{" << m.num_points() << " nodes, " << m.num_cells() << " cells:";
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    os << " " << name(m.cell_types[c]) << "(";
    const auto nodes = m.cell(c);
    for (std::size_t i = 0; i < nodes.size(); ++i) os << (i ? " " : "") << nodes[i];
    os << ")";
  }
  os << "}";
}

namespace gen {

/// Smaller meshes that still come from m: chunks of cells removed, then unused nodes dropped.
inline rc::Seq<MeshArrays> shrink_mesh(const MeshArrays& m) {
  std::vector<std::size_t> all(m.num_cells());
  std::iota(all.begin(), all.end(), std::size_t{0});
  auto fewer_cells = rc::seq::map(rc::shrink::removeChunks(all),
                                  [m](const std::vector<std::size_t>& keep) { return keep_cells(m, keep); });
  std::vector<bool> used(m.num_points(), false);
  for (index_t v : m.connectivity) used[v] = true;
  if (std::find(used.begin(), used.end(), false) == used.end()) return fewer_cells;
  return rc::seq::concat(std::move(fewer_cells), rc::seq::just(drop_unused_nodes(m)));
}

/// Random hybrid meshes; `base` fixes the types, probabilities and degeneracy, RapidCheck's
/// size scales the node pool and cell count (up to base.nodes and base.cells).
inline rc::Gen<MeshArrays> arbitrary_hybrid(RandomHybridSpec base = {}) {
  return rc::Gen<MeshArrays>([base](const rc::Random& random, int size) {
    rc::Random r = random;
    const std::uint64_t seed = r.next();
    RandomHybridSpec spec = base;
    const double scale = std::clamp(size / 100.0, 0.05, 1.0);
    spec.cells = std::max<std::size_t>(1, static_cast<std::size_t>(base.cells * scale));
    // Keep enough usable nodes for a hexahedron with distinct nodes.
    spec.nodes = std::max<std::size_t>(base.isolated + 8, static_cast<std::size_t>(base.nodes * scale));
    spec.cells = std::min<std::size_t>(spec.cells, std::max<std::size_t>(1, r.next() % (spec.cells + 1)));
    return rc::shrinkable::shrinkRecur(random_hybrid(seed, spec), &shrink_mesh);
  });
}

}  // namespace gen
}  // namespace nhmd
