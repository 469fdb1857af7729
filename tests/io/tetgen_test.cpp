// TetGen's .node/.ele/.face (issue 18): files written by the tetgen program itself (TetGen 1.5,
// Debian's tetgen, meshing data/cgns/cube.poly at test time) are read 1-based and 0-based (-z)
// alike, with the counts of their own headers, positive tetrahedra, region attributes (-A) and
// the facets' boundary markers; second-order output (-o2) is refused without --linear and gives
// the order-1 mesh with it; nhmd's written files are read back identical and tetgen -r reads them
// and writes the same mesh; bad files are refused naming the file and the line.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "io/io_test_util.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"

namespace nhmd::test {
namespace {

namespace fs = std::filesystem;

// Runs tetgen SWITCHES on a copy of cube.poly in `dir`; returns the path of cube.1.ele.
std::string tetgen_cube(const TempDir& tmp, const std::string& dir, const std::string& switches) {
  const std::string d = tmp.file(dir);
  fs::create_directories(d);
  fs::copy_file(std::string(NHMD_SOURCE_DIR) + "/data/cgns/cube.poly", d + "/cube.poly");
  const auto r = run_command(fmt::format("cd {} && tetgen {} cube.poly 2>&1", shell_quote(d), switches));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return d + "/cube.1.ele";
}

// The first number of a file's first line (its entry count), read here on its own.
std::size_t header_count(const std::string& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  in >> n;
  return n;
}

TEST(Tetgen, ReadsWhatTetgenWritesOneAndZeroBased) {
  const TempDir tmp;
  const std::string one = tetgen_cube(tmp, "one", "-pq1.4a0.1AQ");
  const std::string zero = tetgen_cube(tmp, "zero", "-pq1.4a0.1AzQ");
  MeshArrays a, b;
  ASSERT_NO_THROW(a = io::read_mesh(one));
  ASSERT_NO_THROW(b = io::read_mesh(zero));
  const std::string base = one.substr(0, one.size() - 4);
  const std::size_t ntets = header_count(base + ".ele"), nfaces = header_count(base + ".face");
  ASSERT_GT(ntets, 50u);
  EXPECT_EQ(a.num_points(), header_count(base + ".node"));
  ASSERT_EQ(a.num_cells(), ntets + nfaces);
  for (std::size_t c = 0; c < a.num_cells(); ++c) {
    EXPECT_EQ(a.cell_types[c], c < ntets ? CellType::tetrahedron : CellType::triangle) << c;
    if (c < ntets) {
      EXPECT_GT(signed_volume(a, c), 0) << a.typed_cell_name(c);
    }
  }
  // -A: one region (attribute 1) for the cube's one volume, 0 on the faces; -p: the faces carry
  // the facet markers 1..6 of cube.poly, every one present, 0 on the tetrahedra.
  std::set<std::int64_t> regions(a.cell_data.at("tetgen:region").begin(), a.cell_data.at("tetgen:region").begin() + ntets);
  EXPECT_EQ(regions, (std::set<std::int64_t>{1}));
  const auto& marks = a.cell_data.at("tetgen:boundary_marker");
  std::set<std::int64_t> face_marks(marks.begin() + static_cast<std::ptrdiff_t>(ntets), marks.end());
  EXPECT_EQ(face_marks, (std::set<std::int64_t>{1, 2, 3, 4, 5, 6}));
  for (std::size_t c = 0; c < ntets; ++c) ASSERT_EQ(marks[c], 0);
  // The same mesh from the 0-based files; only the numbers that name them differ.
  EXPECT_TRUE(same_mesh(a, b));
  EXPECT_EQ(a.node_file_id(0), 1);
  EXPECT_EQ(b.node_file_id(0), 0);
  EXPECT_EQ(a.cell_file_id(ntets), 1);  // the first face
  EXPECT_EQ(b.cell_file_id(ntets - 1), static_cast<std::int64_t>(ntets - 1));
  EXPECT_NE(a.cell_name(ntets).find("face"), std::string::npos) << a.cell_name(ntets);
  // The node file alone (.node names the set too).
  EXPECT_TRUE(same_mesh(io::read_mesh(base + ".node"), a));
}

TEST(Tetgen, SecondOrderNeedsLinearAndGivesTheOrderOneMesh) {
  const TempDir tmp;
  const std::string o1 = tetgen_cube(tmp, "o1", "-pq1.4a0.1Q");
  const std::string o2 = tetgen_cube(tmp, "o2", "-pq1.4a0.1Q -o2");
  try {
    (void)io::read_mesh(o2);
    FAIL() << "read 10-node tetrahedra without --linear";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(o2 + ":1: 10-node (second-order, tetgen -o2) tetrahedra"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("--linear"), std::string::npos) << e.what();
  }
  io::ReadReport report;
  const MeshArrays m = io::read_mesh(o2, {.linear = true}, &report);
  const MeshArrays ref = io::read_mesh(o1);
  EXPECT_EQ(m.points, ref.points);
  EXPECT_EQ(m.cell_types, ref.cell_types);
  EXPECT_EQ(m.connectivity, ref.connectivity);
  EXPECT_EQ(m.cell_data, ref.cell_data);
  EXPECT_EQ(report.linearized_cells, m.num_cells());  // tetrahedra and faces
  EXPECT_EQ(report.dropped_nodes, header_count(o2.substr(0, o2.size() - 4) + ".node") - m.num_points());
}

TEST(Tetgen, WrittenFilesReadBackAndTetgenReadsThem) {
  const TempDir tmp;
  const MeshArrays a = io::read_mesh(tetgen_cube(tmp, "in", "-pq1.4a0.1AQ"));
  const std::string out = tmp.file("out.ele");
  io::write_mesh(out, a);
  const MeshArrays b = io::read_mesh(out);
  EXPECT_TRUE(same_mesh(a, b));
  // tetgen -r reads our .node/.ele/.face and writes them again as out.1.*: the same mesh.
  const auto r = run_command(fmt::format("cd {} && tetgen -rQ out 2>&1", shell_quote(tmp.file(""))));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const MeshArrays c = io::read_mesh(tmp.file("out.1.ele"));
  EXPECT_EQ(c.points, a.points);
  EXPECT_EQ(c.connectivity, a.connectivity);
  EXPECT_EQ(c.cell_data.at("tetgen:boundary_marker"), a.cell_data.at("tetgen:boundary_marker"));
  // No triangles: no .face, and an earlier one is removed.
  MeshArrays tets = a;
  const std::size_t ntets = header_count(tmp.file("out.ele"));
  tets.cell_types.resize(ntets);
  tets.offsets.resize(ntets + 1);
  tets.connectivity.resize(tets.offsets.back());
  tets.cell_data.clear();
  io::write_mesh(out, tets);
  EXPECT_FALSE(fs::exists(tmp.file("out.face")));
  EXPECT_TRUE(same_mesh(io::read_mesh(out), tets));
}

TEST(Tetgen, WritingOtherCellTypesIsAUsageError) {
  const TempDir tmp;
  MeshArrays m = one_cell_of_each_type();
  EXPECT_THROW(io::write_mesh(tmp.file("x.ele"), m), UsageError);
  EXPECT_FALSE(fs::exists(tmp.file("x.node")));
}

struct Bad {
  const char* what;
  const char* node;
  const char* ele;
  const char* expected;  // in the message, after the file name
};

TEST(Tetgen, BadFilesAreRefusedNamingTheFileAndTheLine) {
  const char* node = "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n";
  const Bad cases[] = {
      {"index base 2", "4 3 0 0\n2 0 0 0\n3 1 0 0\n4 0 1 0\n5 0 0 1\n", "1 4 0\n1 1 2 3 4\n",
       "t.node:2: the first point is numbered 2"},
      {"gap in numbering", "4 3 0 0\n1 0 0 0\n2 1 0 0\n4 0 1 0\n5 0 0 1\n", "1 4 0\n1 1 2 3 4\n",
       "t.node:4: point numbered 4, expected 3"},
      {"2D node file", "4 2 0 0\n1 0 0\n2 1 0\n3 0 1\n4 1 1\n", "1 4 0\n1 1 2 3 4\n", "t.node:1: dimension 2"},
      {"too few values", "4 3 0 0\n1 0 0 0\n2 1 0\n3 0 1 0\n4 0 0 1\n", "1 4 0\n1 1 2 3 4\n",
       "t.node:3: point line has 3 values, expected 4"},
      {"not a number", "4 3 0 0\n1 0 0 0\n2 1 zero 0\n3 0 1 0\n4 0 0 1\n", "1 4 0\n1 1 2 3 4\n", "t.node:3: y:"},
      {"truncated node", "4 3 0 0\n1 0 0 0\n", "1 4 0\n1 1 2 3 4\n", "t.node:1: number of points 4 cannot fit"},
      {"truncated ele", node, "2 4 0\n1 1 2 3 4 # a comment long enough to pass the count guard\n", "t.ele: unexpected end of file"},
      {"node out of range", node, "1 4 0\n1 1 2 3 5\n",
       "t.ele:2: tetrahedron 1 refers to point 5, which the .node file does not define (it numbers 1..4)"},
      {"0-based reference in 1-based set", node, "1 4 0\n0 0 1 2 3\n", "t.ele:2: tetrahedron 0 refers to point 0"},
      {"5 nodes per tet", node, "1 5 0\n1 1 2 3 4 4\n", "t.ele:1: 5 nodes per tetrahedron"},
      {"huge count", node, "99999999999 4 0\n1 1 2 3 4\n", "t.ele:1: number of tetrahedra 99999999999 cannot fit"},
  };
  for (const Bad& c : cases) {
    SCOPED_TRACE(c.what);
    const TempDir tmp;
    test::write_text_file(tmp.file("t.node"), c.node);
    test::write_text_file(tmp.file("t.ele"), c.ele);
    try {
      (void)io::read_mesh(tmp.file("t.ele"));
      FAIL() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(tmp.file(c.expected)), std::string::npos) << e.what();
    }
  }
  const TempDir tmp;
  test::write_text_file(tmp.file("alone.ele"), "1 4 0\n1 1 2 3 4\n");
  try {
    (void)io::read_mesh(tmp.file("alone.ele"));
    FAIL() << "read an .ele without its .node";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("without its .node file (" + tmp.file("alone.node") + " not found)"),
              std::string::npos)
        << e.what();
  }
}

#ifdef NHMD_HAVE_REFERENCE
TEST(TetgenCli, CheckReadsATetgenOutputByItsEle) {
  const TempDir tmp;
  const std::string ele = tetgen_cube(tmp, "c", "-pq1.4a0.1AQ");
  const auto r = run_command(fmt::format("{} check {} 2>&1", NHMD_CLI, shell_quote(ele)));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("check: PASS"), std::string::npos) << r.output;
}
#endif

}  // namespace
}  // namespace nhmd::test
