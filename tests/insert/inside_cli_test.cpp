// `nhmd inside SURFACE POINTS`: output words in order, blank/comment lines, a volume tool,
// bad point lines (exit 2 with file:line), open surfaces (exit 2 naming the open edges).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

#include "generators/box.hpp"
#include "inside_shapes_test.hpp"
#include "io/mesh_io.hpp"
#include "support/files.hpp"
#include "test_data.hpp"

namespace nhmd {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using CliResult = test::CommandResult;  // support/files.hpp: stdout and stderr (2>&1 below)

CliResult run(const std::string& args) { return test::run_command(std::string(NHMD_CLI) + " " + args + " 2>&1"); }

class InsideCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("nhmd_inside_cli_" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name, const std::string& content) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << content;
    return path;
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(InsideCli, OneWordPerPointLineInOrder) {
  const std::string surf = path("cube.vtk");
  io::write_mesh(surf, test::quad_box_surface({0, 0, 0}, {1, 1, 1}, 2));
  const std::string pts = file("p.txt", "0.5 0.5 0.5\n\n# a comment\n2 0 0\n  1\t1 1  \r\n0 0.5 0.5\n-0.5 0.5 0.5");
  const CliResult r = run("inside " + surf + " " + pts);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "inside\noutside\nboundary\nboundary\noutside\n");
}

TEST_F(InsideCli, VolumeToolUsesItsBoundary) {
  const std::string vol = path("hex.msh");
  io::write_mesh(vol, gen::hex_box({{0, 0, 0}, {2, 2, 2}, {2, 2, 2}}));
  const CliResult r = run("inside " + vol + " " + file("p.txt", "1 1 1\n1 1 2\n3 1 1\n"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "inside\nboundary\noutside\n");
}

TEST_F(InsideCli, BadPointLinesExitWith2AndFileLine) {
  const std::string surf = path("cube.vtk");
  io::write_mesh(surf, test::quad_box_surface({0, 0, 0}, {1, 1, 1}, 1));
  for (const std::string& bad : {std::string("1 2"), std::string("1 2 3 4"), std::string("1 2 x"),
                                 std::string("1 2 nan"), std::string("1 2 1e999"), std::string("1,2,3")}) {
    const std::string pts = file("bad.txt", "0 0 0\n\n" + bad + "\n");
    const CliResult r = run("inside " + surf + " " + pts);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr(pts + ":3:")) << bad;
  }
}

TEST_F(InsideCli, OpenSurfaceExitsWith2NamingTheOpenEdges) {
  // The stand-in has 56 open edges, as the original camelhead.off has.
  const std::string camel = test::data_surface("camelhead-standin.off");
  const CliResult r = run("inside " + camel + " " + file("p.txt", "0 0 0\n"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("not closed: 56 open edges"));
}

TEST_F(InsideCli, MissingFilesAndHelp) {
  EXPECT_EQ(run("inside " + path("none.vtk") + " " + path("none.txt")).exit_code, 2);
  EXPECT_EQ(run("inside").exit_code, 3);
  const CliResult h = run("inside --help");
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_THAT(h.output, HasSubstr("SURFACE"));
  EXPECT_THAT(h.output, HasSubstr("POINTS"));
}

}  // namespace
}  // namespace nhmd
