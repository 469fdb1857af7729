// `nhmd check` and `nhmd insert` name offenders by the file's own numbers (issues 11 and 17):
// one mesh with an inverted tet and two coincident nodes (tests/support/file_ids_cases.hpp) in
// MSH 4.1 and 2.2, ASCII and binary (sparse, unordered tags), MEDIT (a triangle section before
// the tets) and VTK (a dropped vertex cell first). The text and the JSON of `check`, and the
// exit-2 message of `insert` with the file as the tool and as the target, must carry the exact
// file number, with the position beside it where they differ.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <set>

#include "check/input_check.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"
#include "reference/check.hpp"
#include "report_schema.hpp"
#include "support/file_ids_cases.hpp"
#include "support/files.hpp"

namespace nhmd::test {
namespace {

namespace fs = std::filesystem;
using file_ids::Expected;

const char* const valid_hex_vtk = R"(# vtk DataFile Version 4.2
one hex
ASCII
DATASET UNSTRUCTURED_GRID
POINTS 8 double
20 0 0
21 0 0
21 1 0
20 1 0
20 0 1
21 0 1
21 1 1
20 1 1
CELLS 1 9
8 0 1 2 3 4 5 6 7
CELL_TYPES 1
12
)";

const char* const valid_tet_vtk = R"(# vtk DataFile Version 4.2
one tet
ASCII
DATASET UNSTRUCTURED_GRID
POINTS 4 double
20.2 0.2 0.2
20.6 0.2 0.2
20.2 0.6 0.2
20.2 0.2 0.6
CELLS 1 5
4 0 1 2 3
CELL_TYPES 1
10
)";

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Writes every case file into d (converted ones through `nhmd convert`).
void write_cases(const TempDir& d) {
  for (const Expected& e : file_ids::cases)
    if (e.text != nullptr) write_text_file(d / e.file, e.text);
  for (const Expected& e : file_ids::cases) {
    if (e.text != nullptr) continue;
    const auto r = run_command(fmt::format("{} convert {} {} {} 2>&1", NHMD_CLI, shell_quote(d / e.from),
                                           shell_quote(d / e.file), e.convert_options));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
}

TEST(FileIdsCli, CheckNamesOffendersByTheFilesNumbersInTextAndJson) {
  const TempDir d;
  write_cases(d);
  for (const Expected& e : file_ids::cases) {
    SCOPED_TRACE(e.file);
    const std::string json = d / (std::string(e.file) + ".json");
    const auto r = run_command(fmt::format("{} check {} --json {} 2>&1", NHMD_CLI, shell_quote(d / e.file), shell_quote(json)));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    // Validity: the inverted tet, by its file number.
    EXPECT_TRUE(contains(r.output, fmt::format("tetra {}: inverted (all 4 corner tets negative)", e.bad_cell))) << r.output;
    // Conformity: the coincident nodes, by their file numbers.
    EXPECT_TRUE(contains(r.output, fmt::format("{} and {} have the same coordinates but different ids", e.node_a, e.node_b)))
        << r.output;
    EXPECT_TRUE(contains(r.output, "ids: cells are ")) << r.output;

    const nlohmann::json j = nlohmann::json::parse(std::ifstream(json));

    expect_valid_check_report(j);
    EXPECT_FALSE(j["ids"]["format"].get<std::string>().empty());
    bool saw_cell = false, saw_nodes = false;
    for (const auto& o : j["oracles"])
      for (const auto& f : o["offenders"]) {
        if (f["kind"] == "negative_corner") {
          saw_cell = true;
          EXPECT_EQ(f["cells"], nlohmann::json::array({e.bad_cell_position})) << f.dump();
          EXPECT_EQ(f["cell_ids"], nlohmann::json::array({e.bad_cell_id})) << f.dump();
          EXPECT_EQ(f["cell_names"], nlohmann::json::array({e.bad_cell})) << f.dump();
          EXPECT_EQ(f["node_ids"].size(), 4u) << f.dump();
        }
        if (f["kind"] == "coincident_nodes") {
          saw_nodes = true;
          EXPECT_EQ(f["node_ids"], nlohmann::json::array({e.node_a_id, e.node_b_id})) << f.dump();
        }
      }
    EXPECT_TRUE(saw_cell) << j.dump(1);
    EXPECT_TRUE(saw_nodes) << j.dump(1);
  }
}

TEST(FileIdsCli, InsertRefusesTheFileAsToolAndAsTargetNamingTheFilesNumbers) {
  const TempDir d;
  write_cases(d);
  write_text_file(d / "hex.vtk", valid_hex_vtk);
  write_text_file(d / "tet.vtk", valid_tet_vtk);
  for (const Expected& e : file_ids::cases) {
    SCOPED_TRACE(e.file);
    const std::string out = d / "out.vtk";
    // As the tool.
    auto r = run_command(fmt::format("{} insert {} {} -o {} 2>&1", NHMD_CLI, shell_quote(d / "hex.vtk"),
                                     shell_quote(d / e.file), shell_quote(out)));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_TRUE(contains(r.output, d / e.file)) << r.output;
    EXPECT_TRUE(contains(r.output, "the tool is not a valid input")) << r.output;
    EXPECT_TRUE(contains(r.output, fmt::format("invalid_cell: {}: tetra is not valid", e.bad_cell))) << r.output;
    EXPECT_TRUE(contains(r.output, "ids: cells are ")) << r.output;
    EXPECT_FALSE(fs::exists(out));
    // As the target.
    r = run_command(fmt::format("{} insert {} {} -o {} 2>&1", NHMD_CLI, shell_quote(d / e.file),
                                shell_quote(d / "tet.vtk"), shell_quote(out)));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_TRUE(contains(r.output, "the target is not a valid input")) << r.output;
    EXPECT_FALSE(contains(r.output, "the tool is not a valid input")) << r.output;
    EXPECT_TRUE(contains(r.output, fmt::format("invalid_cell: {}: tetra is not valid", e.bad_cell))) << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(FileIdsCli, InsertNamesTheToolsNodesByTheirTags) {
  // Tets A and C of the tool meet at (1, 0, 0) through two nodes (tags 1001 and 1030): their
  // surfaces meet beyond shared nodes. The message names the triangles' nodes by tag.
  const TempDir d;
  write_text_file(d / "tool.msh", file_ids::msh41);
  write_text_file(d / "hex.vtk", valid_hex_vtk);
  const auto r = run_command(fmt::format("{} insert {} {} -o {} 2>&1", NHMD_CLI, shell_quote(d / "hex.vtk"),
                                         shell_quote(d / "tool.msh"), shell_quote(d / "out.vtk")));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "surface_self_intersection: element 507 (position 0), element 511 (position 2)"))
      << r.output;
  EXPECT_TRUE(contains(r.output, "1001")) << r.output;
  EXPECT_TRUE(contains(r.output, "1030")) << r.output;
}

TEST(FileIdsCli, InsertionOracleNamesOutputNodesAndToolCellsByTheirTags) {
  // A tool tet (element 77, nodes 11-14) missing from the output, and an output tet (element
  // 901, nodes 2001-2004) strictly inside it.
  const TempDir d;
  write_text_file(d / "tool.msh", R"($MeshFormat
2.2 0 8
$EndMeshFormat
$Nodes
4
11 0 0 0
12 1 0 0
13 0 1 0
14 0 0 1
$EndNodes
$Elements
1
77 4 2 0 1 11 12 13 14
$EndElements
)");
  const std::string small = R"($MeshFormat
2.2 0 8
$EndMeshFormat
$Nodes
4
2003 0.1 0.2 0.1
2001 0.1 0.1 0.1
2002 0.2 0.1 0.1
2004 0.1 0.1 0.2
$EndNodes
$Elements
1
901 4 2 0 1 2001 2002 2003 2004
$EndElements
)";
  write_text_file(d / "out.msh", small);
  write_text_file(d / "target.msh", small);
  const std::string json = d / "r.json";
  const auto r = run_command(fmt::format("{} check {} --target {} --tool {} --json {} 2>&1", NHMD_CLI,
                                         shell_quote(d / "out.msh"), shell_quote(d / "target.msh"),
                                         shell_quote(d / "tool.msh"), shell_quote(json)));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "tool tetra element 77 (position 0) has no output cell")) << r.output;
  EXPECT_TRUE(contains(r.output, "output node 2003 (position 0) is not a tool node")) << r.output;
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(json));
  expect_valid_check_report(j);
  std::set<long long> inside;
  for (const auto& o : j["oracles"])
    for (const auto& f : o["offenders"])
      if (f["kind"] == "node_inside_tool") inside.insert(f["node_ids"][0].get<long long>());
  EXPECT_EQ(inside, (std::set<long long>{2001, 2002, 2003, 2004}));
}

