// Validity oracle (see validity.hpp). The only CGAL used here is the filtered exact
// orientation/collinearity predicates of Epick.
#include "reference/validity.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <limits>
#include <string>
#include <tuple>

#include "reference/cell_tables.hpp"
#include "reference/heartbeat.hpp"
#include "reference/whole_cell.hpp"

namespace nhmd::ref {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;

P3 pt(const std::array<double, 3>& p) { return {p[0], p[1], p[2]}; }

/// det of the three unit edge vectors at a corner (1 for an orthonormal corner, <= 0 if bad).
double scaled_corner(const std::array<double, 3>& c, const std::array<double, 3>& a,
                     const std::array<double, 3>& b, const std::array<double, 3>& d) {
  std::array<std::array<double, 3>, 3> e;
  const std::array<double, 3>* q[3] = {&a, &b, &d};
  for (int i = 0; i < 3; ++i) {
    double n = 0;
    for (int k = 0; k < 3; ++k) {
      e[i][k] = (*q[i])[k] - c[k];
      n += e[i][k] * e[i][k];
    }
    n = std::sqrt(n);
    if (n == 0) return 0;
    for (int k = 0; k < 3; ++k) e[i][k] /= n;
  }
  return e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) - e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
         e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
}
/// An offender that is one whole cell: its id, all its nodes and their points.
template <class Nodes>
Offender cell_offender(std::string kind, std::size_t c, const Nodes& nodes, const MeshArrays& m, std::string detail) {
  Offender o;
  o.kind = std::move(kind);
  o.cells = {static_cast<index_t>(c)};
  for (index_t n : nodes) {
    o.nodes.push_back(n);
    o.points.push_back(m.points[n]);
  }
  o.detail = std::move(detail);
  return o;
}

/// "tetra 502: inverted (all 4 corner tets negative)", "hexahedron 7: corner tets at local
/// nodes 0, 3 inverted, at 5 flat".
std::string corner_detail(const std::string& cell, std::size_t corners, const std::vector<int>& negative,
                          const std::vector<int>& flat) {
  if (negative.size() == corners) return fmt::format("{}: inverted (all {} corner tets negative)", cell, corners);
  if (flat.size() == corners) return fmt::format("{}: flat (all {} corner tets of zero volume)", cell, corners);
  auto list = [](const std::vector<int>& k) {
    return fmt::format("{} {}", k.size() == 1 ? "node" : "nodes", fmt::join(k, ", "));
  };
  std::string s = fmt::format("{}: corner {} at local ", cell, negative.size() + flat.size() == 1 ? "tet" : "tets");
  if (!negative.empty()) s += list(negative) + " inverted";
  if (!negative.empty() && !flat.empty()) s += ", at ";
  if (!flat.empty()) s += list(flat) + " flat";
  return s;
}

/// The cell's nodes mirrored: the order of the same cell with the opposite orientation
/// (internal order = Gmsh's). For the prism it is also VTK's wedge order ({0,2,1,3,5,4}).
std::vector<int> mirror_order(CellType t) {
  switch (t) {
    case CellType::tetrahedron: return {0, 2, 1, 3};
    case CellType::pyramid: return {0, 3, 2, 1, 4};
    case CellType::prism: return {0, 2, 1, 3, 5, 4};
    case CellType::hexahedron: return {0, 3, 2, 1, 4, 7, 6, 5};
    default: return {};
  }
}

/// Whether the cell would be valid (by `rule`, exactly) with its nodes mirrored.
bool valid_mirrored(CellType t, const std::vector<std::array<double, 3>>& pts, ValidityRule rule) {
  const std::vector<int> order = mirror_order(t);
  if (order.empty()) return false;
  std::vector<std::array<double, 3>> q;
  for (int k : order) q.push_back(pts[static_cast<std::size_t>(k)]);
  for (const CornerTet& ct : ref_cell(t).corners)
    if (cgal_orientation(q[ct[0]], q[ct[1]], q[ct[2]], q[ct[3]]) <= 0) return false;
  if (rule == ValidityRule::corners || t == CellType::tetrahedron) return true;
  return whole_cell_validity_and_ratio(t, q, -std::numeric_limits<double>::infinity()).first == WholeCell::valid;
}

