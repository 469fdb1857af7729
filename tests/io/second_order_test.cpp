// Second-order cells (issue 18): the files of data/second-order (Gmsh 4.8.4 and meshio 5.0, see
// its make.sh) are refused without --linear, naming the file, the cell, its type and the option;
// with it each reads as the linear mesh Gmsh writes at order 1 from the same .geo (same points in
// the same order, bit for bit, same cells, tags, names and node numbers), every 3D cell of
// positive volume, the unused mid/face/volume nodes dropped and counted, the point data of the
// kept nodes kept; meshio's reading of the same files agrees on the counts and tags. A small
// hand-written file pins which nodes are dropped (only those no cell uses as a corner), and the
// CLI tests pin the global option and its stderr line.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "io/io_test_util.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"

namespace nhmd::test {
namespace {

std::string data_file(const std::string& name) { return std::string(NHMD_SOURCE_DIR) + "/data/second-order/" + name; }

struct Case {
  const char* file;       // order 2
  const char* reference;  // the same .geo at order 1
  std::size_t points;     // nodes in the order-2 file
  const char* type_text;  // how the refusal names the first cell's type
  bool meshio;            // meshio 5.0 reads it
};

// Points: Gmsh's counts (the $Nodes / POINTS headers of the files).
const Case kCases[] = {
    {"hybrid-o2.msh", "hybrid-o1.msh", 315, "type 10 (9-node second-order quadrangle)", true},
    {"hybrid-o2-22.msh", "hybrid-o1-22.msh", 315, "type 9 (6-node second-order triangle)", true},
    {"hybrid-o2i-22b.msh", "hybrid-o1-22.msh", 0, "type 9 (6-node second-order triangle)", false},
    {"hybrid-o2i-41b.msh", "hybrid-o1.msh", 0, "type 16 (8-node second-order quadrangle)", false},
    {"nopyr-o2.vtk", "nopyr-o1.vtk", 171, "VTK cell type 28 (biquadratic quad)", true},
    {"nopyr-o2i.vtk", "nopyr-o1.vtk", 0, "VTK cell type 23 (quadratic quad)", false},
    {"nopyr-o2.vtu", "nopyr-o1-22.msh", 171, "VTK cell type 22 (quadratic triangle)", true},
};

// tag -> coordinates of an ASCII MSH 2.2 file's $Nodes, read here on their own.
std::map<std::int64_t, std::array<double, 3>> ascii22_nodes(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && line != "$Nodes") {}
  std::size_t n = 0;
  in >> n;
  std::map<std::int64_t, std::array<double, 3>> out;
  for (std::size_t i = 0; i < n; ++i) {
    std::int64_t tag = 0;
    std::array<double, 3> p{};
    in >> tag >> p[0] >> p[1] >> p[2];
    out[tag] = p;
  }
  return out;
}

std::string read_error(const std::string& path, const io::ReadOptions& options = {}) {
  try {
    (void)io::read_mesh(path, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SecondOrder, RefusedWithoutLinearNamingTheFileTheCellItsTypeAndTheOption) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.file);
    const std::string path = data_file(c.file);
    const std::string e = read_error(path);
    ASSERT_FALSE(e.empty()) << "read without --linear";
    EXPECT_NE(e.find(path + ":"), std::string::npos) << e;
    EXPECT_NE(e.find(c.type_text), std::string::npos) << e;
    EXPECT_NE(e.find("is second order"), std::string::npos) << e;
    EXPECT_NE(e.find("--linear"), std::string::npos) << e;
    // The cell: Gmsh's element tag, VTK's 0-based cell id.
    const bool vtk = std::string(c.file).find(".vt") != std::string::npos;
    EXPECT_NE(e.find(vtk ? "cell 0: " : "element "), std::string::npos) << e;
  }
}

