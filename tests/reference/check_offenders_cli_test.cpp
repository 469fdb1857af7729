// `nhmd check --max-offenders N|all` (issue 17): the text shows 5 offenders per oracle by default
// and says how many it left out and how to see them; the JSON keeps 100 by default and says per
// oracle whether it was cut ("truncated") and how many there are ("offenders_total").
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "io/mesh_io.hpp"
#include "mesh_cases.hpp"
#include "report_schema.hpp"
#include "support/files.hpp"

namespace nhmd::test {
namespace {

// `n` disjoint inverted tets: the validity oracle finds more than 100 violations for n = 30.
MeshArrays inverted_tets(int n) {
  Builder b;
  for (int i = 0; i < n; ++i) {
    const double x = 2.0 * i;
    b.cell(CellType::tetrahedron, {{x, 0, 0}, {x, 1, 0}, {x + 1, 0, 0}, {x, 0, 1}});
  }
  return b.m;
}

struct Report {
  int code = -1;
  std::string text;
  nlohmann::json json;
};

Report check(const TempDir& d, const std::string& args) {
  const std::string json = d / "r.json";
  const CommandResult c = run_command(std::string(NHMD_CLI) + " check " + shell_quote(d / "m.vtk") + " --json " +
                                      shell_quote(json) + " " + args + " 2>&1");
  Report r{c.exit_code, c.output, {}};
  r.json = nlohmann::json::parse(read_text_file(json));
  expect_valid_check_report(r.json, args);
  return r;
}

std::size_t count_of(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

const nlohmann::json& validity(const Report& r) {
  EXPECT_EQ(r.json["oracles"][0]["oracle"], "validity");
  return r.json["oracles"][0];
}

TEST(CheckOffendersCli, DefaultCapsAreSaidOutLoud) {
  TempDir d;
  io::write_mesh(d / "m.vtk", inverted_tets(130));
  const Report r = check(d, "");
  ASSERT_EQ(r.code, 1) << r.text;
  const nlohmann::json& v = validity(r);
  const std::size_t total = v["violations"].get<std::size_t>();
  ASSERT_GT(total, 100u) << r.text;
  EXPECT_EQ(v["offenders_total"].get<std::size_t>(), total);
  EXPECT_EQ(v["offenders"].size(), 100u);
  EXPECT_TRUE(v["truncated"].get<bool>());
  EXPECT_EQ(r.json["max_offenders"], 100);
  EXPECT_EQ(count_of(r.text, ": inverted (all 4 corner tets negative)"), 5u) << r.text;
  EXPECT_NE(r.text.find("  ... and " + std::to_string(total - 5) + " more (--max-offenders all to see them)\n"),
            std::string::npos)
      << r.text;
  // Oracles that found nothing say nothing more and are not truncated.
  EXPECT_FALSE(r.json["oracles"][2]["truncated"].get<bool>());
  EXPECT_EQ(r.json["oracles"][2]["offenders_total"], 0);
  EXPECT_EQ(count_of(r.text, "more (--max-offenders"), 1u) << r.text;
}

TEST(CheckOffendersCli, FewOffendersAreNotTruncatedInTheJson) {
  TempDir d;
  io::write_mesh(d / "m.vtk", inverted_tets(8));
  const Report r = check(d, "");
  const nlohmann::json& v = validity(r);
  const std::size_t total = v["violations"].get<std::size_t>();
  ASSERT_GT(total, 5u);
  ASSERT_LE(total, 100u);
  EXPECT_EQ(v["offenders"].size(), total);
  EXPECT_FALSE(v["truncated"].get<bool>());
  EXPECT_NE(r.text.find("... and " + std::to_string(total - 5) + " more"), std::string::npos) << r.text;
}

TEST(CheckOffendersCli, MaxOffendersSetsTextAndJson) {
  TempDir d;
  io::write_mesh(d / "m.vtk", inverted_tets(30));
  Report r = check(d, "--max-offenders 3 --violations " + shell_quote(d / "v.vtu"));
  ASSERT_EQ(r.code, 1) << r.text;
  std::size_t total = validity(r)["violations"].get<std::size_t>();
  EXPECT_EQ(validity(r)["offenders"].size(), 3u);
  EXPECT_TRUE(validity(r)["truncated"].get<bool>());
  EXPECT_EQ(r.json["max_offenders"], 3);
  EXPECT_EQ(count_of(r.text, ": inverted (all 4 corner tets negative)"), 3u) << r.text;
  EXPECT_NE(r.text.find("... and " + std::to_string(total - 3) + " more"), std::string::npos) << r.text;
  // The violations mesh: the kept offenders (cell data "offender": 0, 1, 2).
  const MeshArrays vm = io::read_mesh(d / "v.vtu");
  const auto& off = vm.cell_data.at("offender");
  EXPECT_EQ(std::set<std::int64_t>(off.begin(), off.end()), (std::set<std::int64_t>{0, 1, 2}));

  r = check(d, "--max-offenders all");
  total = validity(r)["violations"].get<std::size_t>();
  EXPECT_EQ(validity(r)["offenders"].size(), total);
  EXPECT_FALSE(validity(r)["truncated"].get<bool>());
  EXPECT_EQ(r.json["max_offenders"], "all");
  EXPECT_EQ(count_of(r.text, ": inverted (all 4 corner tets negative)"), total) << r.text;
  EXPECT_EQ(r.text.find("more (--max-offenders"), std::string::npos) << r.text;

  for (const char* bad : {"-1", "x", "3.5", ""}) {
    const CommandResult c = run_command(std::string(NHMD_CLI) + " check " + shell_quote(d / "missing.vtk") +
                                        " --max-offenders '" + bad + "' 2>&1");
    EXPECT_EQ(c.exit_code, 3) << bad << "\n" << c.output;
  }
}

}  // namespace
}  // namespace nhmd::test
