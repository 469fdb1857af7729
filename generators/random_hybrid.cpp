#include "generators/random_hybrid.hpp"

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

namespace nhmd::gen {

namespace {

// Own maps from mt19937_64 draws (std::*_distribution differ between standard libraries).
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : engine_(seed) {}
  std::size_t below(std::size_t n) {  // uniform in [0, n), n >= 1, no modulo bias
    const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
    std::uint64_t x;
    do x = engine_();
    while (x >= limit);
    return static_cast<std::size_t>(x % n);
  }
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  bool chance(double p) { return unit() < p; }

 private:
  std::mt19937_64 engine_;
};

// The node lists of the facets a new cell may be glued to: local faces of a 3D cell, the
// cell itself for a 2D cell, the segment of a line. Each list is a cycle (or a segment).
std::vector<std::vector<index_t>> facets_of(CellType t, std::span<const index_t> nodes) {
  const auto& d = descriptor(t);
  std::vector<std::vector<index_t>> out;
  if (d.dimension == 1) {
    out.push_back({nodes[0], nodes[1]});
    return out;
  }
  for (int f = 0; f < d.num_faces; ++f) {
    std::vector<index_t> v;
    for (int i = 0; i < d.faces[f].size; ++i) v.push_back(nodes[d.faces[f].nodes[i]]);
    out.push_back(std::move(v));
  }
  return out;
}

// Local slot lists of type t that can receive a facet of k nodes: faces of that size, or
// edges for k == 2.
std::vector<std::vector<int>> slots_of(CellType t, std::size_t k) {
  const auto& d = descriptor(t);
  std::vector<std::vector<int>> out;
  if (k == 2) {
    for (int e = 0; e < d.num_edges; ++e) out.push_back({d.edges[e][0], d.edges[e][1]});
    return out;
  }
  for (int f = 0; f < d.num_faces; ++f)
    if (d.faces[f].size == k) out.emplace_back(d.faces[f].nodes.begin(), d.faces[f].nodes.begin() + k);
  return out;
}

}  // namespace

