// `nhmd check --json`'s report (issue 17): schema and nhmd versions, the inputs with their
// sizes, the verdict; timings only under --timings, so that two runs give the same bytes; every
// report validates against reference/check-report.schema.json, which rejects what it should.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "io/mesh_io.hpp"
#include "mesh_cases.hpp"
#include "report_schema.hpp"
#include "support/files.hpp"

namespace nhmd::test {
namespace {

MeshArrays overlapping() {
  Builder b;
  b.hex({0, 0, 0}, {1, 1, 1});
  b.cell(CellType::tetrahedron, {{0.4, 0.4, 0.4}, {0.6, 0.4, 0.4}, {0.4, 0.6, 0.4}, {0.4, 0.4, 0.6}});
  return b.m;
}

std::string run_json(const std::string& args, int expect) {
  const CommandResult c = run_command(std::string(NHMD_CLI) + " check " + args + " --json - 2>/dev/null");
  EXPECT_EQ(c.exit_code, expect) << args;
  return c.output;
}

TEST(CheckReportCli, SameInputSameBytesTimingsOnlyOnRequest) {
  TempDir d;
  io::write_mesh(d / "bad.vtk", overlapping());
  const std::string in = shell_quote(d / "bad.vtk");
  const std::string a = run_json(in, 1), b = run_json(in, 1);
  EXPECT_EQ(a, b);
  const nlohmann::json j = nlohmann::json::parse(a);
  expect_valid_check_report(j, "without --timings");
  for (const auto& o : j["oracles"]) EXPECT_FALSE(o.contains("seconds")) << o["oracle"];
  const nlohmann::json t = nlohmann::json::parse(run_json(in + " --timings", 1));
  expect_valid_check_report(t, "with --timings");
  for (const auto& o : t["oracles"]) {
    ASSERT_TRUE(o.contains("seconds")) << o["oracle"];
    EXPECT_GE(o["seconds"].get<double>(), 0.0);
  }
}

TEST(CheckReportCli, VersionsInputsAndVerdict) {
  TempDir d;
  io::write_mesh(d / "bad.vtk", overlapping());
  io::write_mesh(d / "good.vtu", hybrid_box());
  const std::string version = run_command(std::string(NHMD_CLI) + " --version").output;  // "nhmd 0.1.0\n"
  nlohmann::json j = nlohmann::json::parse(run_json(shell_quote(d / "bad.vtk"), 1));
  EXPECT_EQ(j["schema"], "nhmd-check");
  EXPECT_EQ(j["schema_version"], 3);
  EXPECT_EQ("nhmd " + j["nhmd_version"].get<std::string>() + "\n", version);
  EXPECT_EQ(j["verdict"], "fail");
  ASSERT_EQ(j["inputs"].size(), 1u);
  EXPECT_EQ(j["inputs"][0]["role"], "output");
  EXPECT_EQ(j["inputs"][0]["path"], d / "bad.vtk");
  EXPECT_EQ(j["inputs"][0]["nodes"], 12);  // the hex's 8 and the tet's 4
  EXPECT_EQ(j["inputs"][0]["cells"], (nlohmann::json{{"hexahedron", 1}, {"tetra", 1}}));

  // An insertion's check names all three files with their sizes, counted here from the files.
  const std::string cases = std::string(NHMD_SOURCE_DIR) + "/corpus/cases/paper-fig7";
  const std::string target = cases + ".target.vtk", tool = cases + ".tool.vtk", out = d / "out.vtk";
  ASSERT_EQ(run_command(std::string(NHMD_CLI) + " insert " + shell_quote(target) + " " + shell_quote(tool) + " -o " +
                        shell_quote(out) + " --quiet")
                .exit_code,
            0);
  j = nlohmann::json::parse(
      run_json(shell_quote(out) + " --target " + shell_quote(target) + " --tool " + shell_quote(tool), 0));
  expect_valid_check_report(j, "insertion");
  EXPECT_EQ(j["verdict"], "pass");
  ASSERT_EQ(j["inputs"].size(), 3u);
  const std::vector<std::pair<std::string, std::string>> files = {{"output", out}, {"target", target}, {"tool", tool}};
  for (std::size_t i = 0; i < 3; ++i) {
    const MeshArrays m = io::read_mesh(files[i].second);
    EXPECT_EQ(j["inputs"][i]["role"], files[i].first);
    EXPECT_EQ(j["inputs"][i]["path"], files[i].second);
    EXPECT_EQ(j["inputs"][i]["nodes"], m.num_points());
    std::size_t cells = 0;
    for (const auto& [type, n] : j["inputs"][i]["cells"].items()) cells += n.get<std::size_t>();
    EXPECT_EQ(cells, m.num_cells()) << files[i].first;
  }
  j = nlohmann::json::parse(run_json(shell_quote(d / "good.vtu"), 0));
  expect_valid_check_report(j, "pass");
  EXPECT_EQ(j["verdict"], "pass");
}

// The schema and its validator are not vacuous: each break of a real report is found.
TEST(CheckReportCli, SchemaRejectsBrokenReports) {
  TempDir d;
  io::write_mesh(d / "bad.vtk", overlapping());
  const nlohmann::json good = nlohmann::json::parse(run_json(shell_quote(d / "bad.vtk"), 1));
  EXPECT_TRUE(ReportSchema::check_report().errors(good).empty());
  auto broken = [&](auto&& change) {
    nlohmann::json j = good;
    change(j);
    return !ReportSchema::check_report().errors(j).empty();
  };
  EXPECT_TRUE(broken([](nlohmann::json& j) { j["oracles"][1]["tallies"]["boundary_faces"] = 17.0; }));
  EXPECT_TRUE(broken([](nlohmann::json& j) { j["oracles"][2]["offenders_total"] = -1; }));
  EXPECT_TRUE(broken([](nlohmann::json& j) { j.erase("inputs"); }));
  EXPECT_TRUE(broken([](nlohmann::json& j) { j["extra"] = 1; }));
  EXPECT_TRUE(broken([](nlohmann::json& j) { j["verdict"] = "maybe"; }));
  EXPECT_TRUE(broken([](nlohmann::json& j) { j["max_offenders"] = "some"; }));
  EXPECT_TRUE(broken([](nlohmann::json& j) { j["schema_version"] = 1; }));
  EXPECT_TRUE(broken([](nlohmann::json& j) { j["oracles"][2]["offenders"][0].erase("cell_ids"); }));
  EXPECT_TRUE(broken([](nlohmann::json& j) { j["oracles"][2]["offenders"][0]["cells"][0] = "1"; }));
  EXPECT_TRUE(broken([](nlohmann::json& j) { j["oracles"][0]["measures"]["x"] = "1"; }));
  EXPECT_FALSE(broken([](nlohmann::json& j) { j["max_offenders"] = "all"; }));
}

}  // namespace
}  // namespace nhmd::test
