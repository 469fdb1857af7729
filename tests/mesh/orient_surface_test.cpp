// nhmd orient's core (src/mesh/orient_surface.hpp): every closed component consistent and
// outward, open ones consistent with the majority kept, non-orientable ones refused, other data
// kept; the exact enclosed-volume sign where floating point cannot decide it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>

#include "generators/shells.hpp"
#include "mesh/orient_surface.hpp"
#include "mesh/surface_orientation.hpp"

namespace nhmd {
namespace {

void flip(MeshArrays& m, std::size_t c) {
  std::reverse(m.connectivity.begin() + m.offsets[c], m.connectivity.begin() + m.offsets[c + 1]);
}

/// Six times the enclosed volume in floating point, quads as two triangles (a measurement, for
/// the tests: the shells here are far from zero volume).
double volume6(const MeshArrays& m) {
  double v = 0;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const auto n = m.cell(c);
    for (std::size_t k = 1; k + 1 < n.size(); ++k) {
      const auto &a = m.points[n[0]], &b = m.points[n[k]], &d = m.points[n[k + 1]];
      v += a[0] * (b[1] * d[2] - b[2] * d[1]) + a[1] * (b[2] * d[0] - b[0] * d[2]) + a[2] * (b[0] * d[1] - b[1] * d[0]);
    }
  }
  return v;
}

MeshArrays two_shells() {
  MeshArrays a = gen::tri_sphere({0, 0, 0}, 1, 1);
  const MeshArrays b = gen::quad_sphere({5, 0, 0}, 1, 2);
  const index_t shift = static_cast<index_t>(a.num_points());
  a.points.insert(a.points.end(), b.points.begin(), b.points.end());
  for (std::size_t c = 0; c < b.num_cells(); ++c) {
    std::vector<index_t> n;
    for (index_t v : b.cell(c)) n.push_back(v + shift);
    a.add_cell(b.cell_types[c], n);
  }
  return a;
}

RC_GTEST_PROP(OrientSurface, RandomFlipsOfTwoShellsComeBackOutward, ()) {
  const MeshArrays original = two_shells();
  MeshArrays m = original;
  const auto flips = *rc::gen::container<std::vector<std::size_t>>(rc::gen::inRange<std::size_t>(0, m.num_cells()));
  std::vector<char> flipped(m.num_cells(), 0);
  for (std::size_t c : flips) flipped[c] ^= 1;
  for (std::size_t c = 0; c < m.num_cells(); ++c)
    if (flipped[c]) flip(m, c);
  m.cell_data["tag"] = std::vector<std::int64_t>(m.num_cells());
  for (std::size_t c = 0; c < m.num_cells(); ++c) m.cell_data["tag"][c] = static_cast<std::int64_t>(7 * c);
  const OrientResult r = orient_surface(m);
  RC_ASSERT(r.ok());
  RC_ASSERT(r.components.size() == 2u);
  for (const auto& c : r.components) RC_ASSERT(c.kind == OrientComponent::Kind::closed);
  // Every flipped cell is reversed back, and no other: the shells' cells, node for node (a
  // reversed cell keeps its first node, so a flipped-and-back triangle (a b c) -> (c b a) -> (c a b)
  // is the same cycle).
  std::size_t n = 0;
  for (char f : flipped) n += f;
  RC_ASSERT(r.reversed == n);
  RC_ASSERT(judge_surface_edges(polygons_of_2d_cells(r.mesh)).consistent());
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    auto got = r.mesh.cell(c);
    auto want = original.cell(c);
    std::vector<index_t> g(got.begin(), got.end()), w(want.begin(), want.end());
    std::rotate(g.begin(), std::min_element(g.begin(), g.end()), g.end());
    std::rotate(w.begin(), std::min_element(w.begin(), w.end()), w.end());
    RC_ASSERT(g == w);
    RC_ASSERT(r.mesh.cell(c)[0] == m.cell(c)[0]);  // the first node stays
  }
  RC_ASSERT(r.mesh.cell_data == m.cell_data);
  RC_ASSERT(r.mesh.points == m.points);
  RC_ASSERT(volume6(r.mesh) > 0);
}

TEST(OrientSurface, WhollyInwardShellIsReversed) {
  MeshArrays m = gen::tri_sphere({3, -2, 1}, 0.5, 2);
  for (std::size_t c = 0; c < m.num_cells(); ++c) flip(m, c);
  ASSERT_LT(volume6(m), 0);
  ASSERT_TRUE(judge_surface_edges(polygons_of_2d_cells(m)).consistent());  // the rule alone accepts it
  const OrientResult r = orient_surface(m);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.reversed, m.num_cells());
  EXPECT_GT(volume6(r.mesh), 0);
}

