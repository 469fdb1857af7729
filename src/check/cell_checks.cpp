#include "check/cell_checks.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "check/corner_tets.hpp"
#include "geometry/cell_star.hpp"
#include "geometry/cell_validity.hpp"
#include "geometry/intersect.hpp"

namespace nhmd::check {

namespace {

// A cell is, by the overlap oracle's rule (reference/overlap.hpp), the cone of its faces from
// the centroid of its nodes (geometry/cell_star.hpp). Every cone tet must be positive or flat:
// an inverted one is a face seen from behind, and that cone pokes out of the cell.
void check_star_shaped(CellType t, std::span<const index_t> nodes, std::span<const geo::Vec3> p, index_t id,
                       InputCheck& out) {
  const int f = geo::face_seen_from_behind(t, nodes, p, /*strict=*/false);
  if (f < 0) return;
  out.add({ProblemKind::cell_not_star_shaped, {id},
           fmt::format("{}: its centroid sees local face {} from behind (an inverted cone tet): the cell "
                       "reaches beyond that face",
                       name(t), f)});
}

}  // namespace

void check_cells(const MeshArrays& m, InputCheck& out) {
  std::array<geo::Vec3, 8> p{};
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const CellType t = m.cell_types[c];
    const auto nodes = m.cell(c);
    const index_t id = static_cast<index_t>(c);
    bool repeated = false;
    for (std::size_t i = 0; i < nodes.size() && !repeated; ++i)
      for (std::size_t j = i + 1; j < nodes.size(); ++j) repeated = repeated || nodes[i] == nodes[j];
    if (repeated) {
      out.add({ProblemKind::repeated_node, {id}, fmt::format("{} lists a node id twice", name(t))});
      continue;
    }
    for (std::size_t i = 0; i < nodes.size(); ++i) p[i] = m.points[nodes[i]];
    const std::span<const geo::Vec3> pts(p.data(), nodes.size());
    switch (dimension(t)) {
      case 3: {
        const geo::CellValidity v = geo::whole_cell_validity(t, pts);
        if (v == geo::CellValidity::valid) {
          check_star_shaped(t, nodes, pts, id, out);
          break;
        }
        std::array<int, 8> s{};
        const int n = corner_signs(t, pts, s);
        std::string which;
        for (int k = 0; k < n; ++k)
          if (s[k] <= 0) which += fmt::format("{}{} ({})", which.empty() ? "" : ", ", corner_tets(t)[k][0], s[k] < 0 ? "inverted" : "flat");
        if (v == geo::CellValidity::undecided)
          out.add({ProblemKind::undecided_cell, {id},
                   fmt::format("{}: whole-cell validity is undecided (its Jacobian determinant comes within the "
                               "subdivision limit of 0 inside); treated as invalid",
                               name(t))});
        else if (!which.empty())
          out.add({ProblemKind::invalid_cell, {id},
                   fmt::format("{} is not valid: corner tet at local node {} not positive", name(t), which)});
        else
          out.add({ProblemKind::invalid_cell, {id},
                   fmt::format("{} is not valid: its corners are positive but its Jacobian determinant is negative "
                               "inside (it folds)",
                               name(t))});
        break;
      }
      case 2: {
        bool flat = false;
        const std::size_t k = nodes.size();
        int corner = -1;
        for (std::size_t i = 0; i < k && !flat; ++i)
          if (geo::collinear(p[(i + k - 1) % k], p[i], p[(i + 1) % k])) {
            flat = true;
            corner = static_cast<int>(i);
          }
        if (flat)
          out.add({ProblemKind::degenerate_cell, {id},
                   fmt::format("{} is degenerate: collinear corners at local node {}", name(t), corner)});
        break;
      }
      case 1:
        if (p[0] == p[1]) out.add({ProblemKind::degenerate_cell, {id}, "line has zero length"});
        break;
      default: break;
    }
  }
}

}  // namespace nhmd::check
