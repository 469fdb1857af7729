// The reference's whole-cell oracle (reference/whole_cell, CGAL intervals and rationals) on the
// cells where corners and the whole cell disagree, and check_validity's two rules on them.
#include <gtest/gtest.h>

#include <random>

#include "../geometry/validity_cells.hpp"
#include "reference/validity.hpp"
#include "reference/whole_cell.hpp"

namespace nhmd::test {
namespace {

MeshArrays one_cell(CellType t, const std::vector<P3>& p) {
  MeshArrays m;
  m.points = p;
  std::vector<index_t> ids;
  for (std::size_t i = 0; i < p.size(); ++i) ids.push_back(static_cast<index_t>(i));
  m.add_cell(t, ids);
  return m;
}

TEST(WholeCellOracle, ReferenceCellsValidMirroredInvalid) {
  for (CellType t : {CellType::hexahedron, CellType::prism, CellType::pyramid}) {
    auto p = reference_cell(t);
    EXPECT_EQ(ref::whole_cell_validity(t, p), ref::WholeCell::valid) << name(t);
    EXPECT_NEAR(ref::jacobian_ratio(t, p), 1.0, 1e-12) << name(t);
    for (P3& q : p) q[0] = -q[0];
    EXPECT_EQ(ref::whole_cell_validity(t, p), ref::WholeCell::invalid) << name(t);
  }
  const std::vector<P3> flat_pyramid{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 0}};
  EXPECT_EQ(ref::whole_cell_validity(CellType::pyramid, flat_pyramid), ref::WholeCell::invalid);
  const std::vector<P3> touching{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 1}, {0, -1, 1}};
  EXPECT_NE(ref::whole_cell_validity(CellType::prism, touching), ref::WholeCell::valid);
}

TEST(WholeCellOracle, CornersAndWholeCellDisagreeBothWays) {
  // Folded inside with positive corners: corners pass, the whole cell fails.
  const MeshArrays folded = one_cell(CellType::hexahedron, corpus_folded_hex());
  const ref::Verdict corners = ref::check_validity(folded, ref::ValidityRule::corners);
  const ref::Verdict whole = ref::check_validity(folded, ref::ValidityRule::whole_cell);
  EXPECT_TRUE(corners.passed());
  ASSERT_EQ(whole.violations, 1u);
  EXPECT_EQ(whole.counts.at("negative_jacobian"), 1u);
  EXPECT_LT(whole.measures.at("min_jacobian_ratio.hexahedron"), 0.0);
  EXPECT_GT(whole.measures.at("min_scaled_jacobian.hexahedron"), 0.0);  // Verdict's corner value
  for (const auto& p : folded_hexes(2026, 2000))
    EXPECT_EQ(ref::whole_cell_validity(CellType::hexahedron, p), ref::WholeCell::invalid);
  // The prism with its top turned by 120 degrees looks alarming and is valid.
  const MeshArrays turned = one_cell(CellType::prism, turned_prism(120));
  EXPECT_TRUE(ref::check_validity(turned, ref::ValidityRule::whole_cell).passed());
  EXPECT_NEAR(ref::jacobian_ratio(CellType::prism, turned_prism(120)), 0.25, 1e-3);
}

TEST(WholeCellOracle, UndecidedIsAWarningNotAViolation) {
  // J = (1 - 3w)^2 c >= 0, zero on the plane w = 1/3: no bound decides it.
  EXPECT_EQ(ref::whole_cell_validity(CellType::hexahedron, touching_hex()), ref::WholeCell::undecided);
  const ref::Verdict v = ref::check_validity(one_cell(CellType::hexahedron, touching_hex()));
  EXPECT_TRUE(v.passed());
  EXPECT_EQ(v.tallies.at("undecided_cells"), 1.0);
  ASSERT_EQ(v.notes.size(), 1u);
  EXPECT_EQ(v.notes[0].rfind("warning: hexahedron at position 0: whole-cell validity undecided", 0), 0u) << v.notes[0];
}

TEST(WholeCellOracle, VerdictAgreesWithDenseSampling) {
  std::mt19937_64 rng(17);
  std::normal_distribution<double> noise(0, 0.3);
  int n[3] = {0, 0, 0};
  for (CellType t : {CellType::hexahedron, CellType::prism, CellType::pyramid})
    for (int trial = 0; trial < 100; ++trial) {
      auto p = reference_cell(t);
      for (P3& q : p)
        for (double& x : q) x += noise(rng);
      const ref::WholeCell v = ref::whole_cell_validity(t, p);
      ++n[static_cast<int>(v)];
      const double smin = jacobian_sample_min(t, p, 16);
      if (v == ref::WholeCell::valid) {
        EXPECT_GT(smin, 0.0) << name(t) << " trial " << trial << " (seed 17)";
      }
      if (smin < 0) {
        EXPECT_EQ(v, ref::WholeCell::invalid) << name(t) << " trial " << trial << " (seed 17)";
      }
    }
  EXPECT_GT(n[0], 50);
  EXPECT_GT(n[1], 20);
}

}  // namespace
}  // namespace nhmd::test
