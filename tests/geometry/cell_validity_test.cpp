// Whole-cell validity (src/geometry/cell_validity): reference cells, mirrored and flat cells,
// the two ways corners and the whole cell disagree (a hex folded inside with positive corners;
// a prism with its top turned by 120 degrees), the exact path against the filtered one, and
// the verdict against a dense sampling of the Jacobian written here from the shape functions.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "exact_reference.hpp"
#include "geometry/cell_validity.hpp"
#include "validity_cells.hpp"

namespace nhmd::geo {
namespace {

using test::jacobian_sample_min;
using test::reference_cell;

std::vector<Vec3> scaled(std::vector<Vec3> p, int exp2) {
  for (Vec3& q : p)
    for (double& x : q) x = std::ldexp(x, exp2);
  return p;
}

TEST(CellValidity, ReferenceCellsAreValidWithScaledJacobianOne) {
  for (CellType t : {CellType::hexahedron, CellType::prism, CellType::pyramid, CellType::tetrahedron}) {
    const auto p = reference_cell(t);
    EXPECT_EQ(whole_cell_validity(t, p), CellValidity::valid) << name(t);
    EXPECT_EQ(corner_validity(t, p), CellValidity::valid) << name(t);
    EXPECT_NEAR(scaled_jacobian_bound(t, p), 1.0, 1e-12) << name(t);
  }
}

TEST(CellValidity, MirroredCellsAreInvalid) {
  for (CellType t : {CellType::hexahedron, CellType::prism, CellType::pyramid, CellType::tetrahedron}) {
    auto p = reference_cell(t);
    for (Vec3& q : p) q[0] = -q[0];
    EXPECT_EQ(whole_cell_validity(t, p), CellValidity::invalid) << name(t);
    EXPECT_EQ(corner_validity(t, p), CellValidity::invalid) << name(t);
    EXPECT_LT(scaled_jacobian_bound(t, p), 0.0) << name(t);
  }
}

TEST(CellValidity, FlatCellsAreInvalidNeverValid) {
  // Issue 19: a flat tet and a pyramid with its apex in its base plane are invalid.
  std::vector<Vec3> tet{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 0}};
  EXPECT_EQ(whole_cell_validity(CellType::tetrahedron, tet), CellValidity::invalid);
  EXPECT_EQ(corner_validity(CellType::tetrahedron, tet), CellValidity::invalid);
  std::vector<Vec3> pyr{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 0}};
  EXPECT_EQ(whole_cell_validity(CellType::pyramid, pyr), CellValidity::invalid);
  EXPECT_EQ(corner_validity(CellType::pyramid, pyr), CellValidity::invalid);
  // A hex with its top face lowered into its bottom face: every corner flat.
  auto hex = reference_cell(CellType::hexahedron);
  for (int i = 4; i < 8; ++i) hex[i][2] = 0;
  EXPECT_EQ(whole_cell_validity(CellType::hexahedron, hex), CellValidity::invalid);
  // A prism whose quadratic along the height touches 0 at w = 1/2 (c0 = c2 = 1, c1 = -1:
  // J = (1 - 2w)^2 at triangle corner 0): positive corners, but not positive everywhere.
  // Top triangle turned by 180 degrees about the axis through node 0's column.
  std::vector<Vec3> prism{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 1}, {0, -1, 1}};
  EXPECT_EQ(corner_validity(CellType::prism, prism), CellValidity::valid);
  EXPECT_NE(whole_cell_validity(CellType::prism, prism), CellValidity::valid);
}

TEST(CellValidity, JacobianTouchingZeroInsideIsUndecided) {
  const auto p = test::touching_hex();
  EXPECT_EQ(corner_validity(CellType::hexahedron, p), CellValidity::valid);
  EXPECT_EQ(whole_cell_validity(CellType::hexahedron, p), CellValidity::undecided);
  // A lower bound of min J / max J = 0; here it stops at the box limit, loose but never > 0.
  EXPECT_LE(scaled_jacobian_bound(CellType::hexahedron, p), 0.0);
  // Moved a little either way it is decided: lifted off 0 valid, pushed through 0 invalid.
  auto lifted = p, pushed = p;
  for (int i = 4; i < 8; ++i) {
    lifted[i][0] *= -0.5;  // top back above the bottom: a box, J > 0
    lifted[i][1] *= -0.5;
  }
  pushed[4] = {2.2, 2, 1};  // no longer a perfect square: J changes sign near w = 1/3
  EXPECT_EQ(whole_cell_validity(CellType::hexahedron, lifted), CellValidity::valid);
  EXPECT_NE(whole_cell_validity(CellType::hexahedron, pushed), CellValidity::valid);
}

TEST(CellValidity, WrongArgumentsThrow) {
  const auto p = reference_cell(CellType::hexahedron);
  EXPECT_THROW((void)whole_cell_validity(CellType::quadrilateral, std::span(p).first(4)), std::invalid_argument);
  EXPECT_THROW((void)whole_cell_validity(CellType::hexahedron, std::span(p).first(7)), std::invalid_argument);
  EXPECT_THROW((void)corner_validity(CellType::triangle, std::span(p).first(3)), std::invalid_argument);
}

