// Isolated nodes (issue 17): `nhmd check` counts them (tally isolated_nodes, text and JSON) and
// names each by the file's number as a warning: the check still passes (README "Isolated nodes").
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <string>

#include "mesh_cases.hpp"
#include "reference/conformity.hpp"
#include "report_schema.hpp"
#include "support/files.hpp"

namespace nhmd::test {
namespace {

// Two hexes (node tags 1001.., element tags 501, 502) and `isolated` nodes no cell uses (tags 2001..).
std::string msh_with_isolated_nodes(int isolated) {
  MeshArrays m;
  Builder b;
  b.hex({0, 0, 0}, {1, 1, 1});
  b.hex({1, 0, 0}, {2, 1, 1});
  const std::size_t n = b.m.num_points();
  std::string s = fmt::format("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n2 {} 1001 {}\n3 1 0 {}\n", n + isolated,
                              2000 + isolated, n);
  for (std::size_t i = 0; i < n; ++i) s += std::to_string(1001 + i) + "\n";
  for (const auto& p : b.m.points) s += fmt::format("{} {} {}\n", p[0], p[1], p[2]);
  s += fmt::format("0 7 0 {}\n", isolated);
  for (int i = 0; i < isolated; ++i) s += std::to_string(2001 + i) + "\n";
  for (int i = 0; i < isolated; ++i) s += fmt::format("{} 5 5\n", i);
  s += "$EndNodes\n$Elements\n1 2 501 502\n3 1 5 2\n";
  for (std::size_t c = 0; c < 2; ++c) {
    s += std::to_string(501 + c);
    for (index_t k : b.m.cell(c)) s += " " + std::to_string(1001 + k);
    s += "\n";
  }
  return s + "$EndElements\n";
}

struct CheckRun {
  int code;
  nlohmann::json json;
  std::string text;
};
CheckRun check(const TempDir& d, const std::string& file, const std::string& options = "") {
  const std::string err = d / "stderr.txt";
  const CommandResult r = run_command(std::string(NHMD_CLI) + " check " + shell_quote(file) + " --quiet --json - " +
                                      options + " 2> " + shell_quote(err));
  return {r.exit_code, r.exit_code <= 1 ? nlohmann::json::parse(r.output) : nlohmann::json{}, read_text_file(err)};
}

TEST(IsolatedNodesCli, CountedAndNamedAsWarningsTheCheckPasses) {
  TempDir d;
  write_text_file(d / "m.msh", msh_with_isolated_nodes(3));
  CheckRun r = check(d, d / "m.msh");
  ASSERT_EQ(r.code, 0) << r.text;  // a warning, not a violation
  expect_valid_check_report(r.json, "isolated");
  const auto& conf = r.json["oracles"][1];
  ASSERT_EQ(conf["oracle"], "conformity");
  EXPECT_TRUE(conf["passed"].get<bool>());
  EXPECT_EQ(conf["tallies"]["isolated_nodes"], 3);
  EXPECT_EQ(conf["warnings_total"], 3);
  ASSERT_EQ(conf["warnings"].size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const auto& w = conf["warnings"][i];
    EXPECT_EQ(w["kind"], "isolated_node");
    EXPECT_EQ(w["node_ids"], nlohmann::json::array({2001 + i}));  // the file's tags
    EXPECT_EQ(w["nodes"], nlohmann::json::array({12 + i}));       // the positions
    EXPECT_EQ(w["points"][0], (nlohmann::json{i, 5, 5}));
  }
  EXPECT_NE(r.text.find("isolated_nodes 3"), std::string::npos) << r.text;
  EXPECT_NE(r.text.find("warning: node 2001 (position 12) is used by no cell"), std::string::npos) << r.text;
  EXPECT_NE(r.text.find("check: PASS"), std::string::npos) << r.text;

  // The cap of --max-offenders holds for warnings too, and the text says how many it left out.
  r = check(d, d / "m.msh", "--max-offenders 1");
  ASSERT_EQ(r.code, 0) << r.text;
  EXPECT_EQ(r.json["oracles"][1]["warnings"].size(), 1u);
  EXPECT_EQ(r.json["oracles"][1]["warnings_total"], 3);
  EXPECT_NE(r.text.find("... and 2 more warning(s)"), std::string::npos) << r.text;

  // None: the tally is there, 0, and nothing is warned.
  write_text_file(d / "none.msh", msh_with_isolated_nodes(0));
  r = check(d, d / "none.msh");
  ASSERT_EQ(r.code, 0) << r.text;
  EXPECT_EQ(r.json["oracles"][1]["tallies"]["isolated_nodes"], 0);
  EXPECT_EQ(r.json["oracles"][1]["warnings_total"], 0);
  EXPECT_EQ(r.text.find("warning:"), std::string::npos) << r.text;
}

TEST(IsolatedNodes, ConformityWarnsAndPasses) {
  MeshArrays m = unit_hex();
  m.points.push_back({5, 5, 5});
  const ref::Verdict v = ref::check_conformity(m);
  EXPECT_TRUE(v.passed());
  EXPECT_EQ(v.tallies.at("isolated_nodes"), 1u);
  ASSERT_EQ(v.warnings.size(), 1u);
  EXPECT_EQ(v.warnings[0].nodes, std::vector<index_t>{static_cast<index_t>(m.num_points() - 1)});
}

}  // namespace
}  // namespace nhmd::test
