// The NHMD construction on meshes large enough for its two-part (two-thread) counting sort:
// CI, CJ, CK and the input-order maps equal a naive stable sort, sorted input keeps the
// identity order without maps, bad input anywhere gives validate_arrays' message, and the lazy
// node->cells range equals Algorithm 1 per CJ entry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "generators/box.hpp"
#include "mesh/divide.hpp"
#include "mesh/error.hpp"
#include "mesh/nhmd.hpp"
#include "support/input_error.hpp"

namespace nhmd {
namespace {

// hex_box(n^3) with extra nodes (isolated), node ids permuted by a seeded shuffle and, if
// `mixed`, lines, triangles and degenerate tets interleaved among the hexes.
MeshArrays big_mesh(int n, bool mixed, std::uint64_t seed) {
  const MeshArrays box = gen::hex_box({.lo = {0, 0, 0}, .hi = {1, 1, 1}, .cells = {n, n, n}});
  MeshArrays m;
  m.points = box.points;
  for (int i = 0; i < 5; ++i) m.points.push_back({2.0 + i, 0, 0});  // isolated
  const auto np = static_cast<index_t>(m.points.size());
  std::vector<index_t> perm(np);
  std::iota(perm.begin(), perm.end(), 0);
  std::mt19937_64 rng(seed);
  for (std::size_t i = np - 1; i > 0; --i) std::swap(perm[i], perm[rng() % (i + 1)]);
  std::vector<std::array<double, 3>> pts(np);
  for (index_t i = 0; i < np; ++i) pts[perm[i]] = m.points[i];
  m.points = pts;
  const index_t used = static_cast<index_t>(box.points.size());
  for (std::size_t c = 0; c < box.num_cells(); ++c) {
    std::vector<index_t> v;
    for (index_t x : box.cell(c)) v.push_back(perm[x]);
    m.add_cell(CellType::hexahedron, v);
    if (!mixed) continue;
    if (c % 7 == 3) m.add_cell(CellType::line, {perm[rng() % used], perm[rng() % used]});
    if (c % 11 == 5) m.add_cell(CellType::triangle, {v[0], v[1], v[2]});
    if (c % 13 == 0) m.add_cell(CellType::tetrahedron, {v[0], v[1], v[1], v[3]});  // degenerate
  }
  return m;
}

// The paper's arrays by the definition: cells stably sorted by type, CI their nodes, CJ the
// CI positions stably sorted by node, CK the first CJ position per node.
struct Naive {
  std::vector<index_t> to_input, ci, cj, ck;
};
Naive naive(const MeshArrays& m) {
  Naive r;
  r.to_input.resize(m.num_cells());
  std::iota(r.to_input.begin(), r.to_input.end(), 0);
  std::stable_sort(r.to_input.begin(), r.to_input.end(),
                   [&](index_t a, index_t b) { return m.cell_types[a] < m.cell_types[b]; });
  for (index_t c : r.to_input)
    for (index_t v : m.cell(c)) r.ci.push_back(v);
  r.cj.resize(r.ci.size());
  std::iota(r.cj.begin(), r.cj.end(), 0);
  std::stable_sort(r.cj.begin(), r.cj.end(), [&](index_t a, index_t b) { return r.ci[a] < r.ci[b]; });
  r.ck.resize(m.num_points());
  for (index_t v = 0; v < m.num_points(); ++v)
    r.ck[v] = static_cast<index_t>(std::lower_bound(r.cj.begin(), r.cj.end(), v,
                                                    [&](index_t k, index_t x) { return r.ci[k] < x; }) -
                                   r.cj.begin());
  return r;
}

template <class A, class B>
bool same(const A& a, const B& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin());
}

void expect_equals_naive(const MeshArrays& mesh, const Nhmd& m) {
  const Naive r = naive(mesh);
  ASSERT_GE(r.ci.size(), std::size_t(1) << 16) << "too small to take the two-part path";
  EXPECT_TRUE(same(m.ci(), r.ci));
  EXPECT_TRUE(same(m.cj(), r.cj));
  EXPECT_TRUE(same(m.ck(), r.ck));
  EXPECT_EQ(m.topology_integers(), 2 * r.ci.size() + mesh.num_points() + 7);
  for (index_t id = 0; id < m.num_cells(); ++id) {
    ASSERT_EQ(m.input_cell(CellId(id)), r.to_input[id]);
    ASSERT_EQ(m.from_input(r.to_input[id]), CellId(id));
  }
  for (index_t v = 0; v < mesh.num_points(); ++v) {
    ASSERT_DOUBLE_EQ(m.x()[v], mesh.points[v][0]);
    ASSERT_DOUBLE_EQ(m.z()[v], mesh.points[v][2]);
  }
}

TEST(NhmdBuild, MixedUnsortedLargeMeshEqualsTheNaiveStableSorts) {
  const MeshArrays mesh = big_mesh(22, true, 0x5eed1);
  const Nhmd m(mesh);
  EXPECT_FALSE(m.input_order_is_identity());
  expect_equals_naive(mesh, m);
}

TEST(NhmdBuild, SortedInputKeepsTheIdentityOrder) {
  const MeshArrays mesh = big_mesh(22, false, 0x5eed2);
  const Nhmd m(mesh);
  EXPECT_TRUE(m.input_order_is_identity());
  expect_equals_naive(mesh, m);
  // Sorted by type with several types (tets after hexes, lines last) is the identity too.
  MeshArrays two = mesh;
  two.add_cell(CellType::tetrahedron, {0, 1, 2, 3});
  two.add_cell(CellType::line, {0, 1});
  const Nhmd t(two);
  EXPECT_TRUE(t.input_order_is_identity());
  expect_equals_naive(two, t);
}

TEST(NhmdBuild, BuildIsDeterministic) {
  const MeshArrays mesh = big_mesh(22, true, 0x5eed3);
  const Nhmd a(mesh), b(mesh);
  EXPECT_TRUE(same(a.cj(), b.cj()));
  EXPECT_TRUE(same(a.ck(), b.ck()));
}

std::string validate_message(const MeshArrays& m) {
  return test::input_error_of([&] { validate_arrays(m, "mesh"); });
}
std::string build_message(const MeshArrays& m) {
  return test::input_error_of([&] { const Nhmd n(m); });
}

TEST(NhmdBuild, BadInputAnywhereGivesTheValidatorsMessage) {
  const MeshArrays good = big_mesh(22, true, 0x5eed4);
  std::vector<MeshArrays> bad;
  for (std::size_t at : {std::size_t{5}, good.connectivity.size() - 3}) {  // in each half
    MeshArrays m = good;
    m.connectivity[at] = static_cast<index_t>(m.points.size());
    bad.push_back(m);
  }
  for (std::size_t at : {std::size_t{1}, good.points.size() - 2}) {
    MeshArrays m = good;
    m.points[at][1] = std::numeric_limits<double>::quiet_NaN();
    bad.push_back(m);
    m.points[at][1] = std::numeric_limits<double>::infinity();
    bad.push_back(m);
  }
  {
    MeshArrays m = good;
    m.cell_types[m.num_cells() - 2] = static_cast<CellType>(9);
    bad.push_back(m);
    m = good;
    m.cell_types[m.num_cells() - 1] = CellType::prism;  // wrong node count (no cell has 6)
    bad.push_back(m);
    m = good;
    m.offsets.back() += 1;
    bad.push_back(m);
    m = good;
    m.cell_data["tag"] = std::vector<std::int64_t>(m.num_cells() - 1, 0);
    bad.push_back(m);
  }
  for (const MeshArrays& m : bad) {
    const std::string want = validate_message(m);
    ASSERT_FALSE(want.empty());
    EXPECT_EQ(build_message(m), want);
  }
}

TEST(NhmdBuild, NodeCellsRangeIsAlgorithmOnePerEntry) {
  std::vector<CellId> got, around;
  // Several type blocks; one block of 2^3 nodes per cell (hex only: the shift path); one block
  // of 6 (prisms only: the multiply path); hex only with an isolated last node (the shift
  // path's last node, which ends at nnz, not at CK[n + 1], with no entries).
  MeshArrays hex_isolated_last = gen::hex_box({.lo = {0, 0, 0}, .hi = {1, 1, 1}, .cells = {3, 2, 2}});
  hex_isolated_last.points.push_back({5, 5, 5});
  // A node in 115 cells of two types (lines and tets, interleaved in the input): its list
  // spans both type blocks and several of for_each_node_cell's 64-cell chunks.
  MeshArrays fan;
  for (int i = 0; i < 80; ++i) fan.points.push_back({double(i), double(i % 3), double(i % 5)});
  for (index_t i = 1; i + 2 < 80; ++i) {
    fan.add_cell(CellType::tetrahedron, {0, i, i + 1, i + 2});
    if (i % 2 == 0) fan.add_cell(CellType::line, {0, i});
  }
  const std::vector<MeshArrays> meshes = {
      big_mesh(22, true, 0x5eed5), big_mesh(22, false, 0x5eed5),
      gen::prism_box({.lo = {0, 0, 0}, .hi = {1, 1, 1}, .cells = {8, 9, 10}}), hex_isolated_last, fan};
  for (const MeshArrays& mesh : meshes) {
  const Nhmd m(mesh);
  for (index_t v = 0; v < m.num_nodes(); ++v) {
    const NodeId n(v);
    got.clear();
    for (CellId c : m.node_cells(n)) got.push_back(c);
    ASSERT_EQ(got.size(), m.valence(n));
    ASSERT_EQ(m.node_cells(n).size(), m.valence(n));
    for (std::size_t i = 0; i < got.size(); ++i) ASSERT_EQ(got[i], m.cell_of_entry(m.cj()[m.cells_begin(n) + i]));
    std::vector<CellId> visited;
    m.for_each_node_cell(n, [&visited](CellId c) { visited.push_back(c); });
    ASSERT_EQ(visited, got);
    // cells_around_node is the same list without the repeats of degenerate cells.
    got.erase(std::unique(got.begin(), got.end()), got.end());
    m.cells_around_node(n, around);
    ASSERT_EQ(got, around);
  }
  }
  // A degenerate tet that holds node 1 twice appears twice in the range, once around.
  MeshArrays small;
  for (int i = 0; i < 4; ++i) small.points.push_back({double(i), 0, 0});
  small.add_cell(CellType::line, {0, 1});
  small.add_cell(CellType::tetrahedron, {0, 1, 1, 3});
  const Nhmd s(small);
  got.clear();
  for (CellId c : s.node_cells(NodeId(1))) got.push_back(c);
  EXPECT_EQ(got, (std::vector<CellId>{CellId(0), CellId(0), CellId(1)}));
  EXPECT_EQ(s.cells_around_node(NodeId(1)), (std::vector<CellId>{CellId(0), CellId(1)}));
  EXPECT_TRUE(s.node_cells(NodeId(2)).empty());
  got.clear();
  s.for_each_node_cell(NodeId(1), [&got](CellId c) { got.push_back(c); });
  EXPECT_EQ(got, (std::vector<CellId>{CellId(0), CellId(0), CellId(1)}));
}

// Algorithm 1's division by the nodes per type is a multiply and a shift (divide.hpp): the
// Granlund-Montgomery bound holds for every divisor used, and the quotient is exact at both
// ends of the 32-bit range and on seeded random values.
TEST(NhmdBuild, DividerIsExactForEveryNodeCount) {
  std::mt19937_64 rng(0xd1u);
  for (CellType t : all_cell_types) {  // 8, 6, 5, 4, 4, 3, 2 (7 has no 32-bit magic; unused)
    const auto d = static_cast<std::uint32_t>(num_nodes(t));
    const Divider div = Divider::make(d);
    ASSERT_TRUE(div.valid()) << d;
    const std::uint64_t two_s = std::uint64_t{1} << div.shift;
    const std::uint64_t md = std::uint64_t{div.magic} * d;
    if (div.magic == 1) {
      EXPECT_EQ(md, two_s);  // a power of two: a plain shift
    } else {
      EXPECT_GE(md, two_s);
      EXPECT_LE(md - two_s, std::uint64_t{1} << (div.shift - 32));
    }
    for (std::uint32_t r = 0; r < (1u << 20); ++r) ASSERT_EQ(div(r), r / d) << r << "/" << d;
    for (std::uint32_t r = 0xffffffffu; r > 0xffffffffu - (1u << 20); --r) ASSERT_EQ(div(r), r / d) << r << "/" << d;
    for (int i = 0; i < (1 << 20); ++i) {
      const auto r = static_cast<std::uint32_t>(rng());
      ASSERT_EQ(div(r), r / d) << r << "/" << d;
    }
  }
}

}  // namespace
}  // namespace nhmd
