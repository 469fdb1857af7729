// The file's own numbering (MeshArrays::file_ids, mesh/file_ids.hpp), as the readers keep it:
// Gmsh node and element tags (sparse, unordered; 2.2 and 4.1, ASCII and binary), MEDIT's
// 1-based index per keyword section, VTK's 0-based ids (which skip the dropped vertex cells),
// OBJ's 1-based vertices, OFF/PLY/STL face numbers; compact storage (runs, a vector only for
// arbitrary tags); which writers keep it (MSH keeps the tags; the others' numbering is their
// positions); that it survives NHMD's sort by type through input_cell; that a mesh changed in
// size since it was read falls back to positions.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <sstream>

#include "io/mesh_io.hpp"
#include "io/surface_common.hpp"
#include "mesh/nhmd.hpp"
#include "support/file_ids_cases.hpp"
#include "support/files.hpp"

namespace nhmd::test {
namespace {

const std::vector<std::int64_t> msh_nodes = {1003, 1001, 1007, 1002, 1005, 1020, 1011, 1004, 1030, 1006, 1008, 1009};
const std::vector<std::int64_t> msh_cells = {507, 502, 511};

std::vector<std::int64_t> node_ids(const MeshArrays& m) {
  std::vector<std::int64_t> v;
  for (std::size_t i = 0; i < m.num_points(); ++i) v.push_back(m.node_file_id(i));
  return v;
}
std::vector<std::int64_t> cell_ids(const MeshArrays& m) {
  std::vector<std::int64_t> v;
  for (std::size_t c = 0; c < m.num_cells(); ++c) v.push_back(m.cell_file_id(c));
  return v;
}

std::string msh(const MeshArrays& m, const std::string& version, bool binary) {
  std::ostringstream s;
  io::format_msh(s, m, version, binary);
  return s.str();
}

TEST(FileIds, MshKeepsSparseUnorderedNodeAndElementTags) {
  for (const char* text : {file_ids::msh41, file_ids::msh22}) {
    const MeshArrays m = io::parse_msh(text, "ids.msh");
    EXPECT_EQ(node_ids(m), msh_nodes);
    EXPECT_EQ(cell_ids(m), msh_cells);
    EXPECT_EQ(m.cell_name(1), "element 502 (position 1)");
    EXPECT_EQ(m.typed_cell_name(1), "tetra element 502 (position 1)");
    EXPECT_EQ(m.node_name(8), "node 1030 (position 8)");
    EXPECT_EQ(m.node_list({1, 8}), "1001 1030 (positions 1 8)");
    EXPECT_NE(m.numbering_line().find("Gmsh element tags"), std::string::npos) << m.numbering_line();
    EXPECT_NE(m.numbering_line().find("Gmsh node tags"), std::string::npos) << m.numbering_line();
    EXPECT_FALSE(m.file_ids.nodes.ids.empty());  // arbitrary tags: a vector
  }
}

TEST(FileIds, MshTagsSurviveEveryVersionAndEncoding) {
  MeshArrays m = io::parse_msh(file_ids::msh41, "ids.msh");
  for (const char* version : {"2.2", "4.1"})
    for (bool binary : {false, true}) {
      SCOPED_TRACE(fmt::format("{} {}", version, binary ? "binary" : "ascii"));
      const MeshArrays r = io::parse_msh(msh(m, version, binary), "again.msh");
      EXPECT_EQ(node_ids(r), msh_nodes);
      EXPECT_EQ(cell_ids(r), msh_cells);
      EXPECT_EQ(r.connectivity, m.connectivity);
      EXPECT_EQ(r.points, m.points);
      m = r;  // chain: 2.2 ascii -> 2.2 binary -> 4.1 ascii -> 4.1 binary
    }
}

TEST(FileIds, MshWriterKeepsTagsOfElementDataToo) {
  MeshArrays m = io::parse_msh(file_ids::msh41, "ids.msh");
  m.cell_data["origin"] = {0, 2, 3};
  const std::string text = msh(m, "4.1", false);
  EXPECT_NE(text.find("\n502 1005 1011 1020 1004\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n502 2\n"), std::string::npos) << text;  // $ElementData entry of element 502
  const MeshArrays r = io::parse_msh(text, "again.msh");
  EXPECT_EQ(r.cell_data.at("origin"), (std::vector<std::int64_t>{0, 2, 3}));
}

TEST(FileIds, MshTagsThatAreAnOffsetAreStoredAsOneRun) {
  MeshArrays m = io::parse_msh(file_ids::msh41, "ids.msh");
  m.file_ids = {};  // made in memory: the writer numbers 1..N
  const std::string text = msh(m, "4.1", false);
  const MeshArrays r = io::parse_msh(text, "plain.msh");
  EXPECT_TRUE(r.file_ids.nodes.ids.empty());
  EXPECT_TRUE(r.file_ids.cells.ids.empty());
  ASSERT_EQ(r.file_ids.cells.runs.size(), 1u);
  EXPECT_EQ(r.cell_name(1), "element 2 (position 1)");
  EXPECT_EQ(r.node_name(0), "node 1 (position 0)");
}

TEST(FileIds, MeditNumbersPerKeywordSection) {
  const MeshArrays m = io::parse_medit(file_ids::medit, "ids.mesh");
  EXPECT_EQ(m.cell_name(0), "Triangles 1 (position 0)");
  EXPECT_EQ(m.cell_name(1), "Tetrahedra 1 (position 1)");
  EXPECT_EQ(m.cell_name(2), "Tetrahedra 2 (position 2)");
  EXPECT_EQ(m.cell_name(3), "Tetrahedra 3 (position 3)");
  EXPECT_EQ(cell_ids(m), (std::vector<std::int64_t>{1, 1, 2, 3}));
  EXPECT_EQ(m.node_name(8), "vertex 9 (position 8)");
  EXPECT_EQ(m.node_file_id(14), 15);
  EXPECT_TRUE(m.file_ids.cells.ids.empty());  // runs only
  // The writer groups by keyword in the same order: the numbers survive.
  std::ostringstream s;
  io::format_medit(s, m);
  const MeshArrays r = io::parse_medit(s.str(), "again.mesh");
  EXPECT_EQ(cell_ids(r), cell_ids(m));
  for (std::size_t c = 0; c < m.num_cells(); ++c) EXPECT_EQ(r.cell_name(c), m.cell_name(c));
  EXPECT_EQ(node_ids(r), node_ids(m));
}

TEST(FileIds, VtkIdsSkipTheDroppedVertexCell) {
  const MeshArrays m = io::parse_vtk(file_ids::vtk, "ids.vtk");
  ASSERT_EQ(m.num_cells(), 3u);
  EXPECT_EQ(cell_ids(m), (std::vector<std::int64_t>{1, 2, 3}));
  EXPECT_EQ(m.cell_name(1), "cell 2 (position 1)");
  EXPECT_EQ(m.node_name(8), "point 8");  // the id is the position
  EXPECT_TRUE(m.file_ids.cells.ids.empty());  // one run from 1
  // Written again there is no vertex cell: the ids are the positions.
  std::ostringstream s;
  io::format_vtk(s, m, false);
  const MeshArrays r = io::parse_vtk(s.str(), "again.vtk");
  EXPECT_EQ(r.cell_name(1), "cell 1");
  EXPECT_TRUE(r.file_ids.cells.is_position());
  std::ostringstream u;
  io::format_vtu(u, m, true);
  const MeshArrays x = io::parse_vtu(u.str(), "again.vtu");
  EXPECT_EQ(x.cell_name(2), "cell 2");
  EXPECT_EQ(x.node_name(3), "point 3");
  EXPECT_NE(x.numbering_line().find("VTU's 0-based cell ids"), std::string::npos) << x.numbering_line();
}

TEST(FileIds, SurfaceFormats) {
  // OBJ: vertices 1-based, faces and lines by the line of their statement; a pentagon's
  // triangles share its statement's line.
  const MeshArrays obj = io::surface::parse_obj(
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -0.5 0.5 0\n# comment\nf 1 2 3\nf 1 2 3 4 5\nl 1 3\n", "s.obj");
  ASSERT_EQ(obj.num_cells(), 5u);
  EXPECT_EQ(cell_ids(obj), (std::vector<std::int64_t>{7, 8, 8, 8, 9}));
  EXPECT_EQ(obj.node_name(2), "vertex 3 (position 2)");
  EXPECT_EQ(obj.cell_name(4), "statement at line 9 (position 4)");
  // OFF: 0-based vertices and faces; the pentagon's triangles share face 1.
  const MeshArrays off = io::surface::parse_off(
      "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n-0.5 0.5 0\n3 0 1 2\n5 0 1 2 3 4\n", "s.off");
  ASSERT_EQ(off.num_cells(), 4u);
  EXPECT_EQ(cell_ids(off), (std::vector<std::int64_t>{0, 1, 1, 1}));
  EXPECT_EQ(off.cell_name(2), "face 1 (position 2)");
  EXPECT_EQ(off.node_name(4), "vertex 4");
  // STL: facets 0-based; no vertex numbers, so nodes are positions and the line says so.
  const MeshArrays stl = io::surface::parse_stl(
      "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
      "facet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid s\n",
      "s.stl");
  EXPECT_EQ(stl.cell_name(1), "facet 1");
  EXPECT_EQ(stl.node_name(3), "node at position 3");
  EXPECT_NE(stl.numbering_line().find("STL has no vertex numbers"), std::string::npos) << stl.numbering_line();
  // PLY: 0-based.
  const MeshArrays ply = io::surface::parse_ply(
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
      "s.ply");
  EXPECT_EQ(ply.cell_name(0), "face 0");
  EXPECT_EQ(ply.node_name(2), "vertex 2");
}

TEST(FileIds, NhmdSortsCellsByTypeAndInputCellMapsBackToTheFileIds) {
  // Cells of mixed types in MSH order tet, triangle, tet: NHMD puts the tets first.
  const char* text = R"($MeshFormat
2.2 0 8
$EndMeshFormat
$Nodes
7
11 0 0 0
12 1 0 0
13 0 1 0
14 0 0 1
15 0 0 -1
16 5 0 0
17 5 1 0
$EndNodes
$Elements
3
91 4 2 0 1 11 12 13 14
72 2 2 0 1 16 17 12
83 4 2 0 1 11 13 12 15
$EndElements
)";
  const MeshArrays m = io::parse_msh(text, "mixed.msh");
  const Nhmd n(m);
  ASSERT_FALSE(n.input_order_is_identity());
  std::vector<std::int64_t> by_nhmd;
  for (std::size_t c = 0; c < n.num_cells(); ++c) by_nhmd.push_back(m.cell_file_id(n.input_cell(CellId(c))));
  EXPECT_EQ(by_nhmd, (std::vector<std::int64_t>{91, 83, 72}));
}

TEST(FileIds, AMeshChangedSinceItWasReadUsesPositionsAndSaysSo) {
  MeshArrays m = io::parse_msh(file_ids::msh41, "ids.msh");
  m.add_cell(CellType::tetrahedron, {0, 1, 2, 3});
  EXPECT_EQ(m.cell_name(1), "cell at position 1");
  EXPECT_EQ(m.node_name(8), "node 1030 (position 8)");  // the nodes did not change
  MeshArrays made;
  made.points = m.points;
  made.add_cell(CellType::tetrahedron, {0, 1, 2, 3});
  EXPECT_EQ(made.typed_cell_name(0), "tetra at position 0");
  EXPECT_EQ(made.node_name(1), "node at position 1");
  EXPECT_NE(made.numbering_line().find("not read from a file"), std::string::npos) << made.numbering_line();
}

TEST(FileIds, NumberingIsCompact) {
  std::vector<std::int64_t> ids(1000);
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = 5000 + static_cast<std::int64_t>(i);
  Numbering a = Numbering::from_ids("node", ids);
  EXPECT_TRUE(a.ids.empty());
  EXPECT_EQ(a.runs.size(), 1u);
  EXPECT_EQ(a.id(999), 5999);
  ids[500] = 1;  // one stretch broken: three runs, still no vector
  Numbering b = Numbering::from_ids("node", ids);
  EXPECT_TRUE(b.ids.empty());
  EXPECT_EQ(b.runs.size(), 3u);
  EXPECT_EQ(b.id(499), 5499);
  EXPECT_EQ(b.id(500), 1);
  EXPECT_EQ(b.id(501), 5501);
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<std::int64_t>((i * 7919) % 1000) + 1;
  Numbering c = Numbering::from_ids("node", ids);
  EXPECT_EQ(c.ids, ids);
  EXPECT_EQ(c.id(3), ids[3]);
}

}  // namespace
}  // namespace nhmd::test
