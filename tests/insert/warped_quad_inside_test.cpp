// The warped-quad rule in src (insert/inside.hpp, detection): the region between the two
// triangulations of a warped tool quad counts as tool, whichever diagonal the smallest node id
// picks. The same exact points as tests/reference/warped_quad_test.cpp on a hex with one raised
// top corner (both numberings); the tets of every warped quad of a twisted hex box (its top
// turned by 30 degrees) and of a jittered hex cylinder; detection removes a target line whose
// node lies between the triangulations; `nhmd inside` answers by the rule.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "generators/box.hpp"
#include "generators/catalog.hpp"
#include "geometry/predicates.hpp"
#include "insert/context.hpp"
#include "insert/detect.hpp"
#include "insert/inside.hpp"
#include "insert/tool_surface.hpp"
#include "io/mesh_io.hpp"
#include "support/warped_hex.hpp"

namespace nhmd::insert {
namespace {
using P = geo::Point3;

using test::twisted_hex;

TEST(WarpedQuadInside, RaisedCornerBothDiagonals) {
  for (bool lower : {false, true}) {
    const ToolSurface s = build_tool_surface(twisted_hex(lower), "tool");
    ASSERT_EQ(s.warped_quads.size(), 1u);
    const InsideTest in(s);
    const std::string tag = lower ? "split 5-7: " : "split 4-6: ";
    EXPECT_EQ(in.classify({0.5, 0.5, 1.0625}), Side::inside) << tag << "between the triangulations";
    EXPECT_EQ(in.classify({0.5, 0.5, 1.125}), Side::boundary) << tag << "on diagonal 4-6";
    EXPECT_EQ(in.classify({0.5, 0.5, 1.0}), Side::boundary) << tag << "on diagonal 5-7";
    EXPECT_EQ(in.classify({0.75, 0.25, 1.0625}), Side::boundary) << tag << "on triangle 4 5 6";
    EXPECT_EQ(in.classify({0.25, 0.75, 1.0625}), Side::boundary) << tag << "on triangle 4 6 7";
    EXPECT_EQ(in.classify({0.75, 0.75, 1.125}), Side::boundary) << tag << "on triangle 5 6 7";
    EXPECT_EQ(in.classify({0.25, 0.25, 1.0}), Side::boundary) << tag << "on triangle 5 7 4";
    EXPECT_EQ(in.classify({0.5, 0.5, 1.2}), Side::outside) << tag << "above the sliver";
    EXPECT_EQ(in.classify({0.5, 0.5, 0.9}), Side::inside) << tag << "below the sliver";
    EXPECT_EQ(in.classify({0.75, 0.25, 1.0625 + 0x1p-20}), Side::outside) << tag << "just above triangle 4 5 6";
    EXPECT_EQ(in.classify({0.25, 0.25, 1.0 - 0x1p-20}), Side::inside) << tag << "just below triangle 5 7 4";
  }
}

// Every warped quad: the centre of its corners' tet (checked strictly inside, exactly) is
// inside, its corners are on the boundary.
// The same rule for a closed shell of quads (a surface tool): its warped top quad's tet is tool.
TEST(WarpedQuadInside, ClosedQuadShellBothDiagonals) {
  for (bool lower : {false, true}) {
    const ToolSurface s = build_tool_surface(test::twisted_quad_shell(lower), "tool");
    ASSERT_EQ(s.warped_quads.size(), 1u);
    const InsideTest in(s);
    const std::string tag = lower ? "shell, split 5-7: " : "shell, split 4-6: ";
    EXPECT_EQ(in.classify({0.5, 0.5, 1.0625}), Side::inside) << tag << "between the triangulations";
    EXPECT_EQ(in.classify({0.5, 0.5, 1.125}), Side::boundary) << tag << "on diagonal 4-6";
    EXPECT_EQ(in.classify({0.5, 0.5, 1.0}), Side::boundary) << tag << "on diagonal 5-7";
    EXPECT_EQ(in.classify({0.75, 0.25, 1.0625}), Side::boundary) << tag << "on triangle 4 5 6";
    EXPECT_EQ(in.classify({0.25, 0.25, 1.0}), Side::boundary) << tag << "on triangle 5 7 4";
    EXPECT_EQ(in.classify({0.5, 0.5, 1.2}), Side::outside) << tag << "above the sliver";
    EXPECT_EQ(in.classify({0.5, 0.5, 0.9}), Side::inside) << tag << "below the sliver";
  }
}

void expect_sliver_centres_inside(const MeshArrays& tool, const std::string& what) {
  const ToolSurface s = build_tool_surface(tool, what);
  ASSERT_GT(s.warped_quads.size(), 4u) << what;
  const InsideTest in(s);
  std::size_t tested = 0;
  for (const auto& q : s.warped_quads) {
    const P a = s.points[q[0]], b = s.points[q[1]], c = s.points[q[2]], d = s.points[q[3]];
    P m{};
    for (int k = 0; k < 3; ++k) m[k] = (a[k] + b[k] + c[k] + d[k]) / 4;
    const int o = geo::orient3d(a, b, c, d);
    if (geo::orient3d(m, b, c, d) != o || geo::orient3d(a, m, c, d) != o || geo::orient3d(a, b, m, d) != o ||
        geo::orient3d(a, b, c, m) != o)
      continue;
    ++tested;
    EXPECT_EQ(in.classify(m), Side::inside) << what << ": centre " << m[0] << " " << m[1] << " " << m[2];
    EXPECT_EQ(in.classify(a), Side::boundary) << what;
  }
  EXPECT_GT(tested, s.warped_quads.size() / 2) << what;
}

TEST(WarpedQuadInside, TwistedHexBoxAndJitteredCylinder) {
  gen::BoxSpec b;
  b.cells = {2, 2, 2};
  MeshArrays box = gen::hex_box(b);
  for (auto& p : box.points) {  // turn each layer by 30 degrees per unit height about (0.5, 0.5)
    const double t = 0.5235987755982988 * p[2], x = p[0] - 0.5, y = p[1] - 0.5;
    p[0] = 0.5 + x * std::cos(t) - y * std::sin(t);
    p[1] = 0.5 + x * std::sin(t) + y * std::cos(t);
  }
  expect_sliver_centres_inside(box, "twisted hex box");
  gen::Params p;
  p.seed = 1;
  p.jitter = 0.05;
  expect_sliver_centres_inside(*gen::generate(*gen::find_kind("paper-fig6"), p).tool, "paper-fig6 --jitter 0.05 (seed 1)");
}

TEST(WarpedQuadInside, DetectionRemovesALineWithANodeBetweenTheTriangulations) {
  const MeshArrays tool = twisted_hex(true);
  MeshArrays target;
  target.points = {{0.5, 0.5, 1.0625}, {0.5, 0.5, 2}, {0.5, 0.5, 3}};
  target.add_cell(CellType::line, {0, 1});
  target.add_cell(CellType::line, {1, 2});
  InsertionContext ctx(target, tool, "tool");
  ASSERT_EQ(ctx.surface.warped_quads.size(), 1u);
  ASSERT_EQ(ctx.guard.size(), ctx.surface.triangles.size() + 2);  // the other triangulation
  detect_undesired(ctx, 0);
  const Detection& d = ctx.detection;
  EXPECT_EQ(d.node_side[0], Side::inside);
  EXPECT_TRUE(d.removed(TargetCell(0)));
  EXPECT_FALSE(d.removed(TargetCell(1)));
  // A line from the lower triangulation to the upper one: no node strictly inside, yet it
  // reaches between them and touches the other triangulation: removed as touching.
  MeshArrays t2;
  t2.points = {{0.25, 0.25, 1.0}, {0.25, 0.75, 1.0625}};
  t2.add_cell(CellType::line, {0, 1});
  InsertionContext ctx2(t2, tool, "tool");
  detect_undesired(ctx2, 0);
  EXPECT_TRUE(ctx2.detection.removed(TargetCell(0)));
}

TEST(WarpedQuadInside, InsideCommandAnswersByTheRule) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("nhmd_warped_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  io::write_mesh((dir / "tool.vtk").string(), twisted_hex(true));
  std::ofstream((dir / "pts.txt").string()) << "0.5 0.5 1.0625\n0.5 0.5 1.125\n0.5 0.5 1.2\n";
  const std::string cmd = std::string(NHMD_CLI) + " inside " + (dir / "tool.vtk").string() + " " +
                          (dir / "pts.txt").string() + " > " + (dir / "out.txt").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in((dir / "out.txt").string());
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), "inside\nboundary\noutside\n");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace nhmd::insert
