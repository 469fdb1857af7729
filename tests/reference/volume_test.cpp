// The exact volume oracle (reference/volume.hpp): exact values on boxes with dyadic
// coordinates, independence of node numbering on warped (non-planar) quads, the three
// balances on outputs built here (right and wrong), and "not decided" for what it cannot do.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "generators/box.hpp"
#include "generators/tet_ball.hpp"
#include "generators/transform.hpp"
#include "reference/volume.hpp"

namespace nhmd::ref {
namespace {

MeshArrays box(std::array<double, 3> lo, std::array<double, 3> hi, std::array<int, 3> cells) {
  gen::BoxSpec s;
  s.lo = lo;
  s.hi = hi;
  s.cells = cells;
  return gen::hex_box(s);
}

// The mesh with its nodes renumbered by a fixed permutation (cells unchanged otherwise).
MeshArrays renumbered(const MeshArrays& m) {
  std::vector<index_t> perm(m.num_points());
  std::iota(perm.begin(), perm.end(), index_t{0});
  std::reverse(perm.begin(), perm.end());
  MeshArrays r = m;
  for (std::size_t i = 0; i < m.num_points(); ++i) r.points[perm[i]] = m.points[i];
  for (index_t& v : r.connectivity) v = perm[v];
  return r;
}

MeshArrays joined(const MeshArrays& a, const MeshArrays& b) {
  MeshArrays r = a;
  const auto base = static_cast<index_t>(a.num_points());
  r.points.insert(r.points.end(), b.points.begin(), b.points.end());
  for (std::size_t c = 0; c < b.num_cells(); ++c) {
    std::vector<index_t> n(b.cell(c).begin(), b.cell(c).end());
    for (index_t& v : n) v += base;
    r.add_cell(b.cell_types[c], n);
  }
  return r;
}

TEST(ExactVolume, BoxesWithDyadicCoordinates) {
  EXPECT_EQ(exact_volume_of_3d_cells(box({0, 0, 0}, {1.5, 1.5, 1.5}, {3, 3, 3})), 3.375);
  EXPECT_EQ(exact_volume_of_3d_cells(box({-1, 0.25, 2}, {1, 0.75, 2.5}, {4, 1, 2})), 0.5);
}

TEST(ExactVolume, WarpedQuadsCountTheSameWhateverTheNumbering) {
  // Jittered interior nodes make the inner quads non-planar; the volume (and the balance of a
  // renumbered copy against the original) must not depend on which diagonal a numbering picks.
  gen::BoxSpec s;
  s.lo = {0, 0, 0};
  s.hi = {1, 1, 1};
  s.cells = {3, 3, 3};
  s.jitter = 0.1;
  s.seed = 5;
  const MeshArrays m = gen::hex_box(s);
  const MeshArrays r = renumbered(m);
  EXPECT_EQ(exact_volume_of_3d_cells(m), exact_volume_of_3d_cells(r));
  EXPECT_EQ(exact_volume_of_3d_cells(m), 1.0);  // the boundary is the unit box's
  const VolumeDecision d = decide_volume(r, m, m, VolumeRule::target);
  ASSERT_TRUE(d.decided) << d.why_not;
  EXPECT_TRUE(d.equal) << d.summary();
  EXPECT_EQ(d.difference, 0.0);
}

TEST(ExactVolume, RotatedCopiesBalanceExactly) {
  // Rounding the rotated coordinates makes every quad non-planar by an ulp; a renumbered copy
  // still has exactly the same volume, while a copy with one node moved by an ulp does not.
  MeshArrays m = box({0, 0, 0}, {1, 1, 1}, {2, 2, 2});
  gen::rotate(m, gen::seeded_rotation(3), {0.5, 0.5, 0.5});
  const MeshArrays r = renumbered(m);
  EXPECT_TRUE(decide_volume(r, m, m, VolumeRule::target).equal);
  MeshArrays moved = r;
  moved.points[0][0] = std::nextafter(moved.points[0][0], 10.0);
  const VolumeDecision d = decide_volume(moved, m, m, VolumeRule::target);
  ASSERT_TRUE(d.decided);
  EXPECT_FALSE(d.equal) << d.summary();
}

TEST(ExactVolume, TargetMinusEnclosedShell) {
  const MeshArrays target = box({0, 0, 0}, {2, 2, 2}, {2, 2, 2});
  // The shell: the boundary quads of a unit box inside, as 2D cells (outward).
  MeshArrays shell;
  const MeshArrays inner = box({0.5, 0.5, 0.5}, {1.5, 1.5, 1.5}, {1, 1, 1});
  shell.points = inner.points;
  const std::array<std::array<int, 4>, 6> faces{{{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};
  for (const auto& f : faces) {
    std::vector<index_t> n;
    for (int k : f) n.push_back(inner.cell(0)[k]);
    shell.add_cell(CellType::quadrilateral, n);
  }
  EXPECT_EQ(exact_enclosed_volume(shell), 1.0);
  // An output without the hole is wrong by exactly the enclosed volume.
  const VolumeDecision wrong = decide_volume(target, target, shell, VolumeRule::target_enclosed);
  ASSERT_TRUE(wrong.decided);
  EXPECT_FALSE(wrong.equal);
  EXPECT_EQ(wrong.expected, 7.0);
  EXPECT_EQ(wrong.difference, 1.0);
}

TEST(ExactVolume, UnionOfBoxesPartlyOutside) {
  const MeshArrays target = box({0, 0, 0}, {2, 2, 2}, {2, 2, 2});
  const MeshArrays tool = box({1.5, 0.5, 0.5}, {2.5, 1.5, 1.5}, {2, 2, 2});
  // Right: the target and the part of the tool outside it, as one mesh (vol 8 + 0.5).
  const MeshArrays right = joined(target, box({2, 0.5, 0.5}, {2.5, 1.5, 1.5}, {1, 2, 2}));
  const VolumeDecision d = decide_volume(right, target, tool, VolumeRule::union_with_tool);
  ASSERT_TRUE(d.decided) << d.why_not;
  EXPECT_TRUE(d.equal) << d.summary();
  EXPECT_EQ(d.expected, 8.5);
  // Wrong: the target alone (the part outside was not added).
  const VolumeDecision w = decide_volume(target, target, tool, VolumeRule::union_with_tool);
  ASSERT_TRUE(w.decided);
  EXPECT_FALSE(w.equal);
  EXPECT_EQ(w.difference, -0.5);
  // A tool inside: the union is the target, exactly.
  const MeshArrays inside = box({0.5, 0.5, 0.5}, {1.25, 1.5, 1.75}, {3, 2, 1});
  EXPECT_TRUE(decide_volume(target, target, inside, VolumeRule::union_with_tool).equal);
}

TEST(ExactVolume, UnionOfRotatedBoxesIsExactlyWhatTheRoundedCoordinatesGive) {
  // The same union, rotated: the faces designed to be coplanar are coplanar only up to the
  // rounding of the rotated coordinates, so the exact oracle sees the tiny difference.
  MeshArrays target = box({0, 0, 0}, {2, 2, 2}, {2, 2, 2});
  MeshArrays tool = box({1.5, 0.5, 0.5}, {2.5, 1.5, 1.5}, {2, 2, 2});
  MeshArrays right = joined(target, box({2, 0.5, 0.5}, {2.5, 1.5, 1.5}, {1, 2, 2}));
  const gen::Rotation r = gen::seeded_rotation(11);
  for (MeshArrays* m : {&target, &tool, &right}) gen::rotate(*m, r, {1, 1, 1});
  const VolumeDecision d = decide_volume(right, target, tool, VolumeRule::union_with_tool);
  ASSERT_TRUE(d.decided) << d.why_not;
  EXPECT_FALSE(d.equal) << d.summary();
  EXPECT_LT(std::abs(d.difference), 1e-14);
  EXPECT_NEAR(d.expected, 8.5, 1e-13);
}

TEST(ExactVolume, UnionWithATetBallOnAFace) {
  // A tet ball centred on the face x = 1 of the unit box: the union adds about half the ball.
  const MeshArrays target = box({0, 0, 0}, {1, 1, 1}, {4, 4, 4});
  gen::BallSpec b;
  b.center = {1, 0.5, 0.5};
  b.radius = 0.3;
  const MeshArrays ball = gen::tet_ball(b);
  const VolumeDecision d = decide_volume(target, target, ball, VolumeRule::union_with_tool);
  ASSERT_TRUE(d.decided) << d.why_not;
  const double vs = exact_volume_of_3d_cells(ball);
  EXPECT_GT(d.expected - 1.0, 0.45 * vs);
  EXPECT_LT(d.expected - 1.0, 0.55 * vs);
  EXPECT_FALSE(d.equal);
}

TEST(ExactVolume, NotDecidedForAnOpenTool) {
  const MeshArrays target = box({0, 0, 0}, {1, 1, 1}, {1, 1, 1});
  MeshArrays open;
  open.points = {{0.2, 0.2, 0.5}, {1.5, 0.2, 0.5}, {1.5, 0.8, 0.5}, {0.2, 0.8, 0.5}};
  open.add_cell(CellType::quadrilateral, {0, 1, 2, 3});
  const VolumeDecision d = decide_volume(target, target, open, VolumeRule::union_with_tool);
  EXPECT_FALSE(d.decided);
  EXPECT_NE(d.why_not.find("not closed"), std::string::npos) << d.why_not;
}

}  // namespace
}  // namespace nhmd::ref
