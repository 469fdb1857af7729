// Verdict's corner scaled Jacobian (geometry/cell_quality.hpp): 1 on the ideal cell of each
// type, the sign of an inverted cell, ~0 on a nearly flat tet (the cell the front's guard
// refuses below geo::flat_cell_floor), and independent of which corner is numbered first.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "geometry/cell_quality.hpp"

namespace nhmd::test {
namespace {
using geo::Vec3;

double sj(CellType t, const std::vector<Vec3>& p) { return geo::corner_scaled_jacobian(t, p); }

TEST(CornerScaledJacobian, IdealCellsGiveOne) {
  const double h = std::sqrt(3.0) / 2;
  EXPECT_NEAR(sj(CellType::tetrahedron, {{0, 0, 0}, {1, 0, 0}, {0.5, h, 0}, {0.5, h / 3, std::sqrt(2.0 / 3)}}), 1, 1e-12);
  EXPECT_NEAR(sj(CellType::hexahedron, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}),
              1, 1e-12);
  EXPECT_NEAR(sj(CellType::prism, {{0, 0, 0}, {1, 0, 0}, {0.5, h, 0}, {0, 0, 1}, {1, 0, 1}, {0.5, h, 1}}), 1, 1e-12);
  EXPECT_NEAR(sj(CellType::pyramid, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, std::sqrt(0.5)}}), 1, 1e-12);
}

TEST(CornerScaledJacobian, InvertedIsNegativeFlatIsNearZero) {
  // The unit right tet: 6V = 1 over the largest corner product 1 * sqrt 2 * sqrt 2, times sqrt 2.
  const std::vector<Vec3> right{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const double q = sj(CellType::tetrahedron, right);
  EXPECT_NEAR(q, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(sj(CellType::tetrahedron, {right[0], right[2], right[1], right[3]}), -q, 1e-12);  // its mirror image
  // Apex 1e-9 above the base: valid by its sign, far below the guard's floor.
  const std::vector<Vec3> flat{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 1e-9}};
  EXPECT_GT(sj(CellType::tetrahedron, flat), 0);
  EXPECT_LT(sj(CellType::tetrahedron, flat), geo::flat_cell_floor);
  // A hex with its top face pushed through its bottom.
  EXPECT_LT(sj(CellType::hexahedron, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, -1}, {1, 0, -1}, {1, 1, -1}, {0, 1, -1}}), 0);
}

TEST(CornerScaledJacobian, SameForEveryEvenRenumberingOfATet) {
  const std::vector<Vec3> p{{0, 0, 0}, {1, 0.2, 0}, {0.3, 0.9, 0.1}, {0.2, 0.1, 0.7}};
  const double q = sj(CellType::tetrahedron, p);
  EXPECT_NEAR(sj(CellType::tetrahedron, {p[1], p[2], p[0], p[3]}), q, 1e-12);
  EXPECT_NEAR(sj(CellType::tetrahedron, {p[3], p[0], p[2], p[1]}), q, 1e-12);
}

TEST(CornerScaledJacobian, RefusesTwoDimensionalCells) {
  EXPECT_THROW((void)sj(CellType::quadrilateral, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}), std::invalid_argument);
}

}  // namespace
}  // namespace nhmd::test
