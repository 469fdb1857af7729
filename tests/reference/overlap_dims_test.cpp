// The overlap oracle across dimensions (reference/overlap.hpp: relative interiors of cells of
// any dimension must not meet). Each mesh made here breaks exactly that property (a triangle
// piercing a tet, a quad inside a hex, a line through a tet, crossing triangles, crossing or
// collinear lines) and validity and conformity raise no false alarm; the touching cases (a
// triangle on a tet's face, boundary cells as Gmsh writes them, a tool shell face on a cell
// face, neighbours sharing an edge) pass the overlap oracle.
#include <gtest/gtest.h>

#include <set>

#include "generators/box.hpp"
#include "mesh_cases.hpp"
#include "reference/conformity.hpp"
#include "reference/faces.hpp"
#include "reference/overlap.hpp"
#include "reference/validity.hpp"
#include "support/verdicts.hpp"

namespace nhmd::test {
namespace {
using ref::Verdict;
using P = std::array<double, 3>;

const P t0{0, 0, 0}, t1{1, 0, 0}, t2{0, 1, 0}, t3{0, 0, 1};  // the unit tet, positive

/// Only the overlap oracle fails, with `n` violations of `kind` (and no other kind).
void expect_overlap_only(const MeshArrays& m, const std::string& kind, std::size_t n) {
  const Verdict val = ref::check_validity(m), con = ref::check_conformity(m), ov = ref::check_overlap(m);
  EXPECT_TRUE(val.passed()) << why(val);
  EXPECT_TRUE(con.passed()) << why(con);
  EXPECT_EQ(count(ov, kind), n) << why(ov);
  EXPECT_EQ(ov.violations, n) << why(ov);
}

void expect_no_overlap(const MeshArrays& m) {
  const Verdict ov = ref::check_overlap(m);
  EXPECT_TRUE(ov.passed()) << why(ov);
}

TEST(OverlapDims, TrianglePiercingATet) {
  Builder b;
  b.cell(CellType::tetrahedron, {t0, t1, t2, t3});
  b.cell(CellType::triangle, {{0.2, 0.1, -1}, {0.2, 0.3, -1}, {0.2, 0.2, 1}});
  expect_overlap_only(b.m, "cell_crosses_volume", 1);
  EXPECT_EQ(ref::check_overlap(b.m).offenders.at(0).cells, (std::vector<index_t>{0, 1}));
}

TEST(OverlapDims, TriangleInsideATetTouchingNothing) {
  Builder b;
  b.cell(CellType::tetrahedron, {t0, t1, t2, t3});
  b.cell(CellType::triangle, {{0.1, 0.1, 0.1}, {0.3, 0.1, 0.1}, {0.1, 0.3, 0.1}});
  expect_overlap_only(b.m, "cell_crosses_volume", 1);
}

TEST(OverlapDims, QuadInsideAHex) {
  Builder b;
  b.hex({0, 0, 0}, {1, 1, 1});
  b.cell(CellType::quadrilateral, {{0.2, 0.2, 0.5}, {0.8, 0.2, 0.5}, {0.8, 0.8, 0.5}, {0.2, 0.8, 0.5}});
  expect_overlap_only(b.m, "cell_crosses_volume", 1);
}

TEST(OverlapDims, QuadInTheDiagonalPlaneOfAHex) {
  // The plane x = y holds the hex's centroid, its edges at (0,0,z), (1,1,z) and the diagonals of
  // its top and bottom faces (split through node 0 and node 4): it is made of internal triangles
  // of the cone and meets no open cone tet. The quad is still inside the hex.
  Builder b;
  b.hex({0, 0, 0}, {1, 1, 1});
  b.cell(CellType::quadrilateral, {{0.1, 0.1, 0.2}, {0.9, 0.9, 0.2}, {0.9, 0.9, 0.8}, {0.1, 0.1, 0.8}});
  expect_overlap_only(b.m, "cell_crosses_volume", 1);
}

// The same plane away from the cone's open segments (centroid, node): the quad at x = y,
// z in [0.05, 0.2], x = y in [0.3, 0.7] meets only the open triangles (centroid, u, v) between
// two cone tets, which an oracle without them misses (issue 19).
TEST(OverlapDims, QuadInTheDiagonalPlaneOfAHexAwayFromTheConesSegments) {
  Builder b;
  b.hex({0, 0, 0}, {1, 1, 1});
  b.cell(CellType::quadrilateral, {{0.3, 0.3, 0.05}, {0.7, 0.7, 0.05}, {0.7, 0.7, 0.2}, {0.3, 0.3, 0.2}});
  expect_overlap_only(b.m, "cell_crosses_volume", 1);
}

TEST(OverlapDims, LineThroughATet) {
  Builder b;
  b.cell(CellType::tetrahedron, {t0, t1, t2, t3});
  b.cell(CellType::line, {{0.1, 0.1, -1}, {0.1, 0.1, 1}});
  expect_overlap_only(b.m, "cell_crosses_volume", 1);
}

TEST(OverlapDims, LineAlongTheMainDiagonalOfAHex) {
  // On the cone's internal segments (centroid, node 0) and (centroid, node 6) only.
  Builder b;
  b.hex({0, 0, 0}, {1, 1, 1});
  b.cell(CellType::line, {{0.25, 0.25, 0.25}, {0.75, 0.75, 0.75}});
  expect_overlap_only(b.m, "cell_crosses_volume", 1);
}

TEST(OverlapDims, TwoTrianglesCrossing) {
  Builder b;
  b.cell(CellType::triangle, {t0, t1, t2});
  b.cell(CellType::triangle, {{0.2, 0.2, -1}, {0.3, 0.2, 1}, {0.2, 0.3, 1}});
  expect_overlap_only(b.m, "surface_cells_overlap", 1);
}

TEST(OverlapDims, CoplanarTrianglesOverlappingAndDuplicated) {
  Builder b;  // a star of David: no vertex of one on the other
  b.cell(CellType::triangle, {t0, t1, {0.5, 1, 0}});
  b.cell(CellType::triangle, {{0, 0.7, 0}, {0.5, -0.3, 0}, {1, 0.7, 0}});
  expect_overlap_only(b.m, "surface_cells_overlap", 1);
  Builder d;
  d.cell(CellType::quadrilateral, {t0, t1, {1, 1, 0}, t2});
  d.cell(CellType::quadrilateral, {t1, {1, 1, 0}, t2, t0});  // the same quad, rotated ids
  expect_overlap_only(d.m, "surface_cells_overlap", 1);
}

TEST(OverlapDims, TrianglesCrossingAlongAQuadDiagonal) {
  // The quad's diagonal (0,0,0)-(1,1,0) is in neither of its open triangles; the vertical
  // triangle crosses the quad exactly along it.
  Builder b;
  b.cell(CellType::quadrilateral, {t0, t1, {1, 1, 0}, t2});
  b.cell(CellType::triangle, {{0.25, 0.25, -1}, {0.75, 0.75, -1}, {0.5, 0.5, 1}});
  expect_overlap_only(b.m, "surface_cells_overlap", 1);
  // Lines on the quad's nodes: its split diagonal (in neither open triangle) and the other one.
  Builder d;
  d.cell(CellType::quadrilateral, {t0, t1, {1, 1, 0}, t2});
  d.cell(CellType::line, {t0, {1, 1, 0}});
  d.cell(CellType::line, {t1, t2});
  const Verdict ov = ref::check_overlap(d.m);
  EXPECT_EQ(count(ov, "surface_cells_overlap"), 3u) << why(ov);  // each line with the quad, and each other
}

TEST(OverlapDims, LinesCrossingOrCollinear) {
  Builder b;
  b.cell(CellType::line, {t0, {1, 1, 0}});
  b.cell(CellType::line, {t1, t2});
  expect_overlap_only(b.m, "surface_cells_overlap", 1);
  Builder c;  // a duplicated line (collinear lines overlapping otherwise have a hanging node)
  c.cell(CellType::line, {t0, {2, 0, 0}});
  c.cell(CellType::line, {{2, 0, 0}, t0});
  expect_overlap_only(c.m, "surface_cells_overlap", 1);
  Builder h;  // collinear and overlapping: overlap and the hanging nodes
  h.cell(CellType::line, {t0, {2, 0, 0}});
  h.cell(CellType::line, {t1, {3, 0, 0}});
  EXPECT_EQ(ref::check_overlap(h.m).violations, 1u);
  EXPECT_EQ(ref::check_conformity(h.m).counts.at("hanging_node"), 2u);
  Builder s;  // a line through a triangle, and one lying across it
  s.cell(CellType::triangle, {t0, t1, t2});
  s.cell(CellType::line, {{0.2, 0.2, -1}, {0.2, 0.2, 1}});
  s.cell(CellType::line, {{-1, 0.25, 0}, {1, 0.25, 0}});
  expect_overlap_only(s.m, "surface_cells_overlap", 2);
}

TEST(OverlapDims, TouchingIsNotOverlap) {
  // Lines sharing an end, meeting at a T (a hanging node: conformity's business, not overlap),
  // collinear lines end to end, skew lines.
  Builder b;
  b.cell(CellType::line, {t0, t1});
  b.cell(CellType::line, {t1, {2, 0, 0}});
  b.cell(CellType::line, {t1, {1, 1, 0}});
  b.cell(CellType::line, {{0.5, 0, 0}, {0.5, -1, 0}});
  b.cell(CellType::line, {{0, 1, 1}, {1, 2, 1}});
  expect_no_overlap(b.m);
  // Triangles sharing an edge (flat and folded), sharing a vertex, touching edge to edge.
  Builder t;
  t.cell(CellType::triangle, {t0, t1, t2});
  t.cell(CellType::triangle, {t1, {1, 1, 0}, t2});
  t.cell(CellType::triangle, {t0, t2, {-1, 0.5, 1}});
  t.cell(CellType::triangle, {t0, {-1, -1, 0}, {0, -1, 0.5}});
  t.cell(CellType::triangle, {{0.5, 0.5, 0}, {0.5, 0.5, 1}, {1, 1, 1}});  // its edge on the shared edge
  expect_no_overlap(t.m);
  // A triangle with a vertex on a tet's face, and a line ending inside a tet's face.
  Builder h;
  h.cell(CellType::tetrahedron, {t0, t1, t2, t3});
  h.cell(CellType::triangle, {{0.2, 0.2, 0}, {0.2, 0.2, -1}, {0.4, 0.2, -1}});
  h.cell(CellType::line, {{0.3, 0.3, 0.4}, {1, 1, 1}});
  expect_no_overlap(h.m);
}

TEST(OverlapDims, TriangleOnATetFaceIsNotOverlap) {
  Builder b;  // the tet's four faces as boundary triangles, sharing its nodes
  b.cell(CellType::tetrahedron, {t0, t1, t2, t3});
  b.cell(CellType::triangle, {t0, t2, t1});
  b.cell(CellType::triangle, {t0, t1, t3});
  b.cell(CellType::triangle, {t1, t2, t3});
  b.cell(CellType::triangle, {t2, t0, t3});
  b.cell(CellType::line, {t0, t3});  // and boundary lines on its edges
  b.cell(CellType::line, {t1, t2});
  expect_no_overlap(b.m);
  EXPECT_TRUE(ref::check_validity(b.m).passed());
  // A smaller triangle lying in a face, and a tool shell face coincident with a face but with
  // its own nodes (conformity reports the coincident nodes; overlap does not).
  Builder c;
  c.cell(CellType::tetrahedron, {t0, t1, t2, t3});
  c.cell(CellType::triangle, {{0.1, 0.1, 0}, {0.5, 0.1, 0}, {0.1, 0.5, 0}});
  c.merge = false;
  c.cell(CellType::triangle, {t1, t2, t3});
  expect_no_overlap(c.m);
}

TEST(OverlapDims, BoundaryAndInterfaceCellsOfAHexBoxAreNotOverlap) {
  // As Gmsh writes a mesh: the boundary quads and their edges as cells, plus the interface
  // quads between the two halves of the box (an internal surface) and an internal line.
  MeshArrays m = gen::hex_box({{0, 0, 0}, {2, 2, 2}, {2, 2, 2}});
  std::set<std::pair<index_t, index_t>> lines;
  for (const auto& f : ref::boundary_faces(m)) {
    m.add_cell(CellType::quadrilateral, {f[0], f[1], f[2], f[3]});
    for (int k = 0; k < 4; ++k) lines.insert(std::minmax(f[k], f[(k + 1) % 4]));
  }
  for (const auto& [a, b] : lines) m.add_cell(CellType::line, {a, b});
  const auto g = ref::group_faces(m);
  for (std::size_t i = 0; i < g.num_groups(); ++i) {
    if (g.start[i + 1] - g.start[i] != 2) continue;
    const auto f = ref::face_nodes(m, g.faces[g.start[i]]);
    bool mid = true;
    for (int k = 0; k < 4; ++k) mid = mid && m.points[f[k]][0] == 1;
    if (mid) {
      m.add_cell(CellType::quadrilateral, {f[0], f[1], f[2], f[3]});
      for (int k = 0; k < 4; ++k)  // the interface's edges inside the box
        if (lines.insert(std::minmax(f[k], f[(k + 1) % 4])).second) m.add_cell(CellType::line, {f[k], f[(k + 1) % 4]});
    }
  }
  const Verdict ov = ref::check_overlap(m);
  EXPECT_TRUE(ov.passed()) << why(ov);
  EXPECT_GT(ov.tallies.at("candidate_pairs"), 0);
}

TEST(OverlapDims, SurfaceToolOnJitteredTetFacesIsNotOverlap) {
  // Every boundary triangle of a jittered tet box, as a shell with its own nodes.
  gen::BoxSpec spec{{0, 0, 0}, {1, 1, 1}, {3, 3, 3}, 0.1, 3};
  MeshArrays m = gen::tet_box(spec, 6);
  const auto bnd = ref::boundary_faces(m);
  const std::size_t n0 = m.num_points();
  for (const auto& f : bnd) {
    std::vector<index_t> ids;
    for (int k = 0; k < 3; ++k) {
      m.points.push_back(m.points[f[k]]);
      ids.push_back(static_cast<index_t>(m.points.size() - 1));
    }
    m.add_cell(CellType::triangle, ids);
  }
  ASSERT_GT(m.num_points(), n0);
  const Verdict ov = ref::check_overlap(m);
  EXPECT_TRUE(ov.passed()) << why(ov);
}

TEST(OverlapDims, CellsOverlapApi) {
  Builder b;
  b.cell(CellType::tetrahedron, {t0, t1, t2, t3});
  b.cell(CellType::line, {{0.1, 0.1, -1}, {0.1, 0.1, 1}});
  b.cell(CellType::line, {t0, t3});
  EXPECT_TRUE(ref::cells_overlap(b.m, 0, 1));
  EXPECT_TRUE(ref::cells_overlap(b.m, 1, 0));
  EXPECT_FALSE(ref::cells_overlap(b.m, 0, 2));
  EXPECT_FALSE(ref::cells_overlap(b.m, 0, 0));
  const std::vector<char> side{1, 2, 0};
  EXPECT_EQ(ref::overlapping_pairs(b.m, &side).size(), 1u);
}

}  // namespace
}  // namespace nhmd::test
