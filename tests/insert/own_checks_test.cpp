// The insertion tests' own checks (own_inside.hpp, check_insertion in insert_cases.hpp) are
// written without src/insert; here they are shown to fail when what they check is wrong: an
// exact inside test pinned on points whose answer is known (on faces, edges, vertices, in a
// ray's degenerate positions), and real insertion outputs with a wrong result planted in them
// (a node moved into the tool, a filler removed, a tool point changed, a filler crossing the
// tool). The insertion itself (src/insert) only makes the outputs to spoil.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "insert/insert.hpp"
#include "support/insert_cases.hpp"
#include "support/own_inside.hpp"

namespace nhmd::test {
namespace {

bool any_contains(const std::vector<std::string>& lines, const std::string& word) {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(word) != std::string::npos; });
}

TEST(OwnInside, UnitBoxOfHexes) {
  const MeshArrays box = hex_tool({0, 0, 0}, {1, 1, 1}, {2, 2, 2});
  const OwnSurface s = own_tool_surface(box);
  EXPECT_EQ(s.faces.size(), 24u);  // 6 sides x 4 quads: the interior faces cancel
  const OwnInside in(s);
  EXPECT_EQ(in.side({0.5, 0.5, 0.5}), OwnSide::inside);  // an interior node: y, z of a vertex row
  EXPECT_EQ(in.side({0.25, 0.5, 0.5}), OwnSide::inside);
  EXPECT_EQ(in.side({-0.5, 0.5, 0.5}), OwnSide::outside);  // the ray passes through a vertex
  EXPECT_EQ(in.side({-0.5, 0, 0}), OwnSide::outside);     // along an edge of the box
  EXPECT_EQ(in.side({1.5, 0.5, 0.5}), OwnSide::outside);
  EXPECT_EQ(in.side({0.5, 1.0000000000000002, 0.5}), OwnSide::outside);
  EXPECT_EQ(in.side({0.5, 0.9999999999999999, 0.5}), OwnSide::inside);
  EXPECT_EQ(in.side({1, 0.3, 0.7}), OwnSide::boundary);  // on a face
  EXPECT_EQ(in.side({1, 1, 0.7}), OwnSide::boundary);    // on an edge
  EXPECT_EQ(in.side({0, 0, 0}), OwnSide::boundary);      // on a corner
  EXPECT_EQ(in.side({0.5, 0.5, 1}), OwnSide::boundary);  // on a node inside a face
}

TEST(OwnInside, SphereShellAgreesWithTheDistanceAwayFromTheSurface) {
  // A UV sphere of radius 1 lies between the radius of its inscribed polyhedron and 1; points
  // well inside or outside that band have a known answer.
  const MeshArrays shell = uv_sphere({0.1, -0.2, 0.3}, 1, 12, 20);
  const OwnInside in(own_tool_surface(shell));
  for (int i = 0; i < 200; ++i) {
    const double t = 0.1 * i, r = 0.02 + 0.01 * i;  // radii 0.02 .. 2.01 along a spiral
    const std::array<double, 3> p{0.1 + r * std::cos(t) * std::cos(3 * t), -0.2 + r * std::sin(t) * std::cos(3 * t),
                                  0.3 + r * std::sin(3 * t)};
    if (r < 0.95) {
      EXPECT_EQ(in.side(p), OwnSide::inside) << r;
    } else if (r > 1.0) {
      EXPECT_EQ(in.side(p), OwnSide::outside) << r;
    }
  }
  for (const auto& v : shell.points) EXPECT_EQ(in.side(v), OwnSide::boundary);
}

// A real output to spoil: a quad plane with a hex box through it.
struct Spoilable {
  MeshArrays target = plane_grid(12, 0, 1, 0.5);
  MeshArrays tool = hex_tool({0.3, 0.3, 0.2}, {0.7, 0.7, 0.8}, {2, 2, 2});
  MeshArrays out;
  Spoilable() {
    const auto r = insert::insert_mesh(target, tool, {});
    EXPECT_TRUE(r.report.ok());
    out = r.mesh;
  }
  [[nodiscard]] std::size_t first_filler() const {
    const auto& o = out.cell_data.at("origin");
    return static_cast<std::size_t>(std::find(o.begin(), o.end(), std::int64_t{3}) - o.begin());
  }
  [[nodiscard]] std::size_t first_kept() const {
    const auto& o = out.cell_data.at("origin");
    return static_cast<std::size_t>(std::find(o.begin(), o.end(), std::int64_t{0}) - o.begin());
  }
};

MeshArrays without_cell(const MeshArrays& m, std::size_t drop) {
  MeshArrays r;
  r.points = m.points;
  std::vector<std::int64_t> origin;
  for (std::size_t c = 0; c < m.num_cells(); ++c)
    if (c != drop) {
      r.add_cell(m.cell_types[c], m.cell(c));
      origin.push_back(m.cell_data.at("origin")[c]);
    }
  r.cell_data["origin"] = origin;
  return r;
}

TEST(OwnChecks, PassOnTheUnspoiledOutput) {
  const Spoilable s;
  const auto bad = check_insertion(s.target, s.tool, s.out);
  EXPECT_TRUE(bad.empty()) << joined(bad);
}

TEST(OwnChecks, CatchANodeMovedIntoTheTool) {
  Spoilable s;
  const index_t v = s.out.cell(s.first_kept())[0];
  s.out.points[v] = {0.5, 0.5, 0.5};
  EXPECT_TRUE(any_contains(check_insertion(s.target, s.tool, s.out), "inside the tool"));
  s.out.points[v] = {0.3, 0.45, 0.5};  // on a side of the box
  EXPECT_TRUE(any_contains(check_insertion(s.target, s.tool, s.out), "on the boundary of the tool"));
}

TEST(OwnChecks, CatchARemovedFiller) {
  const Spoilable s;
  EXPECT_TRUE(any_contains(check_insertion(s.target, s.tool, without_cell(s.out, s.first_filler())), "open edge"));
}

TEST(OwnChecks, CatchAChangedToolPoint) {
  Spoilable s;
  s.out.points[0][0] = std::nextafter(s.out.points[0][0], 1.0);
  EXPECT_TRUE(any_contains(check_insertion(s.target, s.tool, s.out), "tool points changed"));
}

TEST(OwnChecks, CatchAFillerThroughTheTool) {
  Spoilable s;
  // A filler triangle from a point beside the box to two points across it: it pierces two sides.
  const index_t a = static_cast<index_t>(s.out.points.size());
  s.out.points.push_back({0.41, 0.1, 0.5});
  s.out.points.push_back({0.41, 0.9, 0.45});
  s.out.points.push_back({0.41, 0.9, 0.55});
  s.out.add_cell(CellType::triangle, {a, a + 1, a + 2});
  s.out.cell_data["origin"].push_back(3);
  EXPECT_TRUE(any_contains(check_insertion(s.target, s.tool, s.out), "overlaps the tool"));
}

}  // namespace
}  // namespace nhmd::test
