// `nhmd check` end to end: exit codes 0 (pass), 1 (violations), 2 (bad input), 3 (usage); the
// JSON report and the violations mesh.
#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "io/mesh_io.hpp"
#include "mesh_cases.hpp"
#include "report_schema.hpp"
#include "support/files.hpp"

namespace nhmd::test {
namespace {
namespace fs = std::filesystem;

struct CliDir {
  TempDir dir;  // support/files.hpp
  std::string path(const std::string& f) const { return dir.file(f); }
  int run(const std::string& args) const {
    const std::string cmd = std::string(NHMD_CLI) + " check " + args + " > '" + path("out.txt") + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  }
};

TEST(CheckCli, ExitCodesJsonAndViolations) {
  CliDir d;
  io::write_mesh(d.path("good.vtk"), hybrid_box());
  EXPECT_EQ(d.run(d.path("good.vtk") + " --json " + d.path("good.json")), 0);
  nlohmann::json j = nlohmann::json::parse(std::ifstream(d.path("good.json")));
  expect_valid_check_report(j, "good");
  EXPECT_EQ(j["schema"], "nhmd-check");
  EXPECT_EQ(j["schema_version"], 3);
  EXPECT_TRUE(j["passed"].get<bool>());
  EXPECT_EQ(j["oracles"].size(), 3u);

  Builder b;
  b.hex({0, 0, 0}, {1, 1, 1});
  b.cell(CellType::tetrahedron, {{0.4, 0.4, 0.4}, {0.6, 0.4, 0.4}, {0.4, 0.6, 0.4}, {0.4, 0.4, 0.6}});
  io::write_mesh(d.path("bad.vtk"), b.m);
  EXPECT_EQ(d.run(d.path("bad.vtk") + " --json " + d.path("bad.json") + " --violations " + d.path("bad_v.vtk")), 1);
  j = nlohmann::json::parse(std::ifstream(d.path("bad.json")));
  expect_valid_check_report(j, "bad");
  EXPECT_FALSE(j["passed"].get<bool>());
  EXPECT_EQ(j["oracles"][2]["offenders"][0]["kind"], "cells_overlap");
  const MeshArrays v = io::read_mesh(d.path("bad_v.vtk"));
  EXPECT_EQ(v.num_cells(), 2u);
  EXPECT_EQ(v.cell_data.at("oracle"), (std::vector<std::int64_t>{2, 2}));

  std::ofstream(d.path("broken.vtk")) << "# vtk DataFile Version 4.2\nbroken\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 9";
  EXPECT_EQ(d.run(d.path("broken.vtk")), 2);
  EXPECT_EQ(d.run(d.path("good.vtk") + " --target " + d.path("good.vtk")), 3);  // --tool missing
  EXPECT_EQ(d.run("--no-such-option"), 3);
}

// --validity: the corpus's folded hex fails the default whole-cell rule naming the cell's
// fault, passes Verdict's corner rule, and an unknown rule is a usage error.
TEST(CheckCli, ValidityRules) {
  CliDir d;
  const std::string hex = std::string(NHMD_SOURCE_DIR) + "/corpus/cases/folded-hex.vtk";
  const auto out = [&] { return std::string(std::istreambuf_iterator<char>(std::ifstream(d.path("out.txt")).rdbuf()), {}); };
  EXPECT_EQ(d.run(hex), 1);
  EXPECT_NE(out().find("negative_jacobian 1"), std::string::npos) << out();
  EXPECT_NE(out().find("min_jacobian_ratio.hexahedron -0.0327"), std::string::npos) << out();
  EXPECT_EQ(d.run(hex + " --validity whole-cell"), 1);
  EXPECT_EQ(d.run(hex + " --validity corners"), 0) << out();
  EXPECT_EQ(out().find("min_jacobian_ratio"), std::string::npos) << out();
  EXPECT_EQ(d.run(hex + " --validity sampled"), 3);
}

// The corpus's line and surface insertions, made by `nhmd insert`, pass `nhmd check` with the
// target and the tool: the insertion oracle's line form (paper-fig6) and surface form
// (paper-fig7, and paper-fig13 whose tubes cross the hull's open end: bridging edges).
TEST(CheckCli, CorpusLineAndSurfaceInsertionsPass) {
  CliDir d;
  for (const char* id : {"paper-fig6", "paper-fig7", "paper-fig13"}) {
    const std::string cases = std::string(NHMD_SOURCE_DIR) + "/corpus/cases/" + id;
    const std::string target = cases + ".target.vtk", tool = cases + ".tool.vtk", out = d.path("out.vtk");
    const std::string ins = std::string(NHMD_CLI) + " insert '" + target + "' '" + tool + "' -o '" + out + "' --quiet";
    ASSERT_EQ(std::system(ins.c_str()), 0) << ins;
    EXPECT_EQ(d.run(out + " --target " + target + " --tool " + tool + " --json " + d.path("r.json")), 0)
        << id << "\n" << std::ifstream(d.path("out.txt")).rdbuf();
    const nlohmann::json j = nlohmann::json::parse(std::ifstream(d.path("r.json")));
    expect_valid_check_report(j, id);
    const auto& m = j["oracles"][3]["tallies"];
    EXPECT_EQ(j["oracles"][3]["oracle"], "insertion");
    // Fillers of every dimension are counted, as integers: the output's origin = 3 cells by
    // dimension, counted here from the file.
    const MeshArrays o = io::read_mesh(out);
    std::array<std::size_t, 4> fill{};
    for (std::size_t c = 0; c < o.num_cells(); ++c)
      if (o.cell_data.at("origin")[c] == 3) ++fill[static_cast<std::size_t>(dimension(o.cell_types[c]))];
    EXPECT_GT(fill[1] + fill[2], 0u) << id;
    for (int dim = 1; dim <= 3; ++dim) {
      const auto& n = m["filler_cells." + std::to_string(dim) + "d"];
      EXPECT_TRUE(n.is_number_unsigned()) << id << " " << n;
      EXPECT_EQ(n, fill[static_cast<std::size_t>(dim)]) << id << " dim " << dim;
    }
    EXPECT_EQ(m["filler_cells"], fill[1] + fill[2] + fill[3]) << id;
    for (const auto& oracle : j["oracles"]) {
      for (const auto& [k, n] : oracle["tallies"].items()) EXPECT_TRUE(n.is_number_unsigned()) << k << " " << n;
      for (const auto& [k, x] : oracle["measures"].items()) EXPECT_TRUE(x.is_number_float()) << k << " " << x;
    }
    if (std::string(id) == "paper-fig6") {
      EXPECT_GT(m["line_loose_ends_on_tool"].get<double>(), 0) << id;
    } else {
      EXPECT_GT(m["surface_open_edges_on_tool"].get<double>(), 0) << id;
      EXPECT_GT(m["surface_open_edges_on_target_boundary"].get<double>(), 0) << id;
    }
  }
}

}  // namespace
}  // namespace nhmd::test
