#include "hex_case.hpp"

#include <random>
#include <utility>

#include "generators/box.hpp"

namespace nhmd::bench {

HexCase make_hex_case(int n, bool shuffled) {
  HexCase c;
  c.n = n;
  c.shuffled = shuffled;
  c.mesh = gen::hex_box({.lo = {0, 0, 0}, .hi = {1, 1, 1}, .cells = {n, n, n}});
  const std::size_t n_nodes = c.mesh.num_points();
  if (shuffled) {
    // Fisher-Yates with an explicit engine and modulo draw: the same permutation everywhere.
    std::vector<index_t> perm(n_nodes);
    for (std::size_t i = 0; i < n_nodes; ++i) perm[i] = static_cast<index_t>(i);
    std::mt19937_64 rng(kShuffleSeed);
    for (std::size_t i = n_nodes - 1; i > 0; --i) std::swap(perm[i], perm[rng() % (i + 1)]);
    std::vector<std::array<double, 3>> points(n_nodes);
    for (std::size_t i = 0; i < n_nodes; ++i) points[perm[i]] = c.mesh.points[i];
    c.mesh.points = std::move(points);
    for (index_t& v : c.mesh.connectivity) v = perm[v];
  }
  std::mt19937_64 rng(kQuerySeed);
  const auto& hex = descriptor(CellType::hexahedron);
  c.node_queries.resize(kQueries);
  c.edge_queries.resize(kQueries);
  for (auto& q : c.node_queries) q = static_cast<index_t>(rng() % n_nodes);
  for (auto& q : c.edge_queries) {
    const auto cell = c.mesh.cell(rng() % c.mesh.num_cells());
    const auto& e = hex.edges[rng() % hex.num_edges];
    q = {cell[e[0]], cell[e[1]]};
  }
  return c;
}

}  // namespace nhmd::bench
