// Pins every descriptor table of cell_type.hpp on a unit cell of positive volume: outward
// faces, closed face sets, edge lists equal to the face sides, edge->face adjacency, positive
// corners, exact volumes, and the VTK prism permutation.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "mesh/cell_type.hpp"
#include "mesh/index.hpp"

namespace nhmd {
namespace {

using P = std::array<double, 3>;

P sub(P a, P b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(P a, P b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
P cross(P a, P b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double det(P a, P b, P c) { return dot(a, cross(b, c)); }

// Unit cells in the internal (Gmsh) order; all coordinates are small dyadic numbers, so every
// value below is computed exactly in double arithmetic.
std::vector<P> unit_cell(CellType t) {
  switch (t) {
    case CellType::hexahedron:
      return {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    case CellType::prism: return {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
    case CellType::pyramid: return {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}};
    case CellType::tetrahedron: return {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    case CellType::quadrilateral: return {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    case CellType::triangle: return {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    case CellType::line: return {{0, 0, 0}, {1, 0, 0}};
  }
  return {};
}

double exact_volume(CellType t) {
  switch (t) {
    case CellType::hexahedron: return 1.0;
    case CellType::prism: return 0.5;
    case CellType::pyramid: return 1.0 / 3.0;
    case CellType::tetrahedron: return 1.0 / 6.0;
    default: return 0.0;
  }
}

std::vector<int> face_nodes(const LocalFace& f) { return {f.nodes.begin(), f.nodes.begin() + f.size}; }

P centroid(const std::vector<P>& p, const std::vector<int>& ids) {
  P c{0, 0, 0};
  for (int i : ids)
    for (int k = 0; k < 3; ++k) c[k] += p[i][k];
  for (double& x : c) x /= static_cast<double>(ids.size());
  return c;
}

P newell(const std::vector<P>& p, const std::vector<int>& ids) {
  P n{0, 0, 0};
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const P a = p[ids[i]], b = p[ids[(i + 1) % ids.size()]];
    n[0] += (a[1] - b[1]) * (a[2] + b[2]);
    n[1] += (a[2] - b[2]) * (a[0] + b[0]);
    n[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  return n;
}

std::set<std::pair<int, int>> edge_set(const CellDescriptor& d) {
  std::set<std::pair<int, int>> s;
  for (int e = 0; e < d.num_edges; ++e) s.insert(std::minmax<int>(d.edges[e][0], d.edges[e][1]));
  return s;
}

class CellTable : public ::testing::TestWithParam<CellType> {};
class VolumeCellTable : public ::testing::TestWithParam<CellType> {};  // 3D types
class CellWithFacesTable : public ::testing::TestWithParam<CellType> {};  // 2D and 3D types

TEST_P(CellTable, BasicCountsAndIndexRanges) {
  const CellType t = GetParam();
  const auto& d = descriptor(t);
  EXPECT_EQ(d.type, t);
  EXPECT_EQ(cell_type_from_name(d.name), t);
  EXPECT_EQ(static_cast<int>(unit_cell(t).size()), d.num_nodes);
  const int expected_edges[7] = {12, 9, 8, 6, 4, 3, 1};
  const int expected_faces[7] = {6, 5, 5, 4, 1, 1, 0};
  const int expected_dim[7] = {3, 3, 3, 3, 2, 2, 1};
  EXPECT_EQ(d.num_edges, expected_edges[static_cast<int>(t)]);
  EXPECT_EQ(d.num_faces, expected_faces[static_cast<int>(t)]);
  EXPECT_EQ(d.dimension, expected_dim[static_cast<int>(t)]);
  EXPECT_EQ(d.faces_per_edge, d.dimension == 3 ? 2 : d.dimension == 2 ? 1 : 0);
  for (int e = 0; e < d.num_edges; ++e) {
    EXPECT_LT(d.edges[e][0], d.num_nodes);
    EXPECT_LT(d.edges[e][1], d.num_nodes);
    EXPECT_NE(d.edges[e][0], d.edges[e][1]);
  }
  EXPECT_EQ(static_cast<int>(edge_set(d).size()), d.num_edges) << "an edge is listed twice";
  for (int f = 0; f < d.num_faces; ++f) {
    ASSERT_TRUE(d.faces[f].size == 3 || d.faces[f].size == 4);
    const auto ids = face_nodes(d.faces[f]);
    for (int i : ids) EXPECT_LT(i, d.num_nodes);
    EXPECT_EQ(std::set<int>(ids.begin(), ids.end()).size(), ids.size()) << "face " << f << " repeats a node";
  }
}

TEST_P(CellTable, EveryNodeIsUsedByAnEdge) {
  const auto& d = descriptor(GetParam());
  std::set<int> used;
  for (int e = 0; e < d.num_edges; ++e) used.insert({d.edges[e][0], d.edges[e][1]});
  EXPECT_EQ(static_cast<int>(used.size()), d.num_nodes);
}

TEST_P(VolumeCellTable, FacesPointOutOfThePositiveUnitCell) {
  const CellType t = GetParam();
  const auto& d = descriptor(t);
  const auto p = unit_cell(t);
  std::vector<int> all(d.num_nodes);
  for (int i = 0; i < d.num_nodes; ++i) all[i] = i;
  const P cc = centroid(p, all);
  for (int f = 0; f < d.num_faces; ++f) {
    const auto ids = face_nodes(d.faces[f]);
    EXPECT_GT(dot(newell(p, ids), sub(centroid(p, ids), cc)), 0.0) << name(t) << " face " << f << " points inward";
  }
}

TEST_P(VolumeCellTable, FacesCloseTheCell) {
  const CellType t = GetParam();
  const auto& d = descriptor(t);
  // Every directed side a->b is used by exactly one face, and its reverse by exactly one other.
  std::map<std::pair<int, int>, int> directed;
  for (int f = 0; f < d.num_faces; ++f) {
    const auto ids = face_nodes(d.faces[f]);
    for (std::size_t i = 0; i < ids.size(); ++i) ++directed[{ids[i], ids[(i + 1) % ids.size()]}];
  }
  for (auto [side, n] : directed) {
    EXPECT_EQ(n, 1) << name(t) << " side " << side.first << "->" << side.second;
    EXPECT_EQ(directed.count({side.second, side.first}), 1u)
        << name(t) << " side " << side.first << "->" << side.second << " has no opposite";
  }
  // Euler: V - E + F = 2 for the boundary of a ball.
  EXPECT_EQ(d.num_nodes - d.num_edges + d.num_faces, 2);
}

TEST_P(CellWithFacesTable, EdgeListEqualsTheFaceSides) {
  const CellType t = GetParam();
  const auto& d = descriptor(t);
  std::set<std::pair<int, int>> sides;
  for (int f = 0; f < d.num_faces; ++f) {
    const auto ids = face_nodes(d.faces[f]);
    for (std::size_t i = 0; i < ids.size(); ++i) sides.insert(std::minmax(ids[i], ids[(i + 1) % ids.size()]));
  }
  EXPECT_EQ(sides, edge_set(d));
}

TEST_P(CellWithFacesTable, EdgeFacesAreTheFacesWithThatSide) {
  const CellType t = GetParam();
  const auto& d = descriptor(t);
  for (int e = 0; e < d.num_edges; ++e) {
    const std::pair<int, int> edge = std::minmax<int>(d.edges[e][0], d.edges[e][1]);
    std::set<int> expected;
    for (int f = 0; f < d.num_faces; ++f) {
      const auto ids = face_nodes(d.faces[f]);
      for (std::size_t i = 0; i < ids.size(); ++i)
        if (std::pair<int, int>(std::minmax(ids[i], ids[(i + 1) % ids.size()])) == edge) expected.insert(f);
    }
    std::set<int> listed;
    for (int i = 0; i < d.faces_per_edge; ++i) listed.insert(d.edge_faces[e][i]);
    EXPECT_EQ(listed.size(), static_cast<std::size_t>(d.faces_per_edge)) << name(t) << " edge " << e;
    EXPECT_EQ(listed, expected) << name(t) << " edge " << e;
  }
}

TEST_P(VolumeCellTable, CornerTetsArePositive) {
  const CellType t = GetParam();
  const auto& d = descriptor(t);
  const auto p = unit_cell(t);
  // At node v of outward face F (predecessor a, successor b in F), every edge neighbour w of v
  // outside F gives the corner tet (v, a, b, w), which must have positive volume.
  int checked = 0;
  for (int v = 0; v < d.num_nodes; ++v) {
    std::set<int> nbrs;
    for (int e = 0; e < d.num_edges; ++e) {
      if (d.edges[e][0] == v) nbrs.insert(d.edges[e][1]);
      if (d.edges[e][1] == v) nbrs.insert(d.edges[e][0]);
    }
    for (int f = 0; f < d.num_faces; ++f) {
      const auto ids = face_nodes(d.faces[f]);
      const auto it = std::find(ids.begin(), ids.end(), v);
      if (it == ids.end()) continue;
      const std::size_t i = static_cast<std::size_t>(it - ids.begin());
      const int a = ids[(i + ids.size() - 1) % ids.size()], b = ids[(i + 1) % ids.size()];
      for (int w : nbrs) {
        if (std::find(ids.begin(), ids.end(), w) != ids.end()) continue;
        EXPECT_GT(det(sub(p[a], p[v]), sub(p[b], p[v]), sub(p[w], p[v])), 0.0)
            << name(t) << " corner " << v << " face " << f << " neighbour " << w;
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, d.num_nodes);
}

TEST_P(VolumeCellTable, DivergenceVolumeIsExact) {
  const CellType t = GetParam();
  const auto& d = descriptor(t);
  const auto p = unit_cell(t);
  // Sum of signed tets (origin-free: apex at node 0) over a fan of every face.
  double six_v = 0;
  for (int f = 0; f < d.num_faces; ++f) {
    const auto ids = face_nodes(d.faces[f]);
    for (std::size_t i = 1; i + 1 < ids.size(); ++i)
      six_v += det(sub(p[ids[0]], p[0]), sub(p[ids[i]], p[0]), sub(p[ids[i + 1]], p[0]));
  }
  EXPECT_DOUBLE_EQ(six_v / 6.0, exact_volume(t));
  // The header's convention: det(p1-p0, p2-p0, p_apex-p0) > 0 with p_apex the last node.
  EXPECT_GT(det(sub(p[1], p[0]), sub(p[2], p[0]), sub(p[d.num_nodes - 1], p[0])), 0.0);
}

auto type_name = [](const auto& info) { return std::string(name(info.param)); };
INSTANTIATE_TEST_SUITE_P(AllTypes, CellTable, ::testing::ValuesIn(all_cell_types), type_name);
INSTANTIATE_TEST_SUITE_P(VolumeTypes, VolumeCellTable,
                         ::testing::Values(CellType::hexahedron, CellType::prism, CellType::pyramid,
                                           CellType::tetrahedron),
                         type_name);
INSTANTIATE_TEST_SUITE_P(TypesWithFaces, CellWithFacesTable,
                         ::testing::Values(CellType::hexahedron, CellType::prism, CellType::pyramid,
                                           CellType::tetrahedron, CellType::quadrilateral, CellType::triangle),
                         type_name);

TEST(CellTables, TwoDimensionalAndLineTables) {
  for (CellType t : {CellType::quadrilateral, CellType::triangle}) {
    const auto& d = descriptor(t);
    ASSERT_EQ(d.num_faces, 1);
    ASSERT_EQ(d.faces[0].size, d.num_nodes);
    for (int i = 0; i < d.num_nodes; ++i) {
      EXPECT_EQ(d.faces[0].nodes[i], i) << name(t);                 // the face is the cell itself
      EXPECT_EQ(d.edges[i][0], i) << name(t);                       // edges walk the boundary
      EXPECT_EQ(d.edges[i][1], (i + 1) % d.num_nodes) << name(t);
      EXPECT_EQ(d.edge_faces[i][0], 0) << name(t);
    }
    // Counter-clockwise seen from +z for the unit cell: the normal is +z.
    const auto p = unit_cell(t);
    std::vector<int> ids(d.num_nodes);
    for (int i = 0; i < d.num_nodes; ++i) ids[i] = i;
    EXPECT_GT(newell(p, ids)[2], 0.0);
  }
  const auto& l = descriptor(CellType::line);
  EXPECT_EQ(l.num_edges, 1);
  EXPECT_EQ(l.edges[0][0], 0);
  EXPECT_EQ(l.edges[0][1], 1);
  EXPECT_EQ(l.num_faces, 0);
  EXPECT_EQ(l.faces_per_edge, 0);
}

TEST(CellTables, TypeOrderAndIds) {
  for (int i = 0; i < num_cell_types; ++i) EXPECT_EQ(static_cast<int>(all_cell_types[i]), i);
  const int vtk[7] = {12, 13, 14, 10, 9, 5, 3}, gmsh[7] = {5, 6, 7, 4, 3, 2, 1};
  for (CellType t : all_cell_types) {
    EXPECT_EQ(vtk_type_id(t), vtk[static_cast<int>(t)]);
    EXPECT_EQ(gmsh_type_id(t), gmsh[static_cast<int>(t)]);
    EXPECT_EQ(cell_type_from_vtk(vtk_type_id(t)), t);
    EXPECT_EQ(cell_type_from_gmsh(gmsh_type_id(t)), t);
  }
  EXPECT_FALSE(cell_type_from_vtk(1).has_value());
  EXPECT_FALSE(cell_type_from_gmsh(15).has_value());
  EXPECT_EQ(cell_type_from_name("prism"), CellType::prism);
  EXPECT_EQ(cell_type_from_name("tetrahedron"), CellType::tetrahedron);
  EXPECT_FALSE(cell_type_from_name("polygon").has_value());
}

TEST(CellTables, PrismVtkPermutationIsAnInvolution) {
  for (int i = 0; i < 6; ++i) EXPECT_EQ(prism_vtk_permutation[prism_vtk_permutation[i]], i);
}

TEST(CellTables, PrismVtkPermutationGivesVtkConvention) {
  // VTK's wedge: (0,1,2) is the base whose right-hand normal points away from (3,4,5); its
  // faces (vtkWedge) are {0,1,2}, {3,5,4}, {0,3,4,1}, {1,4,5,2}, {2,5,3,0}, all outward.
  const auto ours = unit_cell(CellType::prism);
  std::vector<P> vtk(6);
  for (int i = 0; i < 6; ++i) vtk[i] = ours[prism_vtk_permutation[i]];
  const P top = centroid(vtk, {3, 4, 5});
  EXPECT_LT(dot(newell(vtk, {0, 1, 2}), sub(top, centroid(vtk, {0, 1, 2}))), 0.0);
  const std::vector<std::vector<int>> vtk_faces = {{0, 1, 2}, {3, 5, 4}, {0, 3, 4, 1}, {1, 4, 5, 2}, {2, 5, 3, 0}};
  const P cc = centroid(vtk, {0, 1, 2, 3, 4, 5});
  for (const auto& f : vtk_faces) EXPECT_GT(dot(newell(vtk, f), sub(centroid(vtk, f), cc)), 0.0);
  // And ours is the other convention: (0,1,2)'s normal points towards (3,4,5).
  EXPECT_GT(dot(newell(ours, {0, 1, 2}), sub(centroid(ours, {3, 4, 5}), centroid(ours, {0, 1, 2}))), 0.0);
}

// The one quad-split rule: the diagonal through the smallest node id, whatever the rotation of
// the node list, both triangles keeping the quad's orientation (each side once, in order).
TEST(QuadSplit, DiagonalThroughTheSmallestIdWhateverTheRotation) {
  const std::array<index_t, 4> base = {17, 5, 42, 9};
  std::set<std::set<index_t>> first;
  for (int r = 0; r < 4; ++r) {
    std::array<index_t, 4> q{};
    for (int k = 0; k < 4; ++k) q[k] = base[(k + r) % 4];
    const auto t = quad_split(std::span<const index_t, 4>(q));
    std::set<std::set<index_t>> tris;
    std::map<std::pair<index_t, index_t>, int> directed;
    for (const auto& tri : t) {
      tris.insert({q[tri[0]], q[tri[1]], q[tri[2]]});
      for (int k = 0; k < 3; ++k) ++directed[{q[tri[k]], q[tri[(k + 1) % 3]]}];
      EXPECT_EQ(q[tri[0]], 5u) << "rotation " << r;  // both triangles start at the smallest id
    }
    EXPECT_TRUE(tris.count({5, 42, 9}) && tris.count({5, 9, 17})) << "rotation " << r;  // diagonal 5-9
    for (int k = 0; k < 4; ++k) EXPECT_EQ((directed[{q[k], q[(k + 1) % 4]}]), 1) << "side " << k;
    EXPECT_EQ((directed[{5, 9}]), 1);  // the diagonal (5 and 9 are opposite), once each way
    EXPECT_EQ((directed[{9, 5}]), 1);
    if (r == 0) first = tris;
    EXPECT_EQ(tris, first);
  }
}

}  // namespace
}  // namespace nhmd
