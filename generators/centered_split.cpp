#include "generators/centered_split.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace nhmd::gen {
namespace {

using Key = std::array<index_t, 4>;

Key sorted_face(std::span<const index_t> cell, const LocalFace& f) {
  Key k{cell[f.nodes[0]], cell[f.nodes[1]], cell[f.nodes[2]], cell[f.nodes[3]]};
  std::sort(k.begin(), k.end());
  return k;
}

}  // namespace

MeshArrays split_hexes(const MeshArrays& hexes, std::span<const CellKind> kinds,
                       const std::function<bool(const std::array<index_t, 4>&)>& free_face_is_quad) {
  if (kinds.size() != hexes.num_cells()) throw std::invalid_argument("split_hexes: one kind per cell needed");
  const CellDescriptor& hd = descriptor(CellType::hexahedron);
  // Face -> (cell, local face), for up to two cells.
  std::map<Key, std::array<std::pair<std::size_t, int>, 2>> faces;
  for (std::size_t c = 0; c < hexes.num_cells(); ++c) {
    if (hexes.cell_types[c] != CellType::hexahedron) throw std::invalid_argument("split_hexes: hexahedra only");
    for (int f = 0; f < 6; ++f) {
      auto [it, fresh] = faces.try_emplace(sorted_face(hexes.cell(c), hd.faces[f]));
      if (fresh) it->second = {{{c, f}, {SIZE_MAX, -1}}};
      else if (it->second[1].first == SIZE_MAX) it->second[1] = {c, f};
      else throw std::invalid_argument("split_hexes: a face shared by more than two hexes");
    }
  }
  auto neighbour = [&](std::size_t c, int f) -> std::pair<std::size_t, int> {
    const auto& e = faces.at(sorted_face(hexes.cell(c), hd.faces[f]));
    return e[0].first == c ? e[1] : e[0];
  };
  auto is_triangle_face_of_prisms = [](int f) { return f == 0 || f == 1; };

  MeshArrays out;
  out.points = hexes.points;
  for (std::size_t c = 0; c < hexes.num_cells(); ++c) {
    const auto h = hexes.cell(c);
    switch (kinds[c]) {
      case CellKind::hexahedron:
        out.add_cell(CellType::hexahedron, h);
        break;
      case CellKind::prism_pair:
        for (int f : {0, 1}) {
          const auto [n, nf] = neighbour(c, f);
          if (n != SIZE_MAX && (kinds[n] != CellKind::prism_pair || !is_triangle_face_of_prisms(nf)))
            throw std::invalid_argument("split_hexes: a prism_pair's triangle face meets another kind of cell");
        }
        out.add_cell(CellType::prism, {h[0], h[1], h[2], h[4], h[5], h[6]});
        out.add_cell(CellType::prism, {h[0], h[2], h[3], h[4], h[6], h[7]});
        break;
      case CellKind::centered: {
        std::array<double, 3> centre{0, 0, 0};
        for (index_t v : h)
          for (int a = 0; a < 3; ++a) centre[a] += hexes.points[v][a];
        for (double& x : centre) x /= 8;
        const auto apex = static_cast<index_t>(out.points.size());
        out.points.push_back(centre);
        for (int f = 0; f < 6; ++f) {
          const LocalFace& lf = hd.faces[f];
          // The outward face (a,b,c,d) is the pyramid's base seen from outside: base (a,d,c,b).
          const std::array<index_t, 4> p{h[lf.nodes[0]], h[lf.nodes[3]], h[lf.nodes[2]], h[lf.nodes[1]]};
          const auto [n, nf] = neighbour(c, f);
          bool quad;
          if (n == SIZE_MAX || kinds[n] == CellKind::centered) quad = free_face_is_quad(sorted_face(h, lf));
          else if (kinds[n] == CellKind::hexahedron) quad = true;
          else if (!is_triangle_face_of_prisms(nf)) quad = true;
          else throw std::invalid_argument("split_hexes: a centered cell meets a prism_pair's triangle face");
          if (quad) {
            out.add_cell(CellType::pyramid, {p[0], p[1], p[2], p[3], apex});
            continue;
          }
          const auto lowest = std::min_element(p.begin(), p.end()) - p.begin();
          if (lowest % 2 == 0) {
            out.add_cell(CellType::tetrahedron, {p[0], p[1], p[2], apex});
            out.add_cell(CellType::tetrahedron, {p[0], p[2], p[3], apex});
          } else {
            out.add_cell(CellType::tetrahedron, {p[0], p[1], p[3], apex});
            out.add_cell(CellType::tetrahedron, {p[1], p[2], p[3], apex});
          }
        }
        break;
      }
    }
  }
  return out;
}

}  // namespace nhmd::gen
