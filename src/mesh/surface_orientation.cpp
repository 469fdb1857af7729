// The orientation rule (see surface_orientation.hpp): edges sorted by their nodes, then counted.
#include "mesh/surface_orientation.hpp"

#include <algorithm>
#include <tuple>

#include "mesh/cell_type.hpp"

namespace nhmd {

Polygons polygons_of_2d_cells(const MeshArrays& mesh, std::vector<index_t>* cell_of) {
  Polygons p;
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    if (dimension(mesh.cell_types[c]) != 2) continue;
    p.add(mesh.cell(c));
    if (cell_of) cell_of->push_back(static_cast<index_t>(c));
  }
  return p;
}

SurfaceEdges judge_surface_edges(const Polygons& polys) {
  // (low node, high node, polygon, 1 if used low -> high)
  std::vector<std::tuple<index_t, index_t, index_t, std::uint8_t>> uses;
  uses.reserve(polys.nodes.size());
  for (std::size_t i = 0; i < polys.size(); ++i) {
    const auto n = polys[i];
    for (std::size_t k = 0; k < n.size(); ++k) {
      const index_t u = n[k], v = n[(k + 1) % n.size()];
      if (u == v) continue;
      uses.emplace_back(std::min(u, v), std::max(u, v), static_cast<index_t>(i), static_cast<std::uint8_t>(u < v));
    }
  }
  std::sort(uses.begin(), uses.end());
  SurfaceEdges out;
  for (std::size_t i = 0; i < uses.size();) {
    SurfaceEdge e{std::get<0>(uses[i]), std::get<1>(uses[i]), 0, 0, std::get<2>(uses[i]), invalid_index};
    std::size_t j = i;
    for (; j < uses.size() && std::get<0>(uses[j]) == e.a && std::get<1>(uses[j]) == e.b; ++j) {
      ++e.uses;
      e.forward += std::get<3>(uses[j]);
      if (j == i + 1) e.second = std::get<2>(uses[j]);
    }
    if (e.uses % 2 != 0) out.open.push_back(e);
    if (e.uses == 2) {
      ++out.manifold;
      if (e.forward != 1) out.inconsistent.push_back(e);
    } else if (e.uses > 2) {
      ++out.non_manifold;
    }
    i = j;
  }
  return out;
}

}  // namespace nhmd
