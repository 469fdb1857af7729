// `nhmd check --violations` (issue 17): the file opens in meshio and in VTK's own readers (those
// of ParaView) for every verdict, .vtu and .vtk alike; offending nodes are vertex cells; the codes
// of "oracle", "role" and "kind" are named by the file's field data; a check without offenders
// gives the one marker vertex of role none (meshio 5.0 reads no VTU of zero cells: pinned below).
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "io/mesh_io.hpp"
#include "mesh_cases.hpp"
#include "support/files.hpp"

namespace nhmd::test {
namespace {

// Each file as meshio and VTK read it (tests/reference/read_violations.py).
std::vector<nlohmann::json> read_back(const std::vector<std::string>& files) {
  std::string cmd = std::string("/usr/bin/python3 ") + shell_quote(std::string(NHMD_SOURCE_DIR) + "/tests/reference/read_violations.py");
  for (const auto& f : files) cmd += " " + shell_quote(f);
  const CommandResult r = run_command(cmd + " 2>&1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::vector<nlohmann::json> out;
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);) out.push_back(nlohmann::json::parse(line));
  EXPECT_EQ(out.size(), files.size()) << r.output;
  return out;
}

MeshArrays overlapping() {  // a hex with a tet inside it: two offending cells of the overlap oracle
  Builder b;
  b.hex({0, 0, 0}, {1, 1, 1});
  b.cell(CellType::tetrahedron, {{0.4, 0.4, 0.4}, {0.6, 0.4, 0.4}, {0.4, 0.6, 0.4}, {0.4, 0.4, 0.6}});
  return b.m;
}

MeshArrays cracked() {  // two hexes with their own copies of the 4 shared nodes: 4 coincident pairs
  Builder b;
  b.hex({0, 0, 0}, {1, 1, 1});
  b.ids.clear();
  b.hex({1, 0, 0}, {2, 1, 1});
  return b.m;
}

struct Case {
  std::string name;
  MeshArrays mesh;
  std::string options;
  int exit_code;
};

std::int64_t field(const nlohmann::json& reader, const std::string& name) {
  EXPECT_TRUE(reader["field_data"].contains(name)) << name << " missing: " << reader["field_data"];
  return reader["field_data"].value(name, std::int64_t{-99});
}

TEST(ViolationsFile, MeshioAndVtkReadItForEveryVerdict) {
  TempDir d;
  const std::vector<Case> cases = {{"pass", hybrid_box(), "", 0},
                                   {"overlap", overlapping(), "", 1},
                                   {"coincident", cracked(), "", 1},
                                   {"none-kept", overlapping(), "--max-offenders 0", 1}};
  std::vector<std::string> files;
  for (const Case& c : cases) {
    io::write_mesh(d / (c.name + ".vtk"), c.mesh);
    for (const char* ext : {".vtu", ".vtk"}) {
      const std::string v = d / (c.name + "-violations" + ext);
      const CommandResult r = run_command(std::string(NHMD_CLI) + " check " + shell_quote(d / (c.name + ".vtk")) + " " +
                                          c.options + " --quiet --violations " + shell_quote(v) + " 2>&1");
      ASSERT_EQ(r.exit_code, c.exit_code) << c.name << "\n" << r.output;
      files.push_back(v);
    }
  }
  const std::vector<nlohmann::json> read = read_back(files);
  ASSERT_EQ(read.size(), files.size());
  for (std::size_t i = 0; i < files.size(); ++i) {
    const Case& c = cases[i / 2];
    const nlohmann::json& mio = read[i]["meshio"];
    const nlohmann::json& vtk = read[i]["vtk"];
    SCOPED_TRACE(files[i]);
    ASSERT_TRUE(mio["ok"].get<bool>()) << "meshio cannot read it: " << mio;
    if (vtk.is_null()) {
      ADD_FAILURE() << "python3-vtk9 is not installed: VTK's readers (ParaView's) not tried";
      continue;
    }
    ASSERT_TRUE(vtk["ok"].get<bool>()) << "VTK cannot read it: " << vtk;
    // Both readers see the same cells, the same codes and the same names for them.
    std::size_t meshio_cells = 0;
    for (const auto& [type, n] : mio["cells"].items()) meshio_cells += n.get<std::size_t>();
    EXPECT_EQ(meshio_cells, vtk["cells"].get<std::size_t>());
    EXPECT_EQ(mio["cell_data"]["role"], vtk["cell_data"]["role"]);
    EXPECT_EQ(mio["field_data"], vtk["field_data"]);
    for (const nlohmann::json* r : {&mio, &vtk}) {
      EXPECT_EQ(field(*r, "oracle.validity"), 0);
      EXPECT_EQ(field(*r, "oracle.conformity"), 1);
      EXPECT_EQ(field(*r, "oracle.overlap"), 2);
      EXPECT_EQ(field(*r, "role.none"), -1);
      EXPECT_EQ(field(*r, "role.cell"), 0);
      EXPECT_EQ(field(*r, "role.face"), 1);
      EXPECT_EQ(field(*r, "role.node"), 2);
      EXPECT_EQ(field(*r, "role.point"), 3);
      EXPECT_EQ(field(*r, "passed"), c.exit_code == 0 ? 1 : 0);
    }
    const auto role = mio["cell_data"]["role"].get<std::vector<std::int64_t>>();
    const auto oracle = mio["cell_data"]["oracle"].get<std::vector<std::int64_t>>();
    const auto kind = mio["cell_data"]["kind"].get<std::vector<std::int64_t>>();
    const auto types = vtk["types"].get<std::vector<int>>();
    ASSERT_EQ(role.size(), types.size());
    // Every node and point is a vertex cell (VTK_VERTEX, meshio "vertex"), nothing else is.
    std::size_t vertices = 0;
    for (std::size_t k = 0; k < role.size(); ++k) {
      const bool vertex_role = role[k] == 2 || role[k] == 3 || role[k] == -1;
      EXPECT_EQ(types[k] == 1, vertex_role) << "cell " << k << " role " << role[k] << " VTK type " << types[k];
      vertices += types[k] == 1;
    }
    EXPECT_EQ(mio["cells"].value("vertex", std::size_t{0}), vertices);
    EXPECT_FALSE(mio["cells"].contains("line")) << "a node written as a zero-length line: " << mio["cells"];
    if (c.name == "pass" || c.name == "none-kept") {  // no offender kept: the one marker vertex
      EXPECT_EQ(role, std::vector<std::int64_t>{-1});
      EXPECT_EQ(oracle, std::vector<std::int64_t>{-1});
      EXPECT_EQ(field(mio, "violations"), c.exit_code == 0 ? 0 : 1);
    } else if (c.name == "overlap") {
      EXPECT_EQ(role, (std::vector<std::int64_t>{0, 0}));
      EXPECT_EQ(oracle, (std::vector<std::int64_t>{2, 2}));
      EXPECT_EQ(mio["cells"], (nlohmann::json{{"hexahedron", 1}, {"tetra", 1}}));
      EXPECT_EQ(kind, (std::vector<std::int64_t>(2, field(mio, "kind.cells_overlap"))));
      EXPECT_EQ(field(mio, "violations"), 1);
      EXPECT_EQ(mio["points"], 12);  // only the points the offenders use
    } else {
      EXPECT_EQ(role, (std::vector<std::int64_t>(8, 2)));  // 4 pairs of coincident nodes
      EXPECT_EQ(oracle, (std::vector<std::int64_t>(8, 1)));
      EXPECT_EQ(kind, (std::vector<std::int64_t>(8, field(mio, "kind.coincident_nodes"))));
      EXPECT_EQ(field(mio, "violations"), 4);
      EXPECT_EQ(mio["points"], 8);
    }
  }
}

// The nodes' point data: the file's numbers of the nodes (here a Gmsh file's node tags).
TEST(ViolationsFile, PointDataNamesTheFilesNodes) {
  TempDir d;
  const MeshArrays m = cracked();
  std::string msh = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 16 1001 1016\n3 1 0 16\n";
  for (std::size_t i = 0; i < 16; ++i) msh += std::to_string(1001 + i) + "\n";
  for (const auto& p : m.points) msh += fmt::format("{} {} {}\n", p[0], p[1], p[2]);
  msh += "$EndNodes\n$Elements\n1 2 501 502\n3 1 5 2\n";
  for (std::size_t c = 0; c < 2; ++c) {
    msh += std::to_string(501 + c);
    for (index_t n : m.cell(c)) msh += " " + std::to_string(1001 + n);
    msh += "\n";
  }
  msh += "$EndElements\n";
  write_text_file(d / "cracked.msh", msh);
  const std::string v = d / "v.vtu";
  const CommandResult r = run_command(std::string(NHMD_CLI) + " check " + shell_quote(d / "cracked.msh") +
                                      " --quiet --violations " + shell_quote(v) + " 2>&1");
  ASSERT_EQ(r.exit_code, 1) << r.output;
  const MeshArrays back = io::read_mesh(v);  // nhmd's reader: vertices dropped, point data kept
  ASSERT_EQ(back.num_points(), 8u);
  const auto& ids = back.point_data.at("node_id").values;
  const auto& pos = back.point_data.at("node").values;
  for (std::size_t p = 0; p < back.num_points(); ++p) {
    EXPECT_EQ(ids[p], 1001 + pos[p]) << p;
    EXPECT_EQ(back.points[p], m.points[static_cast<std::size_t>(pos[p])]) << p;
  }
}

// Why a check without offenders writes one marker vertex, not an empty mesh: meshio 5.0 reads no
// VTU of zero cells (IndexError in vtk_cells_from_data). When this fails, meshio has been fixed
// and the marker can go (reference/violations.hpp).
TEST(ViolationsFile, PinMeshio50CannotReadAVtuWithoutCells) {
  TempDir d;
  MeshArrays empty;
  empty.points = {{0, 0, 0}};
  io::write_mesh(d / "empty.vtu", empty);
  const std::vector<nlohmann::json> read = read_back({d / "empty.vtu"});
  ASSERT_EQ(read.size(), 1u);
  EXPECT_FALSE(read[0]["meshio"]["ok"].get<bool>()) << read[0];
  if (!read[0]["vtk"].is_null()) EXPECT_TRUE(read[0]["vtk"]["ok"].get<bool>()) << read[0];
}

}  // namespace
}  // namespace nhmd::test
