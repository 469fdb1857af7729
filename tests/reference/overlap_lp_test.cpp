// The overlap oracle's rule on simplices, against a second, different exact method: relative
// interiors of simplices A and B meet iff the linear program "maximise t subject to
// sum l_i a_i = sum m_j b_j, sum l = sum m = 1, l_i >= t, m_j >= t" has an optimum t > 0,
// solved exactly (CGAL's QP solver over Gmpzf). Cells (tets, triangles, lines) with nodes on the
// 3x3x3 grid {0,1,2}^3, so that they share nodes, edges and faces, lie in common planes and on
// common lines as often as not: the most degenerate inputs there are.
#include <gtest/gtest.h>

#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <iostream>
#include <random>
#include <set>

#include "mesh/mesh_arrays.hpp"
#include "reference/cell_tables.hpp"
#include "reference/overlap.hpp"

namespace nhmd::test {
namespace {
using P = std::array<double, 3>;

bool lp_relints_meet(const std::vector<P>& a, const std::vector<P>& b) {
  using Program = CGAL::Quadratic_program<double>;
  const int na = static_cast<int>(a.size()), nb = static_cast<int>(b.size()), t = na + nb;
  Program lp(CGAL::EQUAL, true, 0, false, 0);  // x >= 0
  int row = 0;
  for (int i = 0; i < na + nb; ++i, ++row) {  // x_i - t >= 0
    lp.set_a(i, row, 1);
    lp.set_a(t, row, -1);
    lp.set_b(row, 0);
    lp.set_r(row, CGAL::LARGER);
  }
  for (int i = 0; i < na; ++i) lp.set_a(i, row, 1);
  lp.set_b(row++, 1);
  for (int j = 0; j < nb; ++j) lp.set_a(na + j, row, 1);
  lp.set_b(row++, 1);
  for (int k = 0; k < 3; ++k, ++row) {
    for (int i = 0; i < na; ++i) lp.set_a(i, row, a[i][k]);
    for (int j = 0; j < nb; ++j) lp.set_a(na + j, row, -b[j][k]);
    lp.set_b(row, 0);
  }
  lp.set_u(t, true, 1);
  lp.set_c(t, -1);  // minimise -t
  const auto s = CGAL::solve_linear_program(lp, CGAL::Gmpzf());
  if (s.is_infeasible()) return false;
  EXPECT_TRUE(s.is_optimal());
  return CGAL::is_negative(s.objective_value());
}

bool degenerate(const std::vector<P>& p) {
  auto sub = [](const P& x, const P& y) { return P{x[0] - y[0], x[1] - y[1], x[2] - y[2]}; };
  auto cross = [](const P& u, const P& v) {
    return P{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  };
  if (p.size() == 2) return p[0] == p[1];
  const P n = cross(sub(p[1], p[0]), sub(p[2], p[0]));  // small integers: exact
  if (p.size() == 3) return n == P{0, 0, 0};
  const P w = sub(p[3], p[0]);
  return n[0] * w[0] + n[1] * w[1] + n[2] * w[2] == 0;
}

TEST(OverlapLp, SimplicesOnAGridAgreeWithAnExactLinearProgram) {
  std::mt19937 rng(20261213);
  std::uniform_int_distribution<int> coord(0, 2), kind(0, 2);
  const CellType types[3] = {CellType::line, CellType::triangle, CellType::tetrahedron};
  int checked = 0, meeting = 0, by_pair[3][3] = {};
  for (int iter = 0; iter < 4000; ++iter) {
    const int ka = kind(rng), kb = kind(rng);
    std::vector<P> a(ka + 2), b(kb + 2);
    for (auto& p : a) p = {double(coord(rng)), double(coord(rng)), double(coord(rng))};
    for (auto& p : b) p = {double(coord(rng)), double(coord(rng)), double(coord(rng))};
    if (degenerate(a) || degenerate(b)) continue;
    MeshArrays m;
    std::vector<index_t> ia, ib;
    for (const P& p : a) ia.push_back(static_cast<index_t>(m.points.size())), m.points.push_back(p);
    for (const P& p : b) ib.push_back(static_cast<index_t>(m.points.size())), m.points.push_back(p);
    m.add_cell(types[ka], ia);
    m.add_cell(types[kb], ib);
    const bool expected = lp_relints_meet(a, b);
    ASSERT_EQ(ref::cells_overlap(m, 0, 1), expected) << "case " << iter << ": " << name(types[ka]) << " vs "
                                                     << name(types[kb]);
    ASSERT_EQ(ref::cells_overlap(m, 1, 0), expected);
    ++checked;
    meeting += expected;
    by_pair[ka][kb] += expected;
  }
  std::cout << "checked " << checked << " pairs of simplices, " << meeting << " meeting\n";
  EXPECT_GT(checked, 2000);
  EXPECT_GT(meeting, 300);
  EXPECT_LT(meeting, checked - 300);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_GT(by_pair[i][j], 0) << i << " " << j;  // every pair of kinds meets somewhere
}

// A cube [0,2]^3 as a hex (its centroid (1,1,1) is a grid point) against grid simplices: the
// oracle's answer equals the linear programs over the hex's pieces (the open cone tets; for a
// line or a triangle also the open internal triangles and segments through the centroid).
TEST(OverlapLp, HexOnAGridAgreesWithTheLinearProgramsOverItsPieces) {
  MeshArrays base;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) base.points.push_back({2.0 * i, 2.0 * j, 2.0 * k});
  base.add_cell(CellType::hexahedron, {0, 1, 3, 2, 4, 5, 7, 6});
  // The pieces, from the reference tables.
  const auto hex = base.cell(0);
  const ref::RefCell rc = ref::ref_cell(CellType::hexahedron);
  const P apex{1, 1, 1};
  std::vector<std::vector<P>> tets, inner;
  std::set<std::pair<index_t, index_t>> edges;
  for (const ref::RefFace& f : rc.faces) {
    const std::array<index_t, 4> ids{hex[f.n[0]], hex[f.n[1]], hex[f.n[2]], hex[f.n[3]]};
    for (const auto& t : ref::quad_split(ids)) {
      tets.push_back({base.points[ids[t[0]]], base.points[ids[t[1]]], base.points[ids[t[2]]], apex});
      for (int e = 0; e < 3; ++e) edges.insert(std::minmax(ids[t[e]], ids[t[(e + 1) % 3]]));
    }
  }
  for (const auto& [u, v] : edges) inner.push_back({apex, base.points[u], base.points[v]});
  for (index_t n : hex) inner.push_back({apex, base.points[n]});
  ASSERT_EQ(tets.size(), 12u);
  ASSERT_EQ(inner.size(), 18u + 8u);

  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(0, 2), kind(0, 2);
  const CellType types[3] = {CellType::line, CellType::triangle, CellType::tetrahedron};
  int checked = 0, meeting = 0;
  for (int iter = 0; iter < 600; ++iter) {
    const int kb = kind(rng);
    std::vector<P> b(kb + 2);
    for (auto& p : b) p = {double(coord(rng)), double(coord(rng)), double(coord(rng))};
    if (degenerate(b)) continue;
    bool expected = false;
    for (const auto& t : tets) expected = expected || lp_relints_meet(t, b);
    if (kb < 2)
      for (const auto& t : inner) expected = expected || lp_relints_meet(t, b);
    MeshArrays m = base;
    std::vector<index_t> ib;
    for (const P& p : b) ib.push_back(static_cast<index_t>(m.points.size())), m.points.push_back(p);
    m.add_cell(types[kb], ib);
    ASSERT_EQ(ref::cells_overlap(m, 0, 1), expected) << "case " << iter << ": hex vs " << name(types[kb]);
    ++checked;
    meeting += expected;
  }
  std::cout << "checked " << checked << " simplices against the hex, " << meeting << " meeting\n";
  EXPECT_GT(meeting, 50);
  EXPECT_LT(meeting, checked - 50);
}

}  // namespace
}  // namespace nhmd::test
