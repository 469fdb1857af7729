// `nhmd orient IN OUT` end to end (README "Orientation"): the surface Gmsh's built-in kernel
// makes by extrusion (data/orient/extruded-box.geo), refused by `insert` and `inside`, is
// oriented outward and then inserted; tags and cell data kept; a non-orientable surface is
// refused with exit 1 and nothing written; usage and input errors before any output.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "generators/box.hpp"
#include "io/mesh_io.hpp"
#include "mesh/surface_orientation.hpp"
#include "support/files.hpp"

namespace nhmd {
namespace {

using test::run_command;
using test::shell_quote;
using ::testing::HasSubstr;

const std::string kBox = std::string(NHMD_SOURCE_DIR) + "/data/orient/extruded-box.msh";

test::CommandResult nhmd(const std::string& args) {
  return run_command(fmt::format("{} {} 2>&1", NHMD_CLI, args));
}

TEST(OrientCli, GmshExtrudedBoxIsRefusedThenOrientedThenInserted) {
  test::TempDir tmp;
  const MeshArrays box = io::read_mesh(kBox);
  ASSERT_EQ(judge_surface_edges(polygons_of_2d_cells(box)).inconsistent.size(), 20u);  // as issue 17 found it
  const std::string target = tmp / "target.vtk";
  io::write_mesh(target, gen::hex_box({{-1, -1, -1}, {2, 2, 2}, {6, 6, 6}}));
  std::ofstream(tmp / "p.txt") << "0.5 0.5 0.5\n";

  auto r = nhmd(fmt::format("insert {} {} -o {}", target, kBox, tmp / "refused.vtu"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("surface_misoriented"));
  EXPECT_FALSE(std::filesystem::exists(tmp / "refused.vtu"));
  r = nhmd(fmt::format("inside {} {}", kBox, tmp / "p.txt"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("not consistently oriented: 20 edges"));

  const std::string oriented = tmp / "oriented.msh";
  r = nhmd(fmt::format("orient {} {}", kBox, oriented));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("1 component(s), 400 2D cells"));
  EXPECT_THAT(r.output, HasSubstr("closed, 400 2D cells"));
  EXPECT_THAT(r.output, HasSubstr("positive enclosed volume"));
  const MeshArrays o = io::read_mesh(oriented);
  EXPECT_TRUE(judge_surface_edges(polygons_of_2d_cells(o)).consistent());
  EXPECT_EQ(o.points, box.points);
  EXPECT_EQ(o.cell_data, box.cell_data);  // physical and elementary tags
  for (std::size_t c = 0; c < o.num_cells(); ++c) {
    EXPECT_EQ(o.cell_file_id(c), box.cell_file_id(c)) << c;  // element tags
    EXPECT_EQ(o.cell(c)[0], box.cell(c)[0]) << c;          // a reversed cell keeps its first node
  }
  r = nhmd(fmt::format("inside {} {}", oriented, tmp / "p.txt"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "inside\n");

  const std::string out = tmp / "out.vtu";
  r = nhmd(fmt::format("insert {} {} -o {} --quiet", target, oriented, out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
#if defined(NHMD_HAVE_REFERENCE)
  r = nhmd(fmt::format("check {} --target {} --tool {} --quiet", out, target, oriented));
  EXPECT_EQ(r.exit_code, 0) << r.output;
#endif
  // Orienting an oriented surface changes nothing.
  r = nhmd(fmt::format("orient {} {}", oriented, tmp / "again.msh"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("0 reversed"));
  EXPECT_EQ(io::read_mesh(tmp / "again.msh").connectivity, o.connectivity);
}

TEST(OrientCli, NonOrientableIsExitOneAndNothingWritten) {
  test::TempDir tmp;
  MeshArrays m;  // a Moebius strip of six quads
  for (int i = 0; i < 6; ++i) {
    const double a = 2 * M_PI * i / 6;
    m.points.push_back({2 * std::cos(a), 2 * std::sin(a), -0.5});
    m.points.push_back({2 * std::cos(a), 2 * std::sin(a), 0.5});
  }
  for (index_t b = 0; b < 10; b += 2) m.add_cell(CellType::quadrilateral, {b, b + 2, b + 3, b + 1});
  m.add_cell(CellType::quadrilateral, {10, 1, 0, 11});
  const std::string in = tmp / "moebius.vtk";
  io::write_mesh(in, m);
  const auto r = nhmd(fmt::format("orient {} {}", in, tmp / "out.vtk"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("non_orientable"));
  EXPECT_THAT(r.output, HasSubstr("nothing written"));
  EXPECT_FALSE(std::filesystem::exists(tmp / "out.vtk"));
}

TEST(OrientCli, UsageAndInputErrors) {
  test::TempDir tmp;
  auto r = nhmd(fmt::format("orient {} {}", kBox, tmp / "out.xyz"));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  r = nhmd(fmt::format("orient {} {}", tmp / "missing.msh", tmp / "no-such-folder/out.vtk"));
  EXPECT_EQ(r.exit_code, 3) << r.output;  // OUT is checked before IN is read
  r = nhmd(fmt::format("orient {} {}", tmp / "missing.msh", tmp / "out.vtk"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const std::string vol = tmp / "hexes.vtk";
  io::write_mesh(vol, gen::hex_box({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}));
  r = nhmd(fmt::format("orient {} {}", vol, tmp / "out.vtk"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("no 2D cells"));
  EXPECT_FALSE(std::filesystem::exists(tmp / "out.vtk"));
}

}  // namespace
}  // namespace nhmd