TEST(OrientSurface, OpenSheetKeepsItsMajority) {
  MeshArrays m = gen::tri_sphere({0, 0, 0}, 1, 1);
  m.cell_types.pop_back();  // one triangle off: open
  m.offsets.pop_back();
  m.connectivity.resize(m.offsets.back());
  flip(m, 4);
  flip(m, 9);
  const OrientResult r = orient_surface(m);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.components.size(), 1u);
  EXPECT_EQ(r.components[0].kind, OrientComponent::Kind::open);
  EXPECT_EQ(r.components[0].odd_edges, 3u);
  EXPECT_EQ(r.reversed, 2u);
  EXPECT_TRUE(judge_surface_edges(polygons_of_2d_cells(r.mesh)).consistent());
  EXPECT_GT(volume6(r.mesh), 0);  // the majority was outward
}

TEST(OrientSurface, MoebiusStripIsRefusedAndLeftAsItWas) {
  // A strip of 6 quads around a loop, the last one joined with a half twist.
  MeshArrays m;
  const int k = 6;
  for (int i = 0; i < k; ++i) {
    const double a = 2 * 3.14159265358979 * i / k;
    m.points.push_back({std::cos(a) * 2, std::sin(a) * 2, -0.5});
    m.points.push_back({std::cos(a) * 2, std::sin(a) * 2, 0.5});
  }
  for (int i = 0; i + 1 < k; ++i) {
    const index_t b = static_cast<index_t>(2 * i);
    m.add_cell(CellType::quadrilateral, {b, static_cast<index_t>(b + 2), static_cast<index_t>(b + 3), static_cast<index_t>(b + 1)});
  }
  const index_t last = static_cast<index_t>(2 * (k - 1));
  m.add_cell(CellType::quadrilateral, {last, 1, 0, static_cast<index_t>(last + 1)});  // the twist
  const OrientResult r = orient_surface(m);
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.components.size(), 1u);
  EXPECT_EQ(r.components[0].kind, OrientComponent::Kind::non_orientable);
  EXPECT_EQ(r.mesh.connectivity, m.connectivity);
  EXPECT_EQ(r.reversed, 0u);
}

TEST(OrientSurface, FlatDoubledSheetEnclosesZeroVolume) {
  MeshArrays m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.add_cell(CellType::triangle, {0, 1, 2});
  m.add_cell(CellType::triangle, {0, 2, 1});
  const OrientResult r = orient_surface(m);
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.components.size(), 1u);
  EXPECT_EQ(r.components[0].kind, OrientComponent::Kind::zero_volume);
}

TEST(OrientSurface, TouchingShellsAreComponentsEachOriented) {
  // Two tetrahedron surfaces sharing edge 0-1; the second one inward.
  MeshArrays m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, -1, 0}, {0, 0, -1}};
  for (const auto& t : std::vector<std::vector<index_t>>{{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}})
    m.add_cell(CellType::triangle, t);
  for (const auto& t : std::vector<std::vector<index_t>>{{0, 1, 4}, {0, 5, 1}, {1, 5, 4}, {0, 4, 5}})
    m.add_cell(CellType::triangle, t);
  ASSERT_LT(volume6(m), 0.5);
  const OrientResult r = orient_surface(m);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.components.size(), 2u);
  EXPECT_EQ(r.components[0].reversed, 0u);
  EXPECT_EQ(r.components[1].reversed, 4u);
  EXPECT_DOUBLE_EQ(volume6(r.mesh), 2.0);  // two unit-corner tets, 6V = 1 each
}

TEST(OrientSurface, ExactVolumeSignWhereFloatingPointCannotTell) {
  // A tetrahedron of volume 2^-60 / 6 seen from a point 1e30 away: the terms are about 1e60 and
  // cancel; the sum in double is noise, the exact sum is the tiny positive volume.
  const std::vector<std::array<double, 3>> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0x1p-60}};
  const std::vector<std::array<index_t, 3>> t = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  EXPECT_EQ(enclosed_volume_sign(p, t, {0, 0, 0}), 1);
  EXPECT_EQ(enclosed_volume_sign(p, t, {1e30, -3e29, 7e29}), 1);
  std::vector<std::array<index_t, 3>> r = t;
  for (auto& x : r) std::swap(x[1], x[2]);
  EXPECT_EQ(enclosed_volume_sign(p, r, {1e30, -3e29, 7e29}), -1);
  EXPECT_EQ(enclosed_volume_sign(p, {{0, 1, 2}, {0, 2, 1}}, {1e30, 5, 5}), 0);
}

}  // namespace
}  // namespace nhmd