TEST(SecondOrder, LinearGivesGmshsOrderOneMeshAndCountsTheDroppedNodes) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.file);
    io::ReadReport report;
    MeshArrays m;
    ASSERT_NO_THROW(m = io::read_mesh(data_file(c.file), {.linear = true}, &report));
    const MeshArrays ref = io::read_mesh(data_file(c.reference));
    // Same corner mesh: the order-1 file's points (same order; bit for bit where both files are
    // ASCII, else within the last digit Gmsh's %.16g ASCII reference loses) and cells.
    ASSERT_EQ(m.num_points(), ref.num_points());
    const bool binary = std::string(c.file).find("b.msh") != std::string::npos;
    if (!binary) {
      EXPECT_EQ(m.points, ref.points);
    }
    for (std::size_t v = 0; binary && v < m.num_points(); ++v)
      for (int k = 0; k < 3; ++k) ASSERT_NEAR(m.points[v][k], ref.points[v][k], 1e-15) << m.node_name(v);
    EXPECT_EQ(m.cell_types, ref.cell_types);
    EXPECT_EQ(m.offsets, ref.offsets);
    EXPECT_EQ(m.connectivity, ref.connectivity);
    EXPECT_EQ(report.linearized_cells, m.num_cells());
    if (c.points > 0) {
      EXPECT_EQ(report.dropped_nodes, c.points - m.num_points());
    }
    EXPECT_GT(report.dropped_nodes, m.num_points());  // every order-2 file has more mid nodes than corners
    for (std::size_t k = 0; k < m.num_cells(); ++k)
      if (dimension(m.cell_types[k]) == 3) {
        EXPECT_GT(signed_volume(m, k), 0) << m.typed_cell_name(k);
      }
    const bool msh = std::string(c.file).ends_with(".msh");
    if (msh) {  // (and the reference is the same version's)
      // Tags and names are those of the order-1 file; the node tags those of the order-2 file
      // (Gmsh numbers the corners otherwise at order 2): distinct, and in the ASCII 2.2 file
      // (parsed here on its own) the tags of the same coordinates.
      EXPECT_EQ(m.cell_data.at("gmsh:physical"), ref.cell_data.at("gmsh:physical"));
      EXPECT_EQ(m.physical_names, ref.physical_names);
      ASSERT_TRUE(m.file_ids.nodes.applies(m.num_points()));
      std::set<std::int64_t> distinct;
      for (std::size_t v = 0; v < m.num_points(); ++v) distinct.insert(m.node_file_id(v));
      EXPECT_EQ(distinct.size(), m.num_points());
      if (std::string(c.file) == "hybrid-o2-22.msh") {
        const auto nodes = ascii22_nodes(data_file(c.file));
        ASSERT_EQ(nodes.size(), c.points);
        for (std::size_t v = 0; v < m.num_points(); ++v)
          ASSERT_EQ(nodes.at(m.node_file_id(v)), m.points[v]) << m.node_name(v);
      }
    } else {
      // VTK numbers points from 0 in file order: a kept point keeps its number in the file.
      ASSERT_TRUE(m.file_ids.nodes.applies(m.num_points()));
      for (std::size_t v = 1; v < m.num_points(); ++v) ASSERT_GT(m.node_file_id(v), m.node_file_id(v - 1));
      EXPECT_GE(m.node_file_id(m.num_points() - 1), static_cast<std::int64_t>(m.num_points() - 1));
    }
  }
}

TEST(SecondOrder, PointDataOfTheKeptNodesIsKept) {
  // meshio wrote f = x + 2y + 3z at every point of nopyr-o2.vtu (make.sh).
  io::ReadReport report;
  const MeshArrays m = io::read_mesh(data_file("nopyr-o2.vtu"), {.linear = true}, &report);
  ASSERT_EQ(m.point_data.count("f"), 1u);
  const DataArray& f = m.point_data.at("f");
  ASSERT_EQ(f.components, 1);
  ASSERT_EQ(f.values.size(), m.num_points());
  for (std::size_t v = 0; v < m.num_points(); ++v) {
    const auto& p = m.points[v];
    ASSERT_EQ(f.values[v], p[0] + 2 * p[1] + 3 * p[2]) << m.node_name(v);
  }
  EXPECT_EQ(m.cell_data.at("physical"), io::read_mesh(data_file("nopyr-o1-22.msh")).cell_data.at("gmsh:physical"));
}

TEST(SecondOrder, MeshioAgreesOnTheCellsAndTags) {
  std::vector<std::string> files;
  for (const Case& c : kCases)
    if (c.meshio) files.push_back(data_file(c.file));
  const auto reps = meshio_reports(files);
  ASSERT_EQ(reps.size(), files.size());
  // meshio's second-order names -> nhmd's linear ones.
  const std::map<std::string, std::string> linear = {
      {"line3", "line"},          {"triangle6", "triangle"},    {"quad8", "quad"},           {"quad9", "quad"},
      {"tetra10", "tetra"},       {"hexahedron20", "hexahedron"}, {"hexahedron27", "hexahedron"}, {"wedge15", "wedge"},
      {"wedge18", "wedge"},       {"pyramid13", "pyramid"},     {"pyramid14", "pyramid"}};
  for (std::size_t f = 0; f < files.size(); ++f) {
    SCOPED_TRACE(files[f]);
    ASSERT_EQ(reps[f].exit_code, 0) << reps[f].output;
    io::ReadReport report;
    const MeshArrays m = io::read_mesh(files[f], {.linear = true}, &report);
    EXPECT_EQ(reps[f].points, m.num_points() + report.dropped_nodes);
    std::map<std::string, std::size_t> ours, theirs;
    for (CellType t : m.cell_types) ++ours[std::string(name(t))];
    for (const auto& [type, n] : reps[f].counts()) {
      ASSERT_TRUE(linear.count(type)) << "meshio block " << type;
      theirs[linear.at(type)] += n;
    }
    EXPECT_EQ(ours, theirs) << reps[f].output;
    if (files[f].ends_with(".msh")) {
      ASSERT_TRUE(reps[f].cell_data.count("gmsh:physical")) << reps[f].output;
      EXPECT_EQ(reps[f].cell_data.at("gmsh:physical"), m.cell_data.at("gmsh:physical"));
    }
  }
}

