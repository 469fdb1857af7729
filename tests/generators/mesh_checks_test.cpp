// The generator tests' own checks (mesh_checks.hpp) fail when what they check is wrong: a
// hex box passes them, and the same box with a wrong result planted in it (a cell turned
// inside out, a cell removed, a face of one cell renumbered so that its neighbour no longer
// matches it) does not.
#include <gtest/gtest.h>

#include <utility>

#include "generators/box.hpp"
#include "support/mesh_checks.hpp"

namespace nhmd::gen_test {
namespace {

MeshArrays box() {
  gen::BoxSpec s;
  s.lo = {0, 0, 0};
  s.hi = {1, 1, 1};
  s.cells = {2, 2, 2};
  return gen::hex_box(s);
}

TEST(MeshChecks, PassOnAHexBox) {
  const MeshArrays m = box();
  EXPECT_EQ(check_positive_cells(m), "");
  EXPECT_EQ(check_conforming_volume(m), "");
  EXPECT_EQ(check_closed_boundary(m), "");
  EXPECT_EQ(check_boundary_on_box(m, {0, 0, 0}, {1, 1, 1}), "");
  EXPECT_EQ(check_no_isolated_or_duplicate(m), "");
  EXPECT_DOUBLE_EQ(volume_3d(m), 1.0);
}

TEST(MeshChecks, CatchACellTurnedInsideOut) {
  MeshArrays m = box();
  const std::size_t first = m.offsets[3];  // cell 3: bottom and top quads swapped
  for (int k = 0; k < 4; ++k) std::swap(m.connectivity[first + k], m.connectivity[first + 4 + k]);
  EXPECT_NE(check_positive_cells(m), "");
  EXPECT_NE(check_conforming_volume(m), "");  // its faces now point the way its neighbours' do
}

TEST(MeshChecks, CatchARemovedCornerCell) {
  const MeshArrays full = box();
  MeshArrays m;
  m.points = full.points;
  for (std::size_t c = 1; c < full.num_cells(); ++c) m.add_cell(full.cell_types[c], full.cell(c));
  EXPECT_EQ(check_closed_boundary(m), "");  // a corner cell removed: still closed
  EXPECT_NE(check_boundary_on_box(m, {0, 0, 0}, {1, 1, 1}), "");
  EXPECT_NE(check_no_isolated_or_duplicate(m), "");  // the corner node is used by no cell
  EXPECT_DOUBLE_EQ(volume_3d(m), 7.0 / 8.0);
}

TEST(MeshChecks, CatchAFaceThatNoLongerMatches) {
  MeshArrays m = box();
  // Give cell 0 a node of its own in place of its far corner (node 6 of the hex, shared with
  // its neighbours): the faces there become boundary faces inside the box.
  const std::size_t at = m.offsets[0] + 6;
  m.points.push_back(m.points[m.connectivity[at]]);
  m.connectivity[at] = static_cast<index_t>(m.points.size() - 1);
  EXPECT_NE(check_boundary_on_box(m, {0, 0, 0}, {1, 1, 1}), "");
  EXPECT_NE(check_closed_boundary(m), "");
}

}  // namespace
}  // namespace nhmd::gen_test
