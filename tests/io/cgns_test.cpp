// CGNS (src/io/cgns.cpp): a file written by CGNS's own tetgen_to_cgns (data/cgns/make.sh)
// read; nhmd's files checked by cgnscheck and converted by cgns_to_vtk (CGNS's converter, which
// knows CGNS's node orders; its VTK output, read back, must hold every cell with positive volume:
// that pins the orders); round trips CGNS <-> MSH/VTU keep cells, coordinates bit for bit,
// boundary conditions and arrays; structured zones read as hexes; bad files refused naming the
// file and the place.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <array>
#include <map>
#include <vector>
#include <string>

#include "io/io_test_util.hpp"
#include "support/input_error.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"

namespace nhmd {
namespace {

using test::TempDir;

std::string data(const std::string& name) { return std::string(NHMD_SOURCE_DIR) + "/data/cgns/" + name; }

TEST(Cgns, TetgenToCgnsFileIsRead) {
  const MeshArrays m = io::read_mesh(data("tetgen-cube.cgns"));
  const auto counts = m.count_by_type();
  EXPECT_EQ(m.num_points(), 75u);
  EXPECT_EQ(counts[static_cast<int>(CellType::tetrahedron)], 153u);
  EXPECT_EQ(counts[static_cast<int>(CellType::triangle)], 144u);
  EXPECT_EQ(counts[static_cast<int>(CellType::line)], 48u);
  double volume = 0;
  for (std::size_t c = 0; c < m.num_cells(); ++c)
    if (m.cell_types[c] == CellType::tetrahedron) {
      const double v = test::signed_volume(m, c);
      EXPECT_GT(v, 0.0) << "tet " << c;
      volume += v;
    }
  EXPECT_NEAR(volume, 1.0, 1e-12);  // the unit cube
  EXPECT_EQ(m.cell_data.at("cgns:zone"), std::vector<std::int64_t>(m.num_cells(), 1));
}

// One cell of each type with a boundary condition on faces, one on vertices, and arrays.
MeshArrays decorated() {
  MeshArrays m = test::one_cell_of_each_type();
  m.cell_data["cgns:bc:wall"] = {0, 0, 0, 0, 20, 20, 0};  // BCWall on the quad and the triangle
  DataArray inflow;
  inflow.values.assign(m.num_points(), 0.0);
  inflow.values[2] = inflow.values[30] = 9.0;  // BCInflow
  m.point_data["cgns:bc:in"] = inflow;
  DataArray t;
  for (std::size_t i = 0; i < m.num_points(); ++i) t.values.push_back(0.1 * static_cast<double>(i) + 1e-3);
  m.point_data["temperature"] = t;
  m.cell_data["origin"] = {0, 1, 2, 3, 0, 2, 3};
  DataArray q;
  for (std::size_t c = 0; c < m.num_cells(); ++c) q.values.push_back(0.5 + static_cast<double>(c) / 3.0);
  m.cell_fields["quality"] = q;
  return m;
}

TEST(Cgns, RoundTripKeepsCellsCoordinatesBoundaryConditionsAndArrays) {
  TempDir d;
  const MeshArrays m = decorated();
  io::write_mesh(d / "a.cgns", m);
  const MeshArrays r = io::read_mesh(d / "a.cgns");
  // The 3D cells come first (the zone's cells, one MIXED section in their order), then the
  // others, each type in order.
  ASSERT_EQ(r.num_cells(), m.num_cells());
  EXPECT_EQ(r.points, m.points);
  EXPECT_EQ(r.cell_types, m.cell_types);  // one_cell_of_each_type lists the 3D cells first
  EXPECT_EQ(r.connectivity, m.connectivity);
  EXPECT_EQ(r.cell_data.at("cgns:bc:wall"), m.cell_data.at("cgns:bc:wall"));
  EXPECT_EQ(r.point_data.at("cgns:bc:in").values, m.point_data.at("cgns:bc:in").values);
  EXPECT_EQ(r.point_data.at("temperature").values, m.point_data.at("temperature").values);
  // Cell-centred arrays live on the zone's cells (the 3D ones); the 2D and 1D cells read NaN,
  // so even the integer origin comes back as a real array.
  ASSERT_TRUE(r.cell_fields.count("origin"));
  for (std::size_t c = 0; c < 4; ++c) EXPECT_EQ(r.cell_fields.at("origin").values[c], double(m.cell_data.at("origin")[c]));
  for (std::size_t c = 4; c < 7; ++c) EXPECT_TRUE(std::isnan(r.cell_fields.at("origin").values[c]));
  for (std::size_t c = 0; c < 4; ++c) EXPECT_EQ(r.cell_fields.at("quality").values[c], m.cell_fields.at("quality").values[c]);
}

TEST(Cgns, CgnsOwnToolsReadNhmdsFilesWithTheSameOrders) {
  TempDir d;
  MeshArrays m = test::one_cell_of_each_type();
  io::write_mesh(d / "a.cgns", m);
  const auto check = test::run_command("cgnscheck " + test::shell_quote(d / "a.cgns") + " 2>&1");
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_EQ(check.output.find("ERROR"), std::string::npos) << check.output;
  // cgns_to_vtk writes one legacy VTK file per zone, in VTK's own orders (it permutes CGNS's
  // PENTA_6 into VTK's wedge itself); nhmd reads VTK with its own, tested, wedge permutation.
  const auto conv = test::run_command("cd " + test::shell_quote(d.path().string()) + " && cgns_to_vtk -a a.cgns 2>&1");
  ASSERT_EQ(conv.exit_code, 0) << conv.output;
  std::string vtk;
  for (const auto& e : std::filesystem::directory_iterator(d.path()))
    if (e.path().extension() == ".vtk") vtk = e.path().string();
  ASSERT_FALSE(vtk.empty()) << conv.output;
  // cgns_to_vtk writes the zone's cells (those of the base's cell dimension, here the four 3D
  // ones). It copies PENTA_6 to VTK_WEDGE without VTK's wedge permutation (cgns_to_vtk.c,
  // CGNS 3.4), so our positive prism reads back inverted through it: a known fault of the
  // converter, pinned here so that a fixed converter shows up; the other three types agree.
  const MeshArrays v = io::read_mesh(vtk);
  ASSERT_EQ(v.num_cells(), 4u);
  for (std::size_t c = 0; c < v.num_cells(); ++c) {
    EXPECT_EQ(v.cell_types[c], m.cell_types[c]);
    if (v.cell_types[c] == CellType::prism) {
      EXPECT_LT(test::signed_volume(v, c), 0.0) << "cgns_to_vtk now permutes PENTA_6: update the README";
    } else {
      EXPECT_GT(test::signed_volume(v, c), 0.0) << name(v.cell_types[c]) << " through cgns_to_vtk";
    }
  }
}

TEST(Cgns, NhmdsOrdersAreTheSidsOrders) {
  // The face tables of the CGNS SIDS (Elements_t, unstructured element numbering: 1-based
  // nodes, normals pointing out of the element), restated here from the standard, applied to
  // nhmd's positive reference cells: every face faces outward, so nhmd's order is CGNS's and
  // cgns.cpp writes and reads it unchanged.
  const std::map<CellType, std::vector<std::vector<int>>> sids = {
      {CellType::tetrahedron, {{1, 3, 2}, {1, 2, 4}, {2, 3, 4}, {3, 1, 4}}},
      {CellType::pyramid, {{1, 4, 3, 2}, {1, 2, 5}, {2, 3, 5}, {3, 4, 5}, {4, 1, 5}}},
      {CellType::prism, {{1, 2, 5, 4}, {2, 3, 6, 5}, {3, 1, 4, 6}, {1, 3, 2}, {4, 5, 6}}},
      {CellType::hexahedron, {{1, 4, 3, 2}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 4, 8, 7}, {1, 5, 8, 4}, {5, 6, 7, 8}}}};
  const MeshArrays m = test::one_cell_of_each_type();
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    auto it = sids.find(m.cell_types[c]);
    if (it == sids.end()) continue;
    const auto n = m.cell(c);
    std::array<double, 3> centre{0, 0, 0};
    for (index_t v : n)
      for (int d = 0; d < 3; ++d) centre[d] += m.points[v][d] / static_cast<double>(n.size());
    for (const auto& face : it->second) {
      const auto& a = m.points[n[face[0] - 1]];
      const auto& b = m.points[n[face[1] - 1]];
      const auto& p = m.points[n[face[2] - 1]];
      const std::array<double, 3> u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w{p[0] - a[0], p[1] - a[1], p[2] - a[2]};
      const std::array<double, 3> nrm{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
      const double out = nrm[0] * (a[0] - centre[0]) + nrm[1] * (a[1] - centre[1]) + nrm[2] * (a[2] - centre[2]);
      EXPECT_GT(out, 0.0) << name(m.cell_types[c]) << " face " << face[0] << face[1] << face[2];
    }
  }
}

TEST(Cgns, RoundTripsThroughMshAndVtuKeepTheMesh) {
  TempDir d;
  const MeshArrays cube = io::read_mesh(data("tetgen-cube.cgns"));
  for (const std::string ext : {"msh", "vtu"}) {
    io::write_mesh(d / ("b." + ext), cube);
    const MeshArrays mid = io::read_mesh(d / ("b." + ext));
    io::write_mesh(d / ("c" + ext + ".cgns"), mid);
    const MeshArrays back = io::read_mesh(d / ("c" + ext + ".cgns"));
    EXPECT_EQ(back.points, cube.points) << ext;
    // CGNS writes the top dimension first: tets, then triangles, then lines, as the file had
    // them in the other order (edges, triangles, tets): compare per type.
    for (CellType t : all_cell_types) {
      std::vector<std::vector<index_t>> a, b;
      for (std::size_t c = 0; c < cube.num_cells(); ++c)
        if (cube.cell_types[c] == t) a.emplace_back(cube.cell(c).begin(), cube.cell(c).end());
      for (std::size_t c = 0; c < back.num_cells(); ++c)
        if (back.cell_types[c] == t) b.emplace_back(back.cell(c).begin(), back.cell(c).end());
      EXPECT_EQ(a, b) << ext << " " << name(t);
    }
  }
}

TEST(Cgns, BoundaryConditionsAndArraysSurviveMshAndVtu) {
  // CGNS -> MSH/VTU -> CGNS: the BCs (cell data and a point array) and the arrays come back.
  TempDir d;
  io::write_mesh(d / "a.cgns", decorated());
  const MeshArrays a = io::read_mesh(d / "a.cgns");
  for (const std::string ext : {"msh", "vtu"}) {
    io::write_mesh(d / ("b." + ext), a);
    io::write_mesh(d / ("c" + ext + ".cgns"), io::read_mesh(d / ("b." + ext)));
    const MeshArrays back = io::read_mesh(d / ("c" + ext + ".cgns"));
    EXPECT_EQ(back.points, a.points) << ext;
    EXPECT_EQ(back.connectivity, a.connectivity) << ext;
    for (const auto& [k, v] : a.cell_data) {
      ASSERT_TRUE(back.cell_data.count(k)) << ext << " lost " << k;
      EXPECT_EQ(back.cell_data.at(k), v) << ext << " " << k;
    }
    for (const auto& [k, f] : a.point_data) {
      ASSERT_TRUE(back.point_data.count(k)) << ext << " lost " << k;
      EXPECT_EQ(back.point_data.at(k).values, f.values) << ext << " " << k;
    }
    for (const auto& [k, f] : a.cell_fields) {
      ASSERT_TRUE(back.cell_fields.count(k)) << ext << " lost " << k;
      for (std::size_t c = 0; c < 4; ++c) EXPECT_EQ(back.cell_fields.at(k).values[c], f.values[c]) << ext << " " << k;
    }
  }
}

TEST(Cgns, StructuredZoneIsReadAsHexes) {
  // Written with the CGNS library's own Python-free path: cgnsconvert is not a writer, so the
  // test writes a structured zone through a tiny C program compiled here against libcgns.
  TempDir d;
  test::write_text_file(d / "s.c",
                        "#include <cgnslib.h>\n"
                        "int main(int c, char** v) {\n"
                        "  int fn, B, Z, C; cgsize_t size[9] = {3, 2, 2, 2, 1, 1, 0, 0, 0};\n"
                        "  double x[12], y[12], z[12];\n"
                        "  for (int k = 0; k < 2; ++k) for (int j = 0; j < 2; ++j) for (int i = 0; i < 3; ++i) {\n"
                        "    int n = i + 3 * (j + 2 * k); x[n] = 0.5 * i; y[n] = j; z[n] = 2.0 * k; }\n"
                        "  if (cg_open(v[1], CG_MODE_WRITE, &fn)) return 1;\n"
                        "  cg_base_write(fn, \"Base\", 3, 3, &B);\n"
                        "  cg_zone_write(fn, B, \"Block\", size, Structured, &Z);\n"
                        "  cg_coord_write(fn, B, Z, RealDouble, \"CoordinateX\", x, &C);\n"
                        "  cg_coord_write(fn, B, Z, RealDouble, \"CoordinateY\", y, &C);\n"
                        "  cg_coord_write(fn, B, Z, RealDouble, \"CoordinateZ\", z, &C);\n"
                        "  return cg_close(fn);\n}\n");
  const auto cc = test::run_command("cc " + test::shell_quote(d / "s.c") + " -o " + test::shell_quote(d / "s") +
                                    " -lcgns 2>&1 && " + test::shell_quote(d / "s") + " " + test::shell_quote(d / "s.cgns"));
  ASSERT_EQ(cc.exit_code, 0) << cc.output;
  const MeshArrays m = io::read_mesh(d / "s.cgns");
  ASSERT_EQ(m.num_cells(), 2u);
  EXPECT_EQ(m.num_points(), 12u);
  for (std::size_t c = 0; c < 2; ++c) {
    EXPECT_EQ(m.cell_types[c], CellType::hexahedron);
    EXPECT_NEAR(test::signed_volume(m, c), 0.5 * 1.0 * 2.0, 1e-15);
  }
}

TEST(Cgns, BadFilesAreRefusedNamingFileAndPlace) {
  TempDir d;
  auto refused = [&](const std::string& file, const std::string& part) {
    const std::string what = test::input_error_of([&] { (void)io::read_mesh(file); });
    EXPECT_NE(what, "") << file << " was read";
    EXPECT_NE(what.find(file), std::string::npos) << what;
    EXPECT_NE(what.find(part), std::string::npos) << what;
  };
  test::write_text_file(d / "text.cgns", "not a CGNS file\n");
  refused(d / "text.cgns", "not a CGNS file");
  const std::string bytes = test::read_text_file(data("tetgen-cube.cgns"));
  test::write_text_file(d / "half.cgns", bytes.substr(0, bytes.size() / 2));
  refused(d / "half.cgns", "half.cgns");
  refused(d / "missing.cgns", "cannot open");
}

TEST(Cgns, AFailedWriteLeavesNothing) {
  TempDir d;
  MeshArrays m = decorated();
  m.point_data["a_name_far_longer_than_cgns_allows_in_a_node"] = m.point_data.at("temperature");
  EXPECT_THROW(io::write_mesh(d / "x.cgns", m), UsageError);
  // Nothing at all is left in the folder: neither the file nor its temporary.
  EXPECT_TRUE(std::filesystem::is_empty(d.path())) << "a failed write left " << d.path();
}

}  // namespace
}  // namespace nhmd