TEST(CellValidity, CornerRuleAgreesWithIndependentCornerTets) {
  // Verdict's corner tets, listed here on their own, decided by the GMP reference determinant.
  const std::vector<std::array<int, 4>> hex{{0, 1, 3, 4}, {1, 2, 0, 5}, {2, 3, 1, 6}, {3, 0, 2, 7},
                                            {4, 7, 5, 0}, {5, 4, 6, 1}, {6, 5, 7, 2}, {7, 6, 4, 3}};
  const std::vector<std::array<int, 4>> prism{{0, 1, 2, 3}, {1, 2, 0, 4}, {2, 0, 1, 5},
                                              {3, 5, 4, 0}, {4, 3, 5, 1}, {5, 4, 3, 2}};
  const std::vector<std::array<int, 4>> pyramid{{0, 1, 3, 4}, {1, 2, 0, 4}, {2, 3, 1, 4}, {3, 0, 2, 4}};
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> noise(-0.45, 0.45);
  int disagree = 0;
  for (const auto& [t, corners] : {std::pair{CellType::hexahedron, hex}, std::pair{CellType::prism, prism},
                                   std::pair{CellType::pyramid, pyramid}}) {
    for (int trial = 0; trial < 300; ++trial) {
      auto p = reference_cell(t);
      for (Vec3& q : p)
        for (double& x : q) x += noise(rng);
      bool all = true;
      for (const auto& c : corners) all = all && test::ref_orient3d(p[c[0]], p[c[1]], p[c[2]], p[c[3]]) > 0;
      disagree += (corner_validity(t, p) == CellValidity::valid) != all;
    }
  }
  EXPECT_EQ(disagree, 0);
}

TEST(CellValidity, HexFoldedInsideWithPositiveCornersIsInvalid) {
  // Seeded search: hexes near the unit cube with node noise 0.35, all corners positive, and a
  // negative Jacobian found by dense floating-point sampling (the finder; the verdict is exact).
  const auto found = test::folded_hexes(2026, 2000);
  ASSERT_GE(found.size(), 3u) << "seed 2026: too few folded hexes found";
  for (const auto& p : found) {
    EXPECT_EQ(corner_validity(CellType::hexahedron, p), CellValidity::valid);
    EXPECT_EQ(whole_cell_validity(CellType::hexahedron, p), CellValidity::invalid);
    EXPECT_LT(scaled_jacobian_bound(CellType::hexahedron, p), 0.0);
  }
  // The one of the corpus (corpus/cases/folded-hex.vtk).
  const auto p = test::corpus_folded_hex();
  EXPECT_EQ(corner_validity(CellType::hexahedron, p), CellValidity::valid);
  EXPECT_EQ(whole_cell_validity(CellType::hexahedron, p), CellValidity::invalid);
  EXPECT_LT(jacobian_sample_min(CellType::hexahedron, p, 40), 0.0);
}

TEST(CellValidity, PrismWithTopTurned120DegreesIsValid) {
  const auto p = test::turned_prism(120.0);
  EXPECT_EQ(corner_validity(CellType::prism, p), CellValidity::valid);
  EXPECT_EQ(whole_cell_validity(CellType::prism, p), CellValidity::valid);
  // J at triangle corner a is (1 + cos(turn)) / 2 of its end values at mid-height: min/max 0.25.
  EXPECT_NEAR(scaled_jacobian_bound(CellType::prism, p), 0.25, 1e-3);
}

TEST(CellValidity, ExactPathAgreesWithFilteredPath) {
  // Coordinates scaled by 2^-300 lie outside the filter's range: the verdict then comes from
  // the GMP path alone, and J scales by a positive power of two, so the verdict must not move.
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> noise(-0.35, 0.35);
  int compared = 0;
  for (CellType t : {CellType::hexahedron, CellType::prism, CellType::pyramid}) {
    for (int trial = 0; trial < 150; ++trial) {
      auto p = reference_cell(t);
      for (Vec3& q : p)
        for (double& x : q) x += noise(rng);
      const CellValidity a = whole_cell_validity(t, p);
      const CellValidity b = whole_cell_validity(t, scaled(p, -300));
      const CellValidity c = whole_cell_validity(t, scaled(p, 300));
      EXPECT_EQ(a, b) << name(t) << " trial " << trial << " (seed 99)";
      EXPECT_EQ(a, c) << name(t) << " trial " << trial << " (seed 99)";
      ++compared;
    }
  }
  EXPECT_EQ(compared, 450);
}

TEST(CellValidity, VerdictAgreesWithDenseSampling) {
  // Valid means no sample <= 0; a negative sample means invalid. The measure lies below the
  // sampled min/max ratio (it is a bound) and, for valid cells, close to it.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> noise(-0.35, 0.35);
  int counts[3] = {0, 0, 0};
  for (CellType t : {CellType::hexahedron, CellType::prism, CellType::pyramid}) {
    for (int trial = 0; trial < 200; ++trial) {
      auto p = reference_cell(t);
      for (Vec3& q : p)
        for (double& x : q) x += noise(rng);
      const CellValidity v = whole_cell_validity(t, p);
      ++counts[static_cast<int>(v)];
      const double smin = jacobian_sample_min(t, p, 16), smax = test::jacobian_sample_max(t, p, 16);
      if (v == CellValidity::valid) {
        EXPECT_GT(smin, 0.0) << name(t) << " trial " << trial << " (seed 7)";
      }
      if (smin < 0) {
        EXPECT_EQ(v, CellValidity::invalid) << name(t) << " trial " << trial << " (seed 7)";
      }
      if (smax > 0) {
        const double bound = scaled_jacobian_bound(t, p);
        EXPECT_LE(bound, smin / smax + 1e-9) << name(t) << " trial " << trial;
        if (smin > 0) {
          EXPECT_GE(bound, smin / smax - 0.02) << name(t) << " trial " << trial;
        }
      }
    }
  }
  EXPECT_GT(counts[0], 100);  // both verdicts occur: the test can fail either way
  EXPECT_GT(counts[1], 30);
}

}  // namespace
}  // namespace nhmd::geo