MeshArrays random_hybrid(std::uint64_t seed, const RandomHybridSpec& spec) {
  std::vector<CellType> allowed;
  for (CellType t : all_cell_types)
    if (spec.types[static_cast<int>(t)]) allowed.push_back(t);
  if (allowed.empty()) throw std::invalid_argument("random_hybrid: no cell type allowed");
  if (spec.nodes == 0 || spec.isolated >= spec.nodes)
    throw std::invalid_argument("random_hybrid: need nodes >= 1 and isolated < nodes");
  Draw draw(seed);
  MeshArrays m;
  m.points.resize(spec.nodes);
  for (auto& p : m.points) p = {draw.unit(), draw.unit(), draw.unit()};
  // The usable nodes: a random subset, so the isolated ones are spread over the numbering.
  std::vector<index_t> pool(spec.nodes);
  std::iota(pool.begin(), pool.end(), index_t{0});
  for (std::size_t i = pool.size(); i > 1; --i) std::swap(pool[i - 1], pool[draw.below(i)]);
  pool.resize(spec.nodes - spec.isolated);

  std::vector<index_t> cell;
  for (std::size_t c = 0; c < spec.cells; ++c) {
    const CellType t = allowed[draw.below(allowed.size())];
    const int n = num_nodes(t);
    cell.assign(n, invalid_index);
    const std::size_t have = m.num_cells();
    if (have > 0 && draw.chance(spec.duplicate)) {
      // The node set of an earlier cell of this type, rotated/reversed if it is a polygon.
      std::vector<std::size_t> same;
      for (std::size_t i = 0; i < have; ++i)
        if (m.cell_types[i] == t) same.push_back(i);
      if (!same.empty()) {
        const auto src = m.cell(same[draw.below(same.size())]);
        const bool polygon = dimension(t) == 2;
        const std::size_t r = polygon ? draw.below(n) : 0;
        const bool rev = polygon && draw.chance(0.5);
        for (int i = 0; i < n; ++i) cell[i] = src[rev ? (r + n - i) % n : (r + i) % n];
        m.add_cell(t, cell);
        continue;
      }
    }
    if (have > 0 && draw.chance(spec.on_face)) {
      const std::size_t other = draw.below(have);
      auto facets = facets_of(m.cell_types[other], m.cell(other));
      std::vector<index_t> src = facets[draw.below(facets.size())];
      auto slots = slots_of(t, src.size());
      if (slots.empty()) {  // no face of this size: glue along one side of the facet instead
        const std::size_t i = draw.below(src.size());
        src = {src[i], src[(i + 1) % src.size()]};
        slots = slots_of(t, 2);
      }
      const auto& dst = slots[draw.below(slots.size())];
      const std::size_t k = src.size(), r = draw.below(k);
      const bool rev = draw.chance(0.5);
      for (std::size_t i = 0; i < k; ++i) cell[dst[i]] = src[rev ? (r + k - i) % k : (r + i) % k];
    }
    for (int i = 0; i < n; ++i) {
      if (cell[i] != invalid_index) continue;
      if (spec.degenerate && i > 0 && draw.chance(0.25)) {
        const index_t earlier = cell[draw.below(static_cast<std::size_t>(i))];
        cell[i] = earlier != invalid_index ? earlier : pool[draw.below(pool.size())];
        continue;
      }
      // A pool node not yet in the cell (if the pool is too small, repeats are unavoidable).
      index_t v = pool[draw.below(pool.size())];
      for (std::size_t tries = 0; tries < 4 * pool.size() &&
                                  std::find(cell.begin(), cell.end(), v) != cell.end(); ++tries)
        v = pool[draw.below(pool.size())];
      cell[i] = v;
    }
    m.add_cell(t, cell);
  }
  return m;
}

MeshArrays keep_cells(const MeshArrays& m, std::span<const std::size_t> cells) {
  MeshArrays out;
  out.points = m.points;
  for (std::size_t c : cells) out.add_cell(m.cell_types[c], m.cell(c));
  for (const auto& [key, values] : m.cell_data) {
    auto& v = out.cell_data[key];
    for (std::size_t c : cells) v.push_back(values[c]);
  }
  return out;
}

MeshArrays drop_unused_nodes(const MeshArrays& m) {
  std::vector<index_t> map(m.num_points(), invalid_index);
  for (index_t v : m.connectivity) map[v] = 0;
  MeshArrays out;
  for (std::size_t i = 0; i < map.size(); ++i)
    if (map[i] == 0) {
      map[i] = static_cast<index_t>(out.points.size());
      out.points.push_back(m.points[i]);
    }
  out.cell_types = m.cell_types;
  out.offsets = m.offsets;
  out.connectivity.reserve(m.connectivity.size());
  for (index_t v : m.connectivity) out.connectivity.push_back(map[v]);
  out.cell_data = m.cell_data;
  return out;
}

MeshArrays shuffle_mesh(const MeshArrays& m, std::uint64_t seed, bool renumber) {
  Draw draw(seed);
  std::vector<std::size_t> order(m.num_cells());
  std::iota(order.begin(), order.end(), std::size_t{0});
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[draw.below(i)]);
  MeshArrays out = keep_cells(m, order);
  if (!renumber) return out;
  std::vector<index_t> perm(m.num_points());  // old node i becomes perm[i]
  std::iota(perm.begin(), perm.end(), index_t{0});
  for (std::size_t i = perm.size(); i > 1; --i) std::swap(perm[i - 1], perm[draw.below(i)]);
  for (std::size_t i = 0; i < m.num_points(); ++i) out.points[perm[i]] = m.points[i];
  for (index_t& v : out.connectivity) v = perm[v];
  return out;
}

}  // namespace nhmd::gen
