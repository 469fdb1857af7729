// Legacy VTK (.vtk): round trips of every cell type (ASCII and binary, bit-exact coordinates and
// cell data), hand-written 4.2 and 5.1 files (CRLF, tabs, METADATA, FIELD data, vertices,
// pixel/voxel), and the wedge permutation pinned against a hand-computed VTK order.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "io/mesh_io.hpp"
#include "mesh/error.hpp"
#include "io_test_util.hpp"

namespace nhmd::test {
namespace {

MeshArrays with_cell_data(MeshArrays m) {
  m.cell_data["gmsh:physical"] = {1, 2, 3, -4, 5, 6, 7};
  m.cell_data["wide values"] = {0, std::int64_t{1} << 40, -(std::int64_t{1} << 35), 3, 4, 5,
                                std::numeric_limits<std::int64_t>::min() + 1};
  return m;
}

std::string to_vtk(const MeshArrays& m, bool binary) {
  std::ostringstream s;
  io::format_vtk(s, m, binary);
  return s.str();
}

TEST(VtkLegacy, RoundTripsEveryCellTypeBitExactly) {
  MeshArrays m = with_cell_data(one_cell_of_each_type());
  // Coordinates that need all 17 digits, a subnormal, a huge value and a negative zero.
  m.points[0] = {0.1 + 0.2, 1.0 / 3.0, -2.0 / 7.0};
  m.points[1][0] = 5e-324;
  m.points[2][1] = 1.7976931348623157e308;
  m.points[3][2] = -0.0;
  for (bool binary : {false, true}) {
    SCOPED_TRACE(binary ? "binary" : "ascii");
    const std::string text = to_vtk(m, binary);
    EXPECT_TRUE(text.starts_with("# vtk DataFile Version 4.2\n"));
    EXPECT_TRUE(same_mesh(io::parse_vtk(text, "rt.vtk"), m));
  }
}

TEST(VtkLegacy, RoundTripsAnEmptyMesh) {
  for (bool binary : {false, true}) EXPECT_TRUE(same_mesh(io::parse_vtk(to_vtk(MeshArrays{}, binary), "e.vtk"), MeshArrays{}));
}

TEST(VtkLegacy, WritesTheWedgeInVtkOrder) {
  MeshArrays m;
  for (int i = 0; i < 6; ++i) m.points.push_back({double(i), 0, 0});
  m.add_cell(CellType::prism, {0, 1, 2, 3, 4, 5});
  const std::string text = to_vtk(m, false);
  EXPECT_NE(text.find("\n6 0 2 1 3 5 4\n"), std::string::npos) << text;
  EXPECT_NE(text.find("CELL_TYPES 1\n13\n"), std::string::npos) << text;
}

TEST(VtkLegacy, WritesBigEndianBinary) {
  MeshArrays m;
  m.points = {{1.0, 2.0, 3.0}};
  const std::string text = to_vtk(m, true);
  const std::string head = "POINTS 1 double\n";
  const auto at = text.find(head);
  ASSERT_NE(at, std::string::npos);
  // 1.0 as a big-endian IEEE double: 3F F0 00 .. 00.
  EXPECT_EQ(static_cast<unsigned char>(text[at + head.size()]), 0x3F);
  EXPECT_EQ(static_cast<unsigned char>(text[at + head.size() + 1]), 0xF0);
}

// A 4.2 file as other writers make it: CRLF, tabs, trailing blanks, float points, a title,
// vertex cells (dropped with their cell data), pixel and voxel (converted), point data,
// LOOKUP_TABLE lines, a FIELD with an int array and a float array.
TEST(VtkLegacy, ReadsAHandWritten42File) {
  const std::string f =
      "# vtk DataFile Version 4.2\r\n"
      "made by hand  \r\n"
      "ASCII\r\n"
      "DATASET\tUNSTRUCTURED_GRID\r\n"
      "POINTS 8 float\r\n"
      "0 0 0\t1 0 0  \r\n0 1 0 1 1 0\r\n0 0 1 1 0 1 0 1 1 1 1 1\r\n"
      "CELLS 5 32\r\n"
      "1 7\r\n"
      "8 0 1 2 3 4 5 6 7\r\n"
      "4 0 1 2 3\r\n"
      "6 0 1 2 4 5 6\r\n"
      "8 0 1 3 2 4 5 7 6 \r\n"
      "CELL_TYPES 5\r\n1\r\n11\r\n8\r\n13\r\n12\r\n"
      "CELL_DATA 5\r\n"
      "SCALARS tag int\r\nLOOKUP_TABLE default\r\n10 11 12 13 14\r\n"
      "SCALARS weight double 1\r\nLOOKUP_TABLE default\r\n0.5 0.5 0.5 0.5 0.5\r\n"
      "FIELD FieldData 2\r\nregion 1 5 long\r\n-1 -2 -3 -4 -5\r\nmass 1 5 float\r\n1 2 3 4 5\r\n"
      "POINT_DATA 8\r\nVECTORS v float\r\n1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1\r\n";
  const MeshArrays m = io::parse_vtk(f, "hand.vtk");
  ASSERT_EQ(m.num_points(), 8u);
  ASSERT_EQ(m.num_cells(), 4u);  // the vertex is dropped
  EXPECT_EQ(m.cell_types, (std::vector<CellType>{CellType::hexahedron, CellType::quadrilateral, CellType::prism,
                                                 CellType::hexahedron}));
  // The voxel and the hexahedron describe the same cube.
  EXPECT_EQ(std::vector<index_t>(m.cell(0).begin(), m.cell(0).end()), (std::vector<index_t>{0, 1, 3, 2, 4, 5, 7, 6}));
  EXPECT_EQ(std::vector<index_t>(m.cell(3).begin(), m.cell(3).end()), (std::vector<index_t>{0, 1, 3, 2, 4, 5, 7, 6}));
  EXPECT_GT(signed_volume(m, 0), 0);
  // Pixel (0 1 2 3) -> quad (0 1 3 2); VTK wedge (0 1 2 4 5 6) -> prism (0 2 1 4 6 5).
  EXPECT_EQ(std::vector<index_t>(m.cell(1).begin(), m.cell(1).end()), (std::vector<index_t>{0, 1, 3, 2}));
  EXPECT_EQ(std::vector<index_t>(m.cell(2).begin(), m.cell(2).end()), (std::vector<index_t>{0, 2, 1, 4, 6, 5}));
  ASSERT_EQ(m.cell_data.size(), 2u);
  EXPECT_EQ(m.cell_data.at("tag"), (std::vector<std::int64_t>{11, 12, 13, 14}));
  EXPECT_EQ(m.cell_data.at("region"), (std::vector<std::int64_t>{-2, -3, -4, -5}));
}

// Version 5.1 as VTK 9 writes it: CELLS <offsets> <connectivity>, OFFSETS/CONNECTIVITY arrays
// of vtktypeint64, METADATA blocks after arrays.
TEST(VtkLegacy, ReadsAHandWritten51AsciiFile) {
  const std::string f =
      "# vtk DataFile Version 5.1\n"
      "vtk output\n"
      "ASCII\n"
      "DATASET UNSTRUCTURED_GRID\n"
      "FIELD FieldData 1\nTIME 1 1 double\n0.25\n"
      "POINTS 6 double\n"
      "0 0 0 1 0 0 0 1 0\n0 0 1 1 0 1 0 1 1\n"
      "METADATA\nINFORMATION 2\nNAME L2_NORM_RANGE LOCATION vtkDataArray\nDATA 2 0 1.73205\n"
      "NAME L2_NORM_FINITE_RANGE LOCATION vtkDataArray\nDATA 2 0 1.73205\n\n"
      "CELLS 3 10\n"
      "OFFSETS vtktypeint64\n0 6 10\n"
      "CONNECTIVITY vtktypeint64\n0 2 1 3 5 4\n0 1 2 3\n"
      "CELL_TYPES 2\n13\n10\n\n"
      "CELL_DATA 2\n"
      "SCALARS gmsh:physical vtktypeint64 1\nLOOKUP_TABLE default\n7 8\n";
  const MeshArrays m = io::parse_vtk(f, "v51.vtk");
  ASSERT_EQ(m.num_cells(), 2u);
  EXPECT_EQ(m.cell_types[0], CellType::prism);
  EXPECT_EQ(std::vector<index_t>(m.cell(0).begin(), m.cell(0).end()), (std::vector<index_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_GT(signed_volume(m, 0), 0);
  EXPECT_GT(signed_volume(m, 1), 0);
  EXPECT_EQ(m.cell_data.at("gmsh:physical"), (std::vector<std::int64_t>{7, 8}));
}

template <class T>
void be(std::string& s, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  std::reverse(b, b + sizeof(T));
  s.append(b, sizeof(T));
}

TEST(VtkLegacy, ReadsAHandWritten51BinaryFile) {
  std::string f = "# vtk DataFile Version 5.1\nvtk output\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n";
  const float pts[12] = {0, 0, 0, 1.5f, 0, 0, 0, 1.25f, 0, 0, 0, 0.75f};
  for (float x : pts) be(f, x);
  f += "\nCELLS 3 7\nOFFSETS vtktypeint64\n";
  for (std::int64_t o : {0, 4, 7}) be(f, o);
  f += "\nCONNECTIVITY vtktypeint64\n";
  for (std::int64_t v : {0, 1, 2, 3, 0, 1, 2}) be(f, v);
  f += "\nCELL_TYPES 2\n";
  for (std::int32_t t : {10, 5}) be(f, t);
  f += "\nCELL_DATA 2\nSCALARS ref short 1\nLOOKUP_TABLE default\n";
  for (std::int16_t r : {-3, 300}) be(f, r);
  f += "\n";
  const MeshArrays m = io::parse_vtk(f, "b51.vtk");
  ASSERT_EQ(m.num_points(), 4u);
  EXPECT_EQ(m.points[1][0], 1.5);
  EXPECT_EQ(m.points[3][2], 0.75);
  EXPECT_EQ(m.cell_types, (std::vector<CellType>{CellType::tetrahedron, CellType::triangle}));
  EXPECT_EQ(m.cell_data.at("ref"), (std::vector<std::int64_t>{-3, 300}));
}

TEST(VtkLegacy, RejectsNonLinearCellsNamingTheLineAndType) {
  const std::string f =
      "# vtk DataFile Version 4.2\nq\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 6 double\n"
      "0 0 0 1 0 0 0 1 0 .5 0 0 .5 .5 0 0 .5 0\nCELLS 1 7\n6 0 1 2 3 4 5\nCELL_TYPES 1\n22\n";
  try {
    (void)io::parse_vtk(f, "quad.vtk");
    FAIL() << "accepted a quadratic triangle";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("quad.vtk:10:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("VTK cell type 22 (quadratic triangle)"), std::string::npos) << e.what();
  }
}

TEST(VtkLegacy, ConvertsBetweenVtkAndVtuThroughTheCli) {
  TempDir tmp;
  const MeshArrays m = with_cell_data(one_cell_of_each_type());
  io::write_mesh(tmp.file("a.vtk"), m, {.binary = true});
  for (const auto& [in, out, flag] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"a.vtk", "b.vtu", ""}, {"b.vtu", "c.vtu", "--binary"}, {"c.vtu", "d.vtk", ""}}) {
    const auto r = run_command(fmt::format("{} convert {} {} {} 2>&1", NHMD_CLI, shell_quote(tmp.file(in)),
                                           shell_quote(tmp.file(out)), flag));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  EXPECT_TRUE(same_mesh(io::read_mesh(tmp.file("d.vtk")), m));
}

}  // namespace
}  // namespace nhmd::test