/// What a cell valid in the mirrored order says about the file: for a prism, the VTK/Gmsh
/// convention (README "Node order"); for the other types, a left-handed node order.
std::string mirror_hint(CellType t, const std::string& format) {
  const bool vtk = format == "VTK" || format == "VTU";
  if (t == CellType::prism && vtk)
    return "valid if read in Gmsh's prism order (nodes 1-2 and 4-5 swapped): the file lists its wedges in Gmsh's "
           "order, VTK_WEDGE's is {0,2,1,3,5,4} of Gmsh's (README \"Node order\")";
  if (t == CellType::prism && format == "Gmsh MSH")
    return "valid if read in VTK's wedge order (nodes 1-2 and 4-5 swapped): the file lists its prisms in VTK's "
           "order, Gmsh's is {0,2,1,3,5,4} of VTK_WEDGE's (README \"Node order\")";
  if (t == CellType::prism)
    return "valid with nodes 1-2 and 4-5 swapped: VTK's wedge order where Gmsh's prism order is wanted, or the "
           "other way round (README \"Node order\")";
  const std::vector<int> order = mirror_order(t);
  return fmt::format("valid in the mirrored node order ({{{}}}): the cell is listed with the opposite orientation "
                     "(left-handed); Gmsh, VTK and nhmd list a {} with positive volume (README \"Node order\")",
                     fmt::join(order, ","), name(t));
}
}  // namespace

int cgal_orientation(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c,
                     const std::array<double, 3>& d) {
  return static_cast<int>(CGAL::orientation(pt(a), pt(b), pt(c), pt(d)));
}

