// `nhmd insert` end to end: output written with origin data, byte-identical reruns, the JSON
// report, --quiet, and the documented exit codes (2 open tool, 1 failed check or a volume tool that
// meets the target's boundary, part 3), and a volume insertion (paper 3.3) with its report.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "support/files.hpp"
#include "support/insert_cases.hpp"
#include "io/mesh_io.hpp"
#include "test_data.hpp"

namespace nhmd::test {
namespace {

namespace fs = std::filesystem;

using Dir = TempDir;  // support/files.hpp

struct CliRun {
  int code = -1;
  std::string err;
};
CliRun run(const std::string& args, const Dir& d) {
  const std::string err = d / "stderr.txt";
  const int rc = std::system((std::string(NHMD_CLI) + " " + args + " 2> " + err).c_str());
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, ss.str()};
}
std::string slurp(const std::string& p) { return read_text_file(p); }

TEST(InsertCli, WritesOutputReportAndSameBytesTwice) {
  const Dir d;
  io::write_mesh(d / "plane.vtk", plane_grid(12, 0, 1, 0.5));
  io::write_mesh(d / "box.vtk", hex_tool({0.3, 0.35, 0.2}, {0.7, 0.66, 0.8}, {3, 3, 3}));
  for (const char* out : {"a.vtk", "b.vtk", "c.msh", "d.msh"}) {
    const CliRun r = run(fmt::format("insert {} {} -o {} --report {} --quiet", d / "plane.vtk", d / "box.vtk", d / out,
                                  d / "report.json"),
                      d);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "");  // --quiet, and no warning
  }
  EXPECT_EQ(slurp(d / "a.vtk"), slurp(d / "b.vtk"));
  EXPECT_EQ(slurp(d / "c.msh"), slurp(d / "d.msh"));
  const MeshArrays out = io::read_mesh(d / "a.vtk");
  const MeshArrays target = io::read_mesh(d / "plane.vtk"), tool = io::read_mesh(d / "box.vtk");
  const auto bad = check_insertion(target, tool, out);
  EXPECT_TRUE(bad.empty()) << (bad.empty() ? "" : bad.front());
  const auto j = nlohmann::json::parse(slurp(d / "report.json"));
  EXPECT_TRUE(j.at("ok").get<bool>());
  EXPECT_GT(j.at("cells").at("removed").at("quad").get<int>(), 0);
  EXPECT_GT(j.at("cells").at("added").at("triangle").get<int>(), 0);
  EXPECT_EQ(j.at("cells").at("output").get<std::size_t>(), out.num_cells());
  EXPECT_GE(j.at("timings").size(), 5u);
  EXPECT_TRUE(j.at("failures").empty());
}

TEST(InsertCli, VolumeToolMeetingTheTargetBoundaryIsReportedNotWritten) {
  // A 2x2x2 hex box: every cell around the ball touches the box's boundary (part 3, issue 14).
  const Dir d;
  io::write_mesh(d / "vol.vtk", hex_tool({0, 0, 0}, {1, 1, 1}, {2, 2, 2}));
  io::write_mesh(d / "ball.vtk", uv_sphere({0.5, 0.5, 0.5}, 0.2, 4, 6));
  const CliRun r = run(fmt::format("insert {} {} -o {} --report {}", d / "vol.vtk", d / "ball.vtk", d / "o.vtk",
                                   d / "r.json"),
                       d);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("target's boundary"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "o.vtk"));
  const auto j = nlohmann::json::parse(slurp(d / "r.json"));
  EXPECT_FALSE(j.at("ok").get<bool>());
  EXPECT_TRUE(j.at("output").is_null());
}

TEST(InsertCli, VolumeTargetInsertsWithItsReport) {
  const Dir d;
  io::write_mesh(d / "vol.vtk", hex_tool({0, 0, 0}, {1, 1, 1}, {8, 8, 8}));
  io::write_mesh(d / "ball.vtk", uv_sphere({0.5, 0.5, 0.5}, 0.2, 8, 12));
  const CliRun r = run(fmt::format("insert {} {} -o {} --report {}", d / "vol.vtk", d / "ball.vtk", d / "o.vtk",
                                   d / "r.json"),
                       d);
  ASSERT_EQ(r.code, 0) << r.err;
  const MeshArrays out = io::read_mesh(d / "o.vtk");
  const MeshArrays target = io::read_mesh(d / "vol.vtk"), tool = io::read_mesh(d / "ball.vtk");
  const auto bad = reference_check(target, tool, out);  // the oracles (empty where they are not built)
  EXPECT_TRUE(bad.empty()) << joined(bad);
  const auto j = nlohmann::json::parse(slurp(d / "r.json"));
  EXPECT_TRUE(j.at("ok").get<bool>());
  EXPECT_GT(j.at("cells").at("removed").at("hexahedron").get<int>(), 0);
  EXPECT_FALSE(j.at("cells").at("added").empty());
  const auto& v = j.at("volume");
  EXPECT_GT(v.at("front").at("side_triangles").get<int>() + v.at("front").at("side_quads").get<int>(), 0);
  EXPECT_FALSE(v.at("filler_quality").empty());
  for (const auto& [type, q] : v.at("filler_quality").items()) {
    EXPECT_GT(q.at("min_scaled_jacobian").get<double>(), 0.0) << type;
    EXPECT_LE(q.at("min_scaled_jacobian").get<double>(), q.at("mean_scaled_jacobian").get<double>()) << type;
  }
  std::size_t modified = 0;
  for (const auto& [type, n] : j.at("cells").at("modified").items()) modified += n.get<std::size_t>();
  std::size_t origin1 = 0;
  for (auto o : out.cell_data.at("origin")) origin1 += o == 1;
  EXPECT_EQ(modified, origin1);
}