TEST(FileIdsCli, AMeshMadeInMemoryIsNamedByPositionAndSaysSo) {
  // The bad tet given through the library, not read from a file: positions, and the line says so.
  MeshArrays m = io::parse_vtk(file_ids::vtk, "ids.vtk");
  m.file_ids = {};
  const ref::CheckReport rep = ref::check_mesh(m);
  const std::string text = ref::summary_text(rep);
  EXPECT_TRUE(contains(text, "tetra at position 1: inverted (all 4 corner tets negative)")) << text;
  EXPECT_TRUE(contains(text, "ids: 0-based positions in the mesh's order (the mesh was not read from a file")) << text;
  const nlohmann::json j = ref::to_json(rep);
  expect_valid_check_report(j);
  EXPECT_EQ(j["oracles"][0]["offenders"][0]["cell_ids"], nlohmann::json::array({1})) << j.dump(1);
  EXPECT_EQ(j["ids"]["format"], "");
  try {
    check::require_valid_inputs(m, m, "target", "tool");
    ADD_FAILURE() << "the inverted tet passed the input check";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_TRUE(contains(msg, "invalid_cell: cell at position 1: tetra is not valid")) << msg;
    EXPECT_TRUE(contains(msg, "not read from a file")) << msg;
  }
}

TEST(FileIdsCli, ConvertedVtkIsNamedByItsNewPositions) {
  const TempDir d;
  write_text_file(d / "ids.vtk", file_ids::vtk);
  // nhmd convert writes no vertex cell: in the new file the ids are the positions.
  auto r = run_command(fmt::format("{} convert {} {} 2>&1", NHMD_CLI, shell_quote(d / "ids.vtk"), shell_quote(d / "p.vtk")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_command(fmt::format("{} check {} 2>&1", NHMD_CLI, shell_quote(d / "p.vtk")));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "tetra cell 1: inverted (all 4 corner tets negative)")) << r.output;
}

}  // namespace
}  // namespace nhmd::test