Verdict check_validity(const MeshArrays& m, ValidityRule rule, std::size_t max_offenders) {
  Verdict v;
  v.max_offenders = max_offenders;
  v.oracle = "validity";
  std::array<double, 7> min_q, min_ratio;
  min_q.fill(std::numeric_limits<double>::infinity());
  min_ratio.fill(std::numeric_limits<double>::infinity());
  std::size_t undecided = 0;
  std::vector<std::array<double, 3>> pts;
  std::array<std::size_t, 7> n_type{};
  std::array<std::size_t, 7> invalid_cells{}, mirrored_valid{};
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    heartbeat("cells", c, m.num_cells());
    const CellType t = m.cell_types[c];
    const RefCell rc = ref_cell(t);
    const auto nodes = m.cell(c);
    const auto P = [&](int local) -> const std::array<double, 3>& { return m.points[nodes[local]]; };
    ++n_type[static_cast<int>(t)];
    if (rc.dim == 3) {
      double q = std::numeric_limits<double>::infinity();
      std::vector<int> negative, flat;  // local nodes of the corner tets that are not positive
      for (const CornerTet& ct : rc.corners) {
        const int s = cgal_orientation(P(ct[0]), P(ct[1]), P(ct[2]), P(ct[3]));
        if (s < 0) negative.push_back(ct[0]);
        if (s == 0) flat.push_back(ct[0]);
        q = std::min(q, rc.jacobian_scale * scaled_corner(P(ct[0]), P(ct[1]), P(ct[2]), P(ct[3])));
      }
      const bool corners_positive = negative.empty() && flat.empty();
      if (!corners_positive) {  // one violation of the cell, whatever the number of bad corners
        std::vector<index_t> bad;
        for (int k : negative) bad.push_back(nodes[k]);
        for (int k : flat) bad.push_back(nodes[k]);
        Offender o = cell_offender(negative.empty() ? "degenerate_corner" : "negative_corner", c, bad, m,
                                   corner_detail(m.typed_cell_name(c), rc.corners.size(), negative, flat));
        pts.assign(nodes.size(), {});
        for (std::size_t k = 0; k < nodes.size(); ++k) pts[k] = m.points[nodes[k]];
        if (valid_mirrored(t, pts, rule)) {
          o.hint = mirror_hint(t, m.file_ids.format);
          ++mirrored_valid[static_cast<int>(t)];
        }
        ++invalid_cells[static_cast<int>(t)];
        v.add(std::move(o));
      }
      min_q[static_cast<int>(t)] = std::min(min_q[static_cast<int>(t)], q);
      if (rule == ValidityRule::whole_cell) {
        double ratio = corners_positive ? 1.0 : -1.0;
        if (t != CellType::tetrahedron) {
          pts.clear();
          for (index_t n : nodes) pts.push_back(m.points[n]);
          // Corners already decided a cell with a corner J <= 0; the rest is the inside. Only
          // the minimum ratio per type is reported: a cell's bound is refined only if it may be
          // that minimum (or the cell is named as an offender).
          WholeCell w = WholeCell::invalid;
          if (corners_positive) {
            std::tie(w, ratio) = whole_cell_validity_and_ratio(t, pts, min_ratio[static_cast<int>(t)]);
          } else {
            ratio = jacobian_ratio(t, pts);
          }
          if (corners_positive && w == WholeCell::invalid) {
            v.add(cell_offender("negative_jacobian", c, nodes, m,
                                fmt::format("{}: corners positive, but the Jacobian is negative inside "
                                            "(min/max {:.4g})",
                                            m.typed_cell_name(c), ratio)));
          } else if (w == WholeCell::undecided) {
            if (undecided++ < 5)
              v.notes.push_back(fmt::format("warning: {}: whole-cell validity undecided at depth {} (the "
                                            "Jacobian comes within rounding of 0 inside; min/max {:.3g})",
                                            m.typed_cell_name(c), whole_cell_max_depth, ratio));
          }
        }
        min_ratio[static_cast<int>(t)] = std::min(min_ratio[static_cast<int>(t)], ratio);
      }
    } else {
      // Lower-dimensional cells have no orientation in 3D; they are invalid only if degenerate.
      bool degenerate = false;
      if (t == CellType::line) {
        degenerate = P(0) == P(1);
      } else {
        const int k = rc.nodes;
        for (int i = 0; i < k && !degenerate; ++i)
          degenerate = CGAL::collinear(pt(P((i + k - 1) % k)), pt(P(i)), pt(P((i + 1) % k)));
      }
      if (degenerate) {
        v.add(cell_offender("degenerate_cell", c, nodes, m,
                            fmt::format("{} has collinear or coincident corners", m.typed_cell_name(c))));
      }
    }
  }
  for (CellType t : all_cell_types)
    if (mirrored_valid[static_cast<int>(t)] > 0)
      v.notes.push_back(fmt::format("hint: {} of the {} invalid {} cells are valid in the mirrored node order: {}",
                                    mirrored_valid[static_cast<int>(t)], invalid_cells[static_cast<int>(t)], name(t),
                                    mirror_hint(t, m.file_ids.format)));
  for (CellType t : all_cell_types)
    if (dimension(t) == 3 && n_type[static_cast<int>(t)] > 0)
      v.measures[fmt::format("min_scaled_jacobian.{}", name(t))] = min_q[static_cast<int>(t)];
  if (rule == ValidityRule::whole_cell) {
    for (CellType t : all_cell_types)
      if (dimension(t) == 3 && n_type[static_cast<int>(t)] > 0)
        v.measures[fmt::format("min_jacobian_ratio.{}", name(t))] = min_ratio[static_cast<int>(t)];
    if (undecided > 0) v.tallies["undecided_cells"] = undecided;
  } else {
    v.notes.push_back("rule: corners (Verdict's): the inside of hexes, prisms and pyramids is not checked");
  }
  return v;
}

}  // namespace nhmd::ref
