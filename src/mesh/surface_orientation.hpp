// The one orientation rule of nhmd (README "Orientation"), for `nhmd inside`, the input check
// of `nhmd insert` and `nhmd orient`: two 2D cells sharing a manifold edge (an edge exactly two
// 2D cells use) must traverse it in opposite directions. An edge of three or more cells (a
// non-manifold edge) is exempt; an edge used an odd number of times is open.
//
// `nhmd check` judges the same rule with its own code (reference/conformity.cpp and
// reference/insertion.cpp), which shares nothing with this file; tests/mesh/
// surface_orientation_test.cpp compares the two on random flips.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "mesh/index.hpp"
#include "mesh/mesh_arrays.hpp"

namespace nhmd {

/// One undirected edge of a set of polygons: its nodes (a < b), how many polygons use it
/// (polygons with a repeated node skip that edge), how many of those go a -> b, and the first
/// two polygons that use it.
struct SurfaceEdge {
  index_t a = 0, b = 0;
  std::uint32_t uses = 0;
  std::uint32_t forward = 0;
  index_t first = invalid_index, second = invalid_index;
};

struct SurfaceEdges {
  std::vector<SurfaceEdge> open;          // used an odd number of times, ascending (a, b)
  std::vector<SurfaceEdge> inconsistent;  // used by exactly two polygons in the same direction
  std::size_t manifold = 0;               // edges of exactly two uses (consistent or not)
  std::size_t non_manifold = 0;           // edges of three or more uses: exempt from the rule
  [[nodiscard]] bool closed() const { return open.empty(); }
  [[nodiscard]] bool consistent() const { return inconsistent.empty(); }
};

/// Polygons as flat node lists: polygon i is nodes[start[i] .. start[i + 1]), its edges are
/// its consecutive nodes, cyclically (the edges of cell_type.hpp's triangle and quad).
struct Polygons {
  std::vector<index_t> nodes;
  std::vector<std::size_t> start{0};
  void add(std::span<const index_t> poly) {
    nodes.insert(nodes.end(), poly.begin(), poly.end());
    start.push_back(nodes.size());
  }
  [[nodiscard]] std::size_t size() const { return start.size() - 1; }
  [[nodiscard]] std::span<const index_t> operator[](std::size_t i) const {
    return {nodes.data() + start[i], start[i + 1] - start[i]};
  }
};

/// The 2D cells of `mesh`, in cell order; `cell_of[i]` is the cell of polygon i.
[[nodiscard]] Polygons polygons_of_2d_cells(const MeshArrays& mesh, std::vector<index_t>* cell_of = nullptr);

/// Every edge of `polys` judged by the rule above (exact: node ids only).
[[nodiscard]] SurfaceEdges judge_surface_edges(const Polygons& polys);

}  // namespace nhmd