TEST(InsertCli, OpenToolIsBadInput) {
  const Dir d;
  io::write_mesh(d / "plane.vtk", plane_grid(4, 0, 1, 0.5));
  const std::string camel = test::data_surface("camelhead-standin.off");
  const CliRun r = run(fmt::format("insert {} {} -o {}", d / "plane.vtk", camel, d / "o.vtk"), d);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("camelhead-standin.off"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("open"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "o.vtk"));
}

// A case where the connection fails (found by the random property): a coarse sphere off the
// crossing line of two planes, where every shortest-path fan at a non-manifold node of the
// terminal loop would cross a filler or the other plane. The failure is reported with its
// evidence, exit 1, and no output is written.
TEST(InsertCli, FailedSelfCheckWritesNothingAndExits1) {
  const Dir d;
  io::write_mesh(d / "cross.vtk", crossing_planes(6));
  io::write_mesh(d / "ball.vtk", uv_sphere({24 / 64.0, 0.34, 0.33}, 0.2, 3, 4));
  // The paper's connection alone (--room-rounds 0) fails on this case...
  const CliRun r = run(fmt::format("insert {} {} -o {} --report {} --room-rounds 0", d / "cross.vtk", d / "ball.vtk",
                                   d / "o.vtk", d / "r.json"),
                       d);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("free of crossings"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("open filler edge"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "o.vtk"));
  const auto j = nlohmann::json::parse(slurp(d / "r.json"));
  EXPECT_FALSE(j.at("ok").get<bool>());
  EXPECT_FALSE(j.at("failures").empty());
  EXPECT_EQ(j.at("removal").at("room_rounds").get<int>(), 0);
  // ...and succeeds once the hole may grow around the failing nodes (the default).
  const CliRun ok = run(fmt::format("insert {} {} -o {} --report {}", d / "cross.vtk", d / "ball.vtk", d / "o.vtk",
                                    d / "r.json"),
                        d);
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_TRUE(fs::exists(d / "o.vtk"));
  const auto k = nlohmann::json::parse(slurp(d / "r.json"));
  EXPECT_TRUE(k.at("ok").get<bool>());
  EXPECT_GE(k.at("removal").at("room_rounds").get<int>(), 1);
  EXPECT_GT(k.at("removal").at("room").get<int>(), 0);
}

#ifdef NHMD_HAVE_REFERENCE
// The independent oracles of reference/ (nhmd check --target --tool) on generated cases.
TEST(InsertCli, OutputsPassTheReferenceCheck) {
  const Dir d;
  struct Case {
    std::string name;
    MeshArrays target, tool;
  };
  const std::vector<Case> cases = {
      {"quad_plane_box", plane_grid(16, 0, 1, 0.5), hex_tool({0.3, 0.35, 0.2}, {0.7, 0.66, 0.8}, {3, 3, 3})},
      {"tri_plane_sphere", plane_grid(16, -1, 1, 0.05, true), uv_sphere({0.02, -0.03, 0}, 0.55, 10, 16)},
      {"crossing_planes_box", crossing_planes(12), hex_tool({0.3, 0.28, 0.29}, {0.72, 0.7, 0.68}, {3, 3, 3})},
      {"lines_box", line_grid(8, 2), hex_tool({0.33, 0.35, 0.31}, {0.75, 0.69, 0.72}, {3, 3, 3})}};
  for (const Case& c : cases) {
    io::write_mesh(d / (c.name + "_t.vtk"), c.target);
    io::write_mesh(d / (c.name + "_s.vtk"), c.tool);
    const CliRun r = run(fmt::format("insert {} {} -o {} --quiet", d / (c.name + "_t.vtk"), d / (c.name + "_s.vtk"),
                                     d / (c.name + "_o.vtk")),
                         d);
    ASSERT_EQ(r.code, 0) << c.name << ": " << r.err;
    const CliRun k = run(fmt::format("check {} --target {} --tool {} > {}", d / (c.name + "_o.vtk"),
                                     d / (c.name + "_t.vtk"), d / (c.name + "_s.vtk"), d / "check.txt"),
                         d);
    EXPECT_EQ(k.code, 0) << c.name << ": " << slurp(d / "check.txt") << k.err;
  }
}
#endif

}  // namespace
}  // namespace nhmd::test
