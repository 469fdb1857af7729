// Exodus II (src/io/exodus.cpp): files written by meshio (data/exodus/make.py) read with
// Exodus's node orders pinned (the side tables of the Exodus element-types document face
// outward on the file's cells, and nhmd finds each 3D cell of positive volume); nhmd's own
// files read back by independent readers (ncdump's netCDF dimensions, meshio); round trips
// Exodus <-> MSH/VTU keep cells, coordinates bit for bit, blocks, side and node sets and
// arrays; bad files are refused with the file and the place named, and writing nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "io/io_test_util.hpp"
#include "support/input_error.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"

namespace nhmd {
namespace {

using test::TempDir;

std::string data(const std::string& name) { return std::string(NHMD_SOURCE_DIR) + "/data/exodus/" + name; }

// The value of netCDF dimension `dim` in `ncdump -h`'s header of `file` (-1 if absent).
long ncdump_dimension(const std::string& file, const std::string& dim) {
  const auto r = test::run_command("ncdump -h " + test::shell_quote(file) + " 2>&1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const std::string key = "\t" + dim + " = ";
  const auto at = r.output.find(key);
  if (at == std::string::npos) return -1;
  return std::stol(r.output.substr(at + key.size()));
}

TEST(Exodus, MeshioFileReadWithExodusNodeOrders) {
  // one-of-each.exo: meshio wrote each cell in Exodus order with the coordinates of the
  // element-types document (make.py asserts its side tables face outward on them).
  const MeshArrays m = io::read_mesh(data("one-of-each.exo"));
  ASSERT_EQ(m.num_cells(), 7u);
  ASSERT_EQ(m.num_points(), 32u);
  const std::array<CellType, 7> want = {CellType::hexahedron,    CellType::prism,    CellType::pyramid,
                                        CellType::tetrahedron,   CellType::quadrilateral, CellType::triangle,
                                        CellType::line};
  for (std::size_t c = 0; c < 7; ++c) {
    EXPECT_EQ(m.cell_types[c], want[c]) << c;
    if (descriptor(m.cell_types[c]).dimension == 3) {
      EXPECT_GT(test::signed_volume(m, c), 0.0) << name(m.cell_types[c]) << ": Exodus order read as inverted";
    }
  }
  // The 2D cells: counter-clockwise seen from +z, as Exodus draws them.
  for (std::size_t c : {std::size_t(4), std::size_t(5)}) {
    const auto n = m.cell(c);
    const auto& a = m.points[n[0]];
    const auto& b = m.points[n[1]];
    const auto& d = m.points[n[2]];
    EXPECT_GT((b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]), 0.0) << c;
  }
  // meshio numbers its blocks 0..6 and its node set 0; its nodal variable is the last step's.
  ASSERT_TRUE(m.cell_data.count("exodus:block"));
  for (std::size_t c = 0; c < 7; ++c) EXPECT_EQ(m.cell_data.at("exodus:block")[c], std::int64_t(c));
  ASSERT_TRUE(m.point_data.count("temperature"));
  for (std::size_t i = 0; i < m.num_points(); ++i)
    EXPECT_EQ(m.point_data.at("temperature").values[i], 300.0 + m.points[i][0]);
  ASSERT_TRUE(m.point_data.count("exodus:node_set:0"));
  const auto& ns = m.point_data.at("exodus:node_set:0").values;
  for (std::size_t i = 0; i < ns.size(); ++i) EXPECT_EQ(ns[i], i < 4 ? 1.0 : 0.0) << i;
  // The side set (id 7) added by make.py: side 6 of element 1, side 5 of element 2.
  ASSERT_TRUE(m.cell_data.count("exodus:side_set:7"));
  const auto& ss = m.cell_data.at("exodus:side_set:7");
  EXPECT_EQ(ss[0], std::int64_t(1) << 5);
  EXPECT_EQ(ss[1], std::int64_t(1) << 4);
  for (std::size_t c = 2; c < 7; ++c) EXPECT_EQ(ss[c], 0) << c;
}

// Exodus's sides of a hex (side s = row s-1, 1-based local nodes, from the element-types
// document) and, in the box [0,4]^3, the plane each side of a boundary cell lies on (axis, value).
const int kHexSides[6][4] = {{1, 2, 6, 5}, {2, 3, 7, 6}, {3, 4, 8, 7}, {1, 5, 8, 4}, {1, 4, 3, 2}, {5, 6, 7, 8}};
const std::map<int, std::pair<int, double>> kSidePlane = {{1, {1, 0.0}}, {2, {0, 4.0}}, {3, {1, 4.0}},
                                                          {4, {0, 0.0}}, {5, {2, 0.0}}, {6, {2, 4.0}}};

TEST(Exodus, MessagesUseExodusNumbers) {
  // No number maps in meshio's file: Exodus's 1-based numbers, elements in block order.
  const MeshArrays m = io::read_mesh(data("one-of-each.exo"));
  EXPECT_EQ(m.cell_name(2), "element 3 (position 2)");
  EXPECT_EQ(m.node_name(0), "node 1 (position 0)");
  TempDir d;  // CGNS: the file's element ids (tetgen_to_cgns numbers its edges first)
  const MeshArrays c = io::read_mesh(std::string(NHMD_SOURCE_DIR) + "/data/cgns/tetgen-cube.cgns");
  EXPECT_EQ(c.cell_name(0), "element 1 (position 0)");
  EXPECT_EQ(c.cell_file_id(c.num_cells() - 1), static_cast<std::int64_t>(c.num_cells()));
}

TEST(Exodus, HexBoxSideSetsCoverTheBoundaryFaces) {
  const MeshArrays m = io::read_mesh(data("hex-box.exo"));
  ASSERT_EQ(m.num_cells(), 1728u);
  // The Exodus hex side table applied to nhmd's cell: its nodes must lie on the plane of the
  // side, which is what a reader with the wrong node order would miss.
  std::size_t faces = 0;
  for (int sid = 1; sid <= 6; ++sid) {
    const auto& mask = m.cell_data.at("exodus:side_set:" + std::to_string(sid));
    for (std::size_t c = 0; c < m.num_cells(); ++c)
      for (int s = 1; s <= 6; ++s)
        if ((mask[c] >> (s - 1)) & 1) {
          ++faces;
          const auto [axis, value] = kSidePlane.at(s);
          for (int k : kHexSides[s - 1]) EXPECT_EQ(m.points[m.cell(c)[k - 1]][axis], value) << "set " << sid << " cell " << c;
        }
  }
  EXPECT_EQ(faces, 6u * 144u);
}

// A mesh with every kind of data the Exodus writer carries.
MeshArrays decorated() {
  MeshArrays m = test::one_cell_of_each_type();
  auto& block = m.cell_data["exodus:block"];
  for (std::size_t c = 0; c < m.num_cells(); ++c) block.push_back(static_cast<std::int64_t>(10 + c));
  m.cell_data["exodus:side_set:3"] = {0b100001, 0, 0b10000, 0, 0, 0b100, 0};
  m.cell_data["origin"] = {0, 1, 2, 3, 0, 2, 3};
  DataArray field;
  field.components = 2;
  for (std::size_t c = 0; c < m.num_cells(); ++c) field.values.insert(field.values.end(), {0.5 * c, -1.25 * c});
  m.cell_fields["stress"] = field;
  DataArray t;
  for (std::size_t i = 0; i < m.num_points(); ++i) t.values.push_back(0.1 * static_cast<double>(i) + 1e-3);
  m.point_data["temperature"] = t;
  DataArray ns;
  ns.values.assign(m.num_points(), 0.0);
  ns.values[3] = ns.values[17] = 1.0;
  m.point_data["exodus:node_set:5"] = ns;
  return m;
}

TEST(Exodus, RoundTripKeepsCellsCoordinatesBlocksSetsAndArrays) {
  TempDir d;
  const MeshArrays m = decorated();
  io::write_mesh(d / "a.exo", m);
  const MeshArrays r = io::read_mesh(d / "a.exo");
  // Blocks 10..16 in ascending order, one cell each: the file order is the input order.
  ASSERT_EQ(r.num_cells(), m.num_cells());
  EXPECT_EQ(r.points, m.points);  // bit for bit
  EXPECT_EQ(r.cell_types, m.cell_types);
  EXPECT_EQ(r.connectivity, m.connectivity);
  EXPECT_EQ(r.cell_data.at("exodus:block"), m.cell_data.at("exodus:block"));
  EXPECT_EQ(r.cell_data.at("exodus:side_set:3"), m.cell_data.at("exodus:side_set:3"));
  EXPECT_EQ(r.cell_data.at("origin"), m.cell_data.at("origin"));  // integral: integer cell data
  EXPECT_EQ(r.point_data.at("temperature").values, m.point_data.at("temperature").values);
  EXPECT_EQ(r.point_data.at("exodus:node_set:5").values, m.point_data.at("exodus:node_set:5").values);
  // A 2-component field comes back as two variables (Exodus has no components).
  ASSERT_TRUE(r.cell_fields.count("stress_1"));
  for (std::size_t c = 0; c < m.num_cells(); ++c)
    EXPECT_EQ(r.cell_fields.at("stress_1").values[c], -1.25 * static_cast<double>(c));
  // 0.5 c is not integral for odd c: a real field, not integer cell data.
  ASSERT_TRUE(r.cell_fields.count("stress_0"));
  for (std::size_t c = 0; c < m.num_cells(); ++c)
    EXPECT_EQ(r.cell_fields.at("stress_0").values[c], 0.5 * static_cast<double>(c));
}

TEST(Exodus, FilesNhmdWritesAreReadByNetcdfAndMeshio) {
  TempDir d;
  const MeshArrays m = decorated();
  io::write_mesh(d / "a.exo", m);
  EXPECT_EQ(ncdump_dimension(d / "a.exo", "num_nodes"), 32);
  EXPECT_EQ(ncdump_dimension(d / "a.exo", "num_elem"), 7);
  EXPECT_EQ(ncdump_dimension(d / "a.exo", "num_el_blk"), 7);
  EXPECT_EQ(ncdump_dimension(d / "a.exo", "num_side_sets"), 1);
  EXPECT_EQ(ncdump_dimension(d / "a.exo", "num_node_sets"), 1);
  EXPECT_EQ(ncdump_dimension(d / "a.exo", "num_side_ss1"), 4);  // the bits set in the masks: 2 + 1 + 1
  const test::MeshioReport rep = test::meshio_report(d / "a.exo");
  ASSERT_EQ(rep.exit_code, 0) << rep.output;
  EXPECT_EQ(rep.points, 32u);
  const auto counts = rep.counts();
  EXPECT_EQ(counts.at("hexahedron"), 1u);
  EXPECT_EQ(counts.at("pyramid"), 1u);
  EXPECT_EQ(counts.at("wedge"), 1u);
  EXPECT_EQ(counts.at("quad"), 1u);
  EXPECT_EQ(counts.at("triangle"), 1u);
  EXPECT_EQ(counts.at("line"), 1u);
  EXPECT_EQ(counts.at("tetra"), 1u);
}

TEST(Exodus, RoundTripsThroughMshAndVtuKeepTheMesh) {
  TempDir d;
  const MeshArrays box = io::read_mesh(data("hex-box.exo"));
  for (const std::string ext : {"msh", "vtu"}) {
    io::write_mesh(d / ("b." + ext), box);
    const MeshArrays mid = io::read_mesh(d / ("b." + ext));
    io::write_mesh(d / ("c" + ext + ".exo"), mid);
    const MeshArrays back = io::read_mesh(d / ("c" + ext + ".exo"));
    EXPECT_EQ(back.points, box.points) << ext;
    EXPECT_EQ(back.cell_types, box.cell_types) << ext;
    EXPECT_EQ(back.connectivity, box.connectivity) << ext;
    for (const auto& [name, v] : box.cell_data) {
      ASSERT_TRUE(back.cell_data.count(name)) << ext << " lost " << name;
      EXPECT_EQ(back.cell_data.at(name), v) << ext << " " << name;
    }
    for (const auto& [name, a] : box.point_data) {
      ASSERT_TRUE(back.point_data.count(name)) << ext << " lost " << name;
      EXPECT_EQ(back.point_data.at(name).values, a.values) << ext << " " << name;
    }
  }
}

TEST(Exodus, InsertionIntoAnExodusTargetKeepsItsBlocksAndSideSets) {
  // The corpus row exodus-hex-box-sphere through the CLI: a tet sphere into the hex box, written
  // to Exodus. The sphere is far from the box's boundary, so every boundary hex is kept and
  // each side set must still hold its 144 faces, on its plane; the target's block keeps its id
  // (0, meshio's), the tool and the fillers get blocks of their own; origin is an element
  // variable that reads back as integers.
  TempDir d;
  const std::string tool = std::string(NHMD_SOURCE_DIR) + "/corpus/gmsh/tet-sphere.msh";
  const auto r = test::run_command(std::string(NHMD_CLI) + " insert " + test::shell_quote(data("hex-box.exo")) + " " +
                                   test::shell_quote(tool) + " -o " + test::shell_quote(d / "out.exo") + " --quiet 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const MeshArrays m = io::read_mesh(d / "out.exo");
  ASSERT_TRUE(m.cell_data.count("origin"));
  ASSERT_TRUE(m.cell_data.count("exodus:block"));
  const auto& origin = m.cell_data.at("origin");
  const auto& block = m.cell_data.at("exodus:block");
  std::map<std::int64_t, std::set<std::int64_t>> blocks_of_origin;
  for (std::size_t c = 0; c < m.num_cells(); ++c) blocks_of_origin[origin[c] == 1 ? 0 : origin[c]].insert(block[c]);
  ASSERT_TRUE(blocks_of_origin.count(0) && blocks_of_origin.count(2) && blocks_of_origin.count(3));
  EXPECT_EQ(blocks_of_origin.at(0), std::set<std::int64_t>{0});
  for (std::int64_t o : {2, 3})
    for (std::int64_t b : blocks_of_origin.at(o)) EXPECT_NE(b, 0) << "origin " << o << " shares the target's block";
  for (int sid = 1; sid <= 6; ++sid) {
    const auto& mask = m.cell_data.at("exodus:side_set:" + std::to_string(sid));
    std::size_t faces = 0;
    for (std::size_t c = 0; c < m.num_cells(); ++c)
      for (int s = 1; s <= 6; ++s)
        if ((mask[c] >> (s - 1)) & 1) {
          ++faces;
          ASSERT_EQ(m.cell_types[c], CellType::hexahedron);
          const auto [axis, value] = kSidePlane.at(s);
          for (int k : kHexSides[s - 1]) EXPECT_EQ(m.points[m.cell(c)[k - 1]][axis], value) << sid << " " << c;
        }
    EXPECT_EQ(faces, 144u) << "side set " << sid;
  }
}

TEST(Exodus, BadFilesAreRefusedNamingFileAndPlace) {
  TempDir d;
  auto refused = [&](const std::string& file, const std::string& part) {
    const std::string what = test::input_error_of([&] { (void)io::read_mesh(file); });
    EXPECT_NE(what, "") << file << " was read";
    EXPECT_NE(what.find(file), std::string::npos) << what;
    EXPECT_NE(what.find(part), std::string::npos) << what;
  };
  test::write_text_file(d / "text.exo", "not a netCDF file\n");
  refused(d / "text.exo", "not an Exodus II file");
  // Truncated: the first half of a valid file.
  io::write_mesh(d / "ok.exo", decorated());
  const std::string bytes = test::read_text_file(d / "ok.exo");
  test::write_text_file(d / "half.exo", bytes.substr(0, bytes.size() / 2));
  refused(d / "half.exo", "half.exo");
  // A node out of range, a higher-order block, a side out of range: edited with netCDF4.
  const std::string py = std::string(test::meshio_python) + " -c " +
                         test::shell_quote(
                             "import shutil, sys, netCDF4, meshio, numpy\n"
                             "src, kind, out = sys.argv[1:4]\n"
                             "if kind == 'order':\n"
                             "    meshio.write(out, meshio.Mesh(numpy.random.default_rng(1).random((20, 3)),\n"
                             "                                  [('hexahedron20', numpy.array([list(range(20))]))]))\n"
                             "    sys.exit(0)\n"
                             "shutil.copy(src, out)\n"
                             "with netCDF4.Dataset(out, 'a') as nc:\n"
                             "    if kind == 'node': nc['connect1'][0, 0] = 99999\n"
                             "    if kind == 'suffix': nc['connect1'].elem_type = 'HEX20'\n"
                             "    if kind == 'side': nc['side_ss1'][0] = 9\n");
  for (const auto& [kind, part] : std::map<std::string, std::string>{{"node", "node 99999 is out of range"},
                                                                      {"order", "higher-order"},
                                                                      {"suffix", "names 20 nodes, the block has 8"},
                                                                      {"side", "has sides 1..6, not 9"}}) {
    const auto r = test::run_command(py + " " + test::shell_quote(data("hex-box.exo")) + " " + kind + " " +
                                     test::shell_quote(d / (kind + ".exo")) + " 2>&1");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    refused(d / (kind + ".exo"), part);
  }
}

TEST(Exodus, AFailedWriteLeavesNothing) {
  TempDir d;
  MeshArrays m = decorated();
  m.point_data["a_name_far_longer_than_exodus_allows_in_a_file"] = m.point_data.at("temperature");
  EXPECT_THROW(io::write_mesh(d / "x.exo", m), UsageError);
  // Nothing at all is left in the folder: neither the file nor its temporary.
  EXPECT_TRUE(std::filesystem::is_empty(d.path())) << "a failed write left " << d.path();
}

}  // namespace
}  // namespace nhmd
