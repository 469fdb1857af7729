// Gmsh's opinion (reference/gmsh/validity_gmsh, Gmsh 4.8's AnalyseMeshQuality through its C++
// API) on the cells where corners and the whole cell disagree: pinned values, the seeded
// folded hexes, and the cells that are not 3D.
#ifdef NHMD_HAVE_GMSH_API
#include <gtest/gtest.h>

#include <cmath>

#include "../geometry/validity_cells.hpp"
#include "reference/gmsh/validity_gmsh.hpp"

namespace nhmd::test {
namespace {

TEST(GmshValidity, FoldedHexAndTurnedPrism) {
  MeshArrays m;
  m.points = corpus_folded_hex();
  m.add_cell(CellType::hexahedron, {0, 1, 2, 3, 4, 5, 6, 7});
  for (const P3& q : turned_prism(120)) m.points.push_back(q);
  m.add_cell(CellType::prism, {8, 9, 10, 11, 12, 13});
  m.add_cell(CellType::quadrilateral, {0, 1, 2, 3});
  const auto r = ref::gmsh_jacobian_ratios(m);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_NEAR(r[0], -0.0328, 1e-3);  // Gmsh 4.8.4: -0.0327889
  EXPECT_NEAR(r[1], 0.25, 1e-3);
  EXPECT_TRUE(std::isnan(r[2]));
}

TEST(GmshValidity, SeededFoldedHexesAreNegativeInGmsh) {
  MeshArrays m;
  const auto found = folded_hexes(2026, 2000);
  ASSERT_GE(found.size(), 3u);
  for (const auto& p : found) {
    const index_t base = static_cast<index_t>(m.points.size());
    for (const P3& q : p) m.points.push_back(q);
    m.add_cell(CellType::hexahedron, {base, base + 1, base + 2, base + 3, base + 4, base + 5, base + 6, base + 7});
  }
  const auto r = ref::gmsh_jacobian_ratios(m);
  for (std::size_t i = 0; i < r.size(); ++i) EXPECT_LT(r[i], 0.0) << "folded hex " << i << " (seed 2026)";
}

TEST(GmshValidity, InvertedEverywhereIsMinusOne) {
  // minJ/maxJ of a mirrored cell is +1 (both negative); the centre's determinant flags it.
  MeshArrays m;
  for (P3 q : reference_cell(CellType::hexahedron)) {
    q[0] = -q[0];
    m.points.push_back(q);
  }
  m.add_cell(CellType::hexahedron, {0, 1, 2, 3, 4, 5, 6, 7});
  EXPECT_EQ(ref::gmsh_jacobian_ratios(m).at(0), -1.0);
}

}  // namespace
}  // namespace nhmd::test
#endif  // NHMD_HAVE_GMSH_API
