// Property: on random hexes, prisms and pyramids near their reference shapes, the three
// whole-cell opinions agree: src's fast check (src/geometry/cell_validity, exact), the
// reference oracle (reference/whole_cell, CGAL exact) and Gmsh's AnalyseMeshQuality
// (reference/gmsh, floating point). src and the reference must agree on every cell both
// decide; Gmsh must agree with them where its minJ/maxJ is clear of 0 by more than its
// resolution (kGmshResolution); closer cells are printed, not asserted. The figures (cells
// compared per type, agreements, close cells, corners vs whole-cell) are printed at exit.
#ifdef NHMD_HAVE_GMSH_API
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include "../geometry/validity_cells.hpp"
#include "geometry/cell_validity.hpp"
#include "reference/gmsh/validity_gmsh.hpp"
#include "reference/whole_cell.hpp"

namespace nhmd::test {
namespace {

// Gmsh refines its bounds to a tolerance of its own: on one folded hex (tests/geometry's
// folded_hexes(2026, ...), second) it gives minJ/maxJ -0.024636 where sampling and the src bound
// put it in [-0.02434, -0.02424] (3e-4 off); on the corpus's it gives -0.0327889, as src does.
constexpr double kGmshResolution = 1e-2;

const char* word(geo::CellValidity v) {
  return v == geo::CellValidity::valid ? "valid" : v == geo::CellValidity::invalid ? "invalid" : "undecided";
}
const char* word(ref::WholeCell v) {
  return v == ref::WholeCell::valid ? "valid" : v == ref::WholeCell::invalid ? "invalid" : "undecided";
}

constexpr int kCellsPerType = 10;  // per property case: 100 cases (CTest) -> 1000 cells per type

/// Figures over the whole run, printed at exit (shrinking, after a failure, adds to them).
struct Tally {
  struct PerType {
    int compared = 0, agree = 0, close = 0, src_undecided = 0, corners_only = 0, whole_only = 0;
  };
  std::map<std::string, PerType> by_type;
  ~Tally() {
    for (const auto& [t, n] : by_type)
      std::cout << "validity property: " << t << " compared " << n.compared << ", src = reference = Gmsh on "
                << n.agree << ", close to 0 (listed, not asserted) " << n.close << ", src undecided "
                << n.src_undecided << "; corners valid but whole cell invalid " << n.corners_only
                << ", whole cell valid but corners invalid " << n.whole_only << "\n";
  }
};
Tally g_tally;

/// One cell: the three opinions, asserted where they must agree.
void compare_one(CellType t, const std::vector<P3>& p) {
  const geo::CellValidity src = geo::whole_cell_validity(t, p);
  const geo::CellValidity corners = geo::corner_validity(t, p);
  const ref::WholeCell oracle = ref::whole_cell_validity(t, p);
  MeshArrays m;
  m.points = p;
  std::vector<index_t> ids(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) ids[i] = static_cast<index_t>(i);
  m.add_cell(t, ids);
  const double gmsh = ref::gmsh_jacobian_ratios(m).at(0);
  const double ours = geo::scaled_jacobian_bound(t, p);
  std::ostringstream cell;
  cell << name(t) << ": src " << word(src) << ", corners " << word(corners) << ", reference " << word(oracle)
       << ", gmsh minJ/maxJ " << gmsh << ", src bound " << ours << ", nodes";
  for (const P3& q : p) cell << " (" << q[0] << " " << q[1] << " " << q[2] << ")";
  RC_LOG() << cell.str() << "\n";

  Tally::PerType& n = g_tally.by_type[std::string(name(t))];
  ++n.compared;
  n.src_undecided += src == geo::CellValidity::undecided;
  n.corners_only += corners == geo::CellValidity::valid && src == geo::CellValidity::invalid;
  n.whole_only += corners == geo::CellValidity::invalid && src == geo::CellValidity::valid;  // must stay 0
  RC_ASSERT(!(corners == geo::CellValidity::invalid && src == geo::CellValidity::valid));
  // Both exact: they agree on every cell both decide.
  if (src != geo::CellValidity::undecided && oracle != ref::WholeCell::undecided)
    RC_ASSERT((src == geo::CellValidity::valid) == (oracle == ref::WholeCell::valid));
  if (std::fabs(gmsh) <= kGmshResolution) {
    ++n.close;
    std::cout << "close to 0: " << cell.str() << "\n";
    return;
  }
  RC_ASSERT(src != geo::CellValidity::undecided);
  RC_ASSERT((src == geo::CellValidity::valid) == (gmsh > 0));
  RC_ASSERT((oracle == ref::WholeCell::valid) == (gmsh > 0));
  // The measures too, to Gmsh's resolution (-1 marks a cell inverted everywhere in both).
  RC_ASSERT(std::fabs(ours - gmsh) <= kGmshResolution || (ours == -1 && gmsh == -1));
  ++n.agree;
}

RC_GTEST_PROP(ValidityProperty, SrcReferenceAndGmshAgreeAwayFromZero, ()) {
  for (CellType t : {CellType::hexahedron, CellType::prism, CellType::pyramid}) {
    const double amplitude = *rc::gen::element(0.15, 0.3, 0.45, 0.6);
    // Uniform noise in [-amplitude, amplitude] per coordinate, in steps of amplitude / 1000;
    // the size is fixed (inRange scales with it) and x -> 0, -1, 1, -2, ... shrinks towards 0.
    const std::size_t n = 3 * static_cast<std::size_t>(num_nodes(t)) * kCellsPerType;
    const auto raw = *rc::gen::container<std::vector<int>>(n, rc::gen::resize(100, rc::gen::inRange(0, 2001)));
    for (int cell = 0; cell < kCellsPerType; ++cell) {
      std::vector<P3> p = reference_cell(t);
      for (std::size_t i = 0; i < p.size(); ++i)
        for (int k = 0; k < 3; ++k) {
          const int x = raw[(cell * p.size() + i) * 3 + k], offset = x % 2 ? -(x + 1) / 2 : x / 2;
          p[i][k] += amplitude * offset / 1000.0;
        }
      compare_one(t, p);
    }
  }
}

}  // namespace
}  // namespace nhmd::test
#endif  // NHMD_HAVE_GMSH_API