// Which nodes go: a 6-node triangle 1..6 whose mid node 4 is also the corner of a line (kept),
// and node 7 that no element uses (kept, as without --linear); 5 and 6 are dropped.
const char* kMixed =
    "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n7\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0.5 0 0\n5 0.5 0.5 0\n"
    "6 0 0.5 0\n7 5 5 5\n$EndNodes\n$Elements\n2\n10 9 2 1 1 1 2 3 4 5 6\n11 1 2 2 2 4 1\n$EndElements\n"
    "$NodeData\n1\n\"t\"\n1\n0.0\n3\n0\n1\n7\n1 1\n2 2\n3 3\n4 4\n5 5\n6 6\n7 7\n$EndNodeData\n";

TEST(SecondOrder, DropsOnlyTheNodesNoCellUsesAsACorner) {
  io::ReadReport report;
  const MeshArrays m = io::parse_msh(kMixed, "mixed.msh", {.linear = true}, &report);
  EXPECT_EQ(report.linearized_cells, 1u);
  EXPECT_EQ(report.dropped_nodes, 2u);
  ASSERT_EQ(m.num_points(), 5u);
  EXPECT_EQ(m.cell_types, (std::vector<CellType>{CellType::triangle, CellType::line}));
  EXPECT_EQ(m.connectivity, (std::vector<index_t>{0, 1, 2, 3, 0}));
  std::vector<std::int64_t> tags;
  for (std::size_t v = 0; v < m.num_points(); ++v) tags.push_back(m.node_file_id(v));
  EXPECT_EQ(tags, (std::vector<std::int64_t>{1, 2, 3, 4, 7}));
  EXPECT_EQ(m.point_data.at("t").values, (std::vector<double>{1, 2, 3, 4, 7}));
  EXPECT_EQ(m.points[4], (std::array<double, 3>{5, 5, 5}));
  // Without the option: refused at the element, naming it.
  try {
    (void)io::parse_msh(kMixed, "mixed.msh");
    FAIL() << "read a 6-node triangle without --linear";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mixed.msh:16: element 10: element type 9 (6-node second-order triangle) "
                                         "is second order"),
              std::string::npos)
        << e.what();
  }
}

TEST(SecondOrder, ThirdOrderIsStillRefusedWithLinear) {
  std::string f = kMixed;
  f.replace(f.find("10 9 2"), 6, "10 21 2");  // 10-node third-order triangle
  try {
    (void)io::parse_msh(f, "third.msh", {.linear = true});
    FAIL() << "read a third-order triangle";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("type 21 (10-node third-order triangle) is not supported"), std::string::npos)
        << e.what();
  }
}

// ---- the command line ------------------------------------------------------------------------

TEST(SecondOrderCli, InfoRefusesWithoutTheOptionAndSaysWhatItDroppedWithIt) {
  const std::string file = data_file("hybrid-o2.msh");
  const auto refused = run_command(fmt::format("{} info {} 2>&1", NHMD_CLI, shell_quote(file)));
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("--linear"), std::string::npos) << refused.output;
  // Global: before the command or among its options.
  for (const char* form : {"{} --linear info {} 2>&1 >/dev/null", "{} info --linear {} 2>&1 >/dev/null"}) {
    const auto r = run_command(fmt::format(fmt::runtime(form), NHMD_CLI, shell_quote(file)));
    EXPECT_EQ(r.exit_code, 0) << form << "\n" << r.output;
    EXPECT_NE(r.output.find(file + ": --linear: 109 second-order cells kept as their corners, 255 nodes dropped"),
              std::string::npos)
        << form << "\n" << r.output;
  }
  // A command that reads no mesh does not take it.
  const auto demo = run_command(fmt::format("{} demo --linear 2>&1", NHMD_CLI));
  EXPECT_EQ(demo.exit_code, 3) << demo.output;
}

TEST(SecondOrderCli, ConvertWritesTheLinearMesh) {
  const TempDir tmp;
  const std::string out = tmp.file("linear.vtu");
  const auto r = run_command(fmt::format("{} convert --linear {} {} 2>&1", NHMD_CLI,
                                         shell_quote(data_file("hybrid-o2i-41b.msh")), shell_quote(out)));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const MeshArrays m = io::read_mesh(out);
  const MeshArrays ref = io::read_mesh(data_file("hybrid-o1.msh"));
  ASSERT_EQ(m.num_points(), ref.num_points());
  for (std::size_t v = 0; v < m.num_points(); ++v)  // binary input, ASCII reference (above)
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(m.points[v][k], ref.points[v][k], 1e-15) << v;
  EXPECT_EQ(m.connectivity, ref.connectivity);
  EXPECT_EQ(m.cell_data.at("gmsh:physical"), ref.cell_data.at("gmsh:physical"));
}

}  // namespace
}  // namespace nhmd::test
