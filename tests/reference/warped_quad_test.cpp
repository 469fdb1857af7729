// The warped-quad rule in the reference oracles (reference/inside.hpp): the region between the
// two triangulations of a warped quad of the tool's surface (the tet of its corners) counts as
// tool, whichever diagonal the quad split (the smallest node id) picks. Checked on a twisted
// hex (one top corner raised; both numberings, so both diagonals are the split) with points
// placed exactly (dyadic coordinates) between the triangulations, on each of the four triangles,
// and on both sides of the sliver, by both inside oracles; on a hex cylinder with jittered
// nodes (the centres of every warped boundary quad's tet); and in the insertion oracle, where a
// target line reaching between the triangulations overlaps the tool, while a cell that has the
// warped quad as its own face (a filler hex on the tool's face) does not.
#include <gtest/gtest.h>

#include <random>

#include "generators/catalog.hpp"
#include "reference/inside.hpp"
#include "reference/insertion.hpp"
#include "reference/origin.hpp"
#include "reference/validity.hpp"
#include "support/warped_hex.hpp"

namespace nhmd::test {
namespace {
using P = std::array<double, 3>;

void expect_side(const ref::Surface& s, const P& p, ref::Side want, const std::string& what) {
  const ref::CgalInside cgal(s);
  const ref::TetgenInside tg(s);
  EXPECT_EQ(ref::side_name(cgal.side(p)), std::string(ref::side_name(want))) << what << " (CGAL)";
  EXPECT_EQ(ref::side_name(tg.side(p)), std::string(ref::side_name(want))) << what << " (TetGen)";
}

TEST(WarpedQuadRule, TwistedHexBothDiagonals) {
  for (bool lower : {false, true}) {
    const ref::Surface s = ref::tool_surface(twisted_hex(lower));
    ASSERT_EQ(s.slivers.size(), 1u);
    const std::string tag = lower ? "split 5-7: " : "split 4-6: ";
    expect_side(s, {0.5, 0.5, 1.0625}, ref::Side::inside, tag + "between the triangulations");
    expect_side(s, {0.5, 0.5, 1.125}, ref::Side::boundary, tag + "on diagonal 4-6");
    expect_side(s, {0.5, 0.5, 1.0}, ref::Side::boundary, tag + "on diagonal 5-7");
    expect_side(s, {0.75, 0.25, 1.0625}, ref::Side::boundary, tag + "on triangle 4 5 6");
    expect_side(s, {0.25, 0.75, 1.0625}, ref::Side::boundary, tag + "on triangle 4 6 7");
    expect_side(s, {0.75, 0.75, 1.125}, ref::Side::boundary, tag + "on triangle 5 6 7");
    expect_side(s, {0.25, 0.25, 1.0}, ref::Side::boundary, tag + "on triangle 5 7 4");
    expect_side(s, {0.5, 0.5, 1.2}, ref::Side::outside, tag + "above the sliver");
    expect_side(s, {0.5, 0.5, 0.9}, ref::Side::inside, tag + "below the sliver (in the hex)");
    expect_side(s, {0.75, 0.25, 1.0625 + 0x1p-20}, ref::Side::outside, tag + "just above triangle 4 5 6");
    expect_side(s, {0.25, 0.25, 1.0 - 0x1p-20}, ref::Side::inside, tag + "just below triangle 5 7 4");
  }
}

// The same rule for a closed shell of quads (a surface tool), in both inside oracles.
TEST(WarpedQuadRule, ClosedQuadShellBothDiagonals) {
  for (bool lower : {false, true}) {
    const ref::Surface s = ref::tool_surface(test::twisted_quad_shell(lower));
    ASSERT_EQ(s.slivers.size(), 1u);
    const std::string tag = lower ? "shell, split 5-7: " : "shell, split 4-6: ";
    expect_side(s, {0.5, 0.5, 1.0625}, ref::Side::inside, tag + "between the triangulations");
    expect_side(s, {0.5, 0.5, 1.125}, ref::Side::boundary, tag + "on diagonal 4-6");
    expect_side(s, {0.5, 0.5, 1.0}, ref::Side::boundary, tag + "on diagonal 5-7");
    expect_side(s, {0.25, 0.75, 1.0625}, ref::Side::boundary, tag + "on triangle 4 6 7");
    expect_side(s, {0.75, 0.75, 1.125}, ref::Side::boundary, tag + "on triangle 5 6 7");
    expect_side(s, {0.5, 0.5, 1.2}, ref::Side::outside, tag + "above the sliver");
    expect_side(s, {0.5, 0.5, 0.9}, ref::Side::inside, tag + "below the sliver");
  }
}

TEST(WarpedQuadRule, JitteredHexCylinderSliverCentres) {
  gen::Params p;
  p.seed = 1;
  MeshArrays tool = gen::generate(*gen::find_kind("hex-cylinder"), p).mesh;
  std::mt19937_64 rng(20261216);  // seed printed on failure below
  std::uniform_real_distribution<double> jitter(-0.01, 0.01);
  for (auto& q : tool.points)
    for (double& x : q) x += jitter(rng);
  const ref::Surface s = ref::tool_surface(tool);
  ASSERT_GT(s.slivers.size(), 20u);
  const ref::CgalInside cgal(s);
  const ref::TetgenInside tg(s);
  std::size_t tested = 0;
  for (const ref::Sliver& q : s.slivers) {
    P c{};
    for (int k = 0; k < 3; ++k) c[k] = (q.p[0][k] + q.p[1][k] + q.p[2][k] + q.p[3][k]) / 4;
    // Strictly inside the tet of the corners (exact, CGAL)?
    const int o = ref::cgal_orientation(q.p[0], q.p[1], q.p[2], q.p[3]);
    if (ref::cgal_orientation(c, q.p[1], q.p[2], q.p[3]) != o || ref::cgal_orientation(q.p[0], c, q.p[2], q.p[3]) != o ||
        ref::cgal_orientation(q.p[0], q.p[1], c, q.p[3]) != o || ref::cgal_orientation(q.p[0], q.p[1], q.p[2], c) != o)
      continue;
    ++tested;
    EXPECT_EQ(cgal.side(c), ref::Side::inside) << "seed 20261216, sliver centre " << c[0] << " " << c[1] << " " << c[2];
    EXPECT_EQ(tg.side(c), ref::Side::inside) << "seed 20261216, sliver centre " << c[0] << " " << c[1] << " " << c[2];
    for (const P& corner : q.p) EXPECT_EQ(cgal.side(corner), ref::Side::boundary);
  }
  EXPECT_GT(tested, s.slivers.size() / 2);
}

// A target line from the lower triangulation (5 7 4, z = 1) up to the upper one (4 6 7): it
// has no node strictly inside and, with the 5-7 split, touches the hex only at its end, yet it
// runs between the triangulations: the insertion oracle says it overlaps the tool.
TEST(WarpedQuadRule, TargetLineBetweenTheTriangulationsOverlapsTheTool) {
  const MeshArrays tool = twisted_hex(true);
  for (bool between : {true, false}) {
    MeshArrays out = tool;
    const index_t a = 8, b = 9;
    out.points.push_back({0.25, 0.25, between ? 1.0 : 1.3});
    out.points.push_back({0.25, 0.75, between ? 1.0625 : 1.4});
    out.add_cell(CellType::line, {a, b});
    out.cell_data[ref::origin::cell_data_name] = {ref::origin::tool, ref::origin::target_kept};
    MeshArrays target;
    target.points = {out.points[a], out.points[b]};
    target.add_cell(CellType::line, {0, 1});
    const ref::Verdict v = ref::check_insertion(out, target, tool);
    bool warped = false;
    for (const auto& o : v.offenders) warped = warped || (o.kind == "overlaps_tool" && o.detail.find("warped") != std::string::npos);
    EXPECT_EQ(warped, between) << (between ? "line between the triangulations" : "line above the tool");
  }
}


// A hex on the twisted hex's warped top face (its bottom face is that quad, by the same node
// ids): it meets the tool face to face, so it does not overlap the tool whichever diagonal the
// split takes; the same hex with one bottom corner pushed down into the sliver (so its bottom
// face is no longer the tool's quad) overlaps it.
TEST(WarpedQuadRule, CellOnTheWarpedFaceDoesNotOverlapTheTool) {
  for (bool lower : {false, true}) {
    const MeshArrays tool = twisted_hex(lower);
    const auto top = tool.cell(0).subspan(4, 4);  // the warped quad 4 5 6 7 (tool ids)
    for (bool on_face : {true, false}) {
      MeshArrays out = tool;
      std::array<index_t, 8> hex{};
      for (int k = 0; k < 4; ++k) hex[k] = top[k];
      for (int k = 0; k < 4; ++k) {
        P q = tool.points[top[k]];
        q[2] += 1;
        hex[4 + k] = static_cast<index_t>(out.points.size());
        out.points.push_back(q);
      }
      if (!on_face) {  // corner 6 (z 1.25) moved to z 1.0625, inside the sliver's box, as a new node
        P q = tool.points[top[2]];
        q[2] = 1.0625;
        hex[2] = static_cast<index_t>(out.points.size());
        out.points.push_back(q);
      }
      out.add_cell(CellType::hexahedron, hex);
      out.cell_data[ref::origin::cell_data_name] = {ref::origin::tool, ref::origin::filler};
      MeshArrays target;  // the hex alone, as a volume target the tool is inserted into
      for (index_t i : hex) target.points.push_back(out.points[i]);
      target.add_cell(CellType::hexahedron, {0, 1, 2, 3, 4, 5, 6, 7});
      const ref::Verdict v = ref::check_insertion(out, target, tool);
      bool overlaps = false;
      for (const auto& o : v.offenders) overlaps = overlaps || o.kind == "overlaps_tool";
      EXPECT_EQ(overlaps, !on_face) << (lower ? "split 5-7, " : "split 4-6, ")
                                  << (on_face ? "hex on the warped face" : "hex reaching into the sliver");
    }
  }
}

}  // namespace
}  // namespace nhmd::test
