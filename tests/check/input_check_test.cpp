// The input check of `nhmd insert` (src/check): each rule refuses the broken input it is about,
// names the cell by its 0-based position, and passes the valid inputs of the paper's cases;
// the CLI exits 2 naming the file and writes nothing, and --trust-inputs skips the check.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "check/input_check.hpp"
#include "generators/box.hpp"
#include "generators/catalog.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"

namespace nhmd::check {
namespace {

namespace fs = std::filesystem;

MeshArrays hex_block(std::array<double, 3> lo, std::array<double, 3> hi, std::array<int, 3> cells) {
  gen::BoxSpec s;
  s.lo = lo;
  s.hi = hi;
  s.cells = cells;
  return gen::hex_box(s);
}

// `b` appended to `a` (nodes renumbered): two parts of one mesh.
MeshArrays merged(const MeshArrays& a, const MeshArrays& b) {
  MeshArrays m = a;
  const index_t off = static_cast<index_t>(a.num_points());
  m.points.insert(m.points.end(), b.points.begin(), b.points.end());
  std::vector<index_t> n;
  for (std::size_t c = 0; c < b.num_cells(); ++c) {
    n.clear();
    for (index_t v : b.cell(c)) n.push_back(v + off);
    m.add_cell(b.cell_types[c], n);
  }
  m.cell_data.clear();
  return m;
}

MeshArrays quad_plane(int n) {
  MeshArrays m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.points.push_back({double(i) / n, double(j) / n, 0.5});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const index_t a = static_cast<index_t>(i + (n + 1) * j);
      m.add_cell(CellType::quadrilateral, {a, a + 1, a + 1 + static_cast<index_t>(n + 1), a + static_cast<index_t>(n + 1)});
    }
  return m;
}

bool has(const InputCheck& c, ProblemKind k, std::vector<index_t> cells = {}) {
  return std::any_of(c.problems.begin(), c.problems.end(), [&](const InputProblem& p) {
    if (p.kind != k) return false;
    for (index_t id : cells)
      if (std::find(p.cells.begin(), p.cells.end(), id) == p.cells.end()) return false;
    return true;
  });
}

TEST(InputCheck, ThePapersCasesPass) {
  for (const char* kind : {"paper-fig6", "paper-fig7", "paper-fig13"}) {
    gen::Params p;
    p.seed = 1;
    const gen::Generated g = gen::generate(*gen::find_kind(kind), p);
    const InputCheck t = check_tool(*g.tool, "tool");
    const InputCheck s = check_target(g.mesh, "target");
    EXPECT_TRUE(t.ok()) << kind << "\n" << describe(t, *g.tool);
    EXPECT_TRUE(s.ok()) << kind << "\n" << describe(s, g.mesh);
  }
}

TEST(InputCheck, InvertedHexIsNamed) {
  MeshArrays tool = hex_block({0, 0, 0}, {1, 1, 1}, {2, 2, 2});
  // Cell 5: swap its bottom and top faces (mirrored node order, every corner inverted).
  const index_t b = tool.offsets[5];
  for (int k = 0; k < 4; ++k) std::swap(tool.connectivity[b + k], tool.connectivity[b + 4 + k]);
  const InputCheck c = check_tool(tool, "tool.vtk");
  EXPECT_TRUE(has(c, ProblemKind::invalid_cell, {5})) << describe(c, tool);
}

TEST(InputCheck, HexFoldedInsideWithPositiveCornersIsRefused) {
  // corpus/cases/folded-hex.vtk's cell (tests/geometry/validity_cells.hpp): every corner tet
  // positive, the Jacobian determinant negative inside.
  const std::array<std::array<double, 3>, 8> p = {{{0.305, -0.397, 0.352}, {1.247, 0.581, -0.169}, {1.415, 0.827, -0.026},
                                         {-0.074, 0.626, -0.235}, {0.46, 0.238, 1.706}, {0.7, -0.307, 1.335},
                                         {1.149, 0.542, 0.929}, {-0.369, 1.02, 0.651}}};
  MeshArrays tool;
  tool.points.assign(p.begin(), p.end());
  tool.add_cell(CellType::hexahedron, {0, 1, 2, 3, 4, 5, 6, 7});
  const InputCheck c = check_tool(tool, "tool");
  EXPECT_TRUE(has(c, ProblemKind::invalid_cell, {0})) << describe(c, tool);
  EXPECT_NE(describe(c, tool).find("corners are positive"), std::string::npos) << describe(c, tool);
}

TEST(InputCheck, NodeMovedThroughAFaceFoldsTheTool) {
  MeshArrays tool = hex_block({0, 0, 0}, {1, 1, 1}, {3, 3, 3});
  // The interior node (1,1,1) of the 4^3 grid moved across the hexes around it.
  const index_t v = 1 + 4 * (1 + 4 * 1);
  tool.points[v] = {0.7, 0.7, 0.7};
  const InputCheck c = check_tool(tool, "tool");
  EXPECT_TRUE(has(c, ProblemKind::invalid_cell)) << describe(c, tool);
}

TEST(InputCheck, TwoOverlappingBlocksAreRefused) {
  const MeshArrays tool = merged(hex_block({0, 0, 0}, {1, 1, 1}, {2, 2, 2}), hex_block({0.6, 0.6, 0.6}, {1.6, 1.6, 1.6}, {2, 2, 2}));
  const InputCheck c = check_tool(tool, "tool");
  EXPECT_TRUE(has(c, ProblemKind::surface_self_intersection)) << describe(c, tool);
}

TEST(InputCheck, ABlockInsideAnotherIsCoveredTwice) {
  // No surface crossing: the small block's boundary lies inside the big one (winding 2).
  const MeshArrays tool = merged(hex_block({0, 0, 0}, {1, 1, 1}, {2, 2, 2}), hex_block({0.3, 0.3, 0.3}, {0.45, 0.45, 0.45}, {1, 1, 1}));
  const InputCheck c = check_tool(tool, "tool");
  EXPECT_TRUE(has(c, ProblemKind::tool_covered_twice, {8})) << describe(c, tool);
}

TEST(InputCheck, DuplicatedCellIsRefused) {
  MeshArrays tool = hex_block({0, 0, 0}, {1, 1, 1}, {2, 2, 2});
  const auto n = tool.cell(3);
  const std::vector<index_t> copy(n.begin(), n.end());
  tool.add_cell(CellType::hexahedron, copy);
  const InputCheck c = check_tool(tool, "tool");
  EXPECT_TRUE(has(c, ProblemKind::face_same_orientation, {3, 8}) || has(c, ProblemKind::face_shared_by_more_than_two, {3, 8}))
      << describe(c, tool);
}

TEST(InputCheck, HangingNodeIsRefused) {
  // One hex of size 2 beside four of size 1 sharing its face plane x = 1: a hanging node at
  // (1, 1, 1) on the big hex's face.
  MeshArrays tool = hex_block({0, 0, 0}, {1, 2, 2}, {1, 1, 1});
  tool = merged(tool, hex_block({1, 0, 0}, {2, 2, 2}, {1, 2, 2}));
  const InputCheck c = check_tool(tool, "tool");
  EXPECT_TRUE(has(c, ProblemKind::surface_self_intersection)) << describe(c, tool);
}

TEST(InputCheck, QuadMetByTrianglesIsRefused) {
  // A hex and two tets on its face x = 1 (its two triangles along one diagonal): the quad is
  // matched by the wrong node set.
  MeshArrays tool = hex_block({0, 0, 0}, {1, 1, 1}, {1, 1, 1});
  // hex face x = 1: nodes 1 (1,0,0), 3 (1,1,0), 7 (1,1,1), 5 (1,0,1) (generators/box.hpp).
  tool.points.push_back({2, 0.5, 0.5});  // 8
  tool.add_cell(CellType::tetrahedron, {1, 3, 7, 8});
  tool.add_cell(CellType::tetrahedron, {1, 7, 5, 8});
  const InputCheck c = check_tool(tool, "tool");
  EXPECT_TRUE(has(c, ProblemKind::quad_met_by_triangles, {0})) << describe(c, tool);
}

TEST(InputCheck, FacesSeenFromBehindAreNotStarShaped) {
  MeshArrays tool = hex_block({0, 0, 0}, {1, 1, 1}, {1, 1, 1});
  // Corner 6 pulled far inwards past the centroid's view of the top face, keeping the corner
  // tets positive.
  tool.points[6] = {0.55, 0.55, 0.6};
  const InputCheck c = check_tool(tool, "tool");
  const bool corners_ok = !has(c, ProblemKind::invalid_cell);
  if (corners_ok) EXPECT_TRUE(has(c, ProblemKind::cell_not_star_shaped, {0})) << describe(c, tool);
  else EXPECT_TRUE(has(c, ProblemKind::invalid_cell, {0}));
}

TEST(InputCheck, OverlappingTargetQuadsAreNamed) {
  MeshArrays target = quad_plane(4);
  // Node (2,2) moved over its neighbour (3,2) and beyond: quads fold over each other.
  target.points[2 + 5 * 2] = {0.9, 0.5, 0.5};
  const InputCheck c = check_target(target, "target");
  EXPECT_TRUE(has(c, ProblemKind::cells_overlap)) << describe(c, target);
  EXPECT_TRUE(check_target(quad_plane(4), "target").ok());
}

TEST(InputCheck, ThreadsDoNotChangeTheResult) {
  MeshArrays target = quad_plane(120);  // 14400 quads: the overlap test runs in chunks
  std::mt19937_64 rng(11);              // seed of the moved nodes
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 40; ++k) target.points[rng() % target.num_points()] = {u(rng), u(rng), 0.5};
  const InputCheck one = check_target(target, "target", 1);
  const InputCheck three = check_target(target, "target", 3);
  ASSERT_GT(one.total, 0u);
  ASSERT_EQ(one.total, three.total);
  EXPECT_EQ(describe(one, target, 1000), describe(three, target, 1000));
}

TEST(InputCheck, DegenerateTargetCellsAreNamed) {
  MeshArrays target = quad_plane(2);
  target.points.push_back({2, 2, 2});
  target.add_cell(CellType::line, {9, 9});
  target.add_cell(CellType::triangle, {0, 1, 2});  // collinear nodes (0,0) (0.5,0) (1,0)
  const InputCheck c = check_target(target, "target");
  EXPECT_TRUE(has(c, ProblemKind::repeated_node, {4})) << describe(c, target);
  target.connectivity.pop_back();
  target.connectivity.pop_back();
  target.connectivity.pop_back();
  target.offsets.pop_back();
  target.cell_types.pop_back();
  target.connectivity.back() = 0;  // line 9-0: not degenerate
  target.add_cell(CellType::triangle, {0, 1, 2});
  const InputCheck d = check_target(target, "target");
  EXPECT_TRUE(has(d, ProblemKind::degenerate_cell, {5})) << describe(d, target);
}

// --- the CLI ---------------------------------------------------------------------------------

struct Dir {
  fs::path path;
  Dir() {
    std::random_device rd;
    path = fs::temp_directory_path() / ("nhmd_input_check_" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(path);
  }
  ~Dir() { fs::remove_all(path); }
  [[nodiscard]] std::string operator/(const std::string& f) const { return (path / f).string(); }
};

int run(const std::string& args, const Dir& d, std::string& err) {
  const std::string e = d / "stderr.txt";
  const int rc = std::system((std::string(NHMD_CLI) + " " + args + " 2> " + e).c_str());
  std::ifstream in(e);
  std::stringstream ss;
  ss << in.rdbuf();
  err = ss.str();
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(InputCheckCli, InvalidToolExits2NamingFileAndCellAndWritesNothing) {
  const Dir d;
  MeshArrays tool = hex_block({0.3, 0.3, 0.2}, {0.7, 0.7, 0.8}, {2, 2, 2});
  const index_t b = tool.offsets[5];
  for (int k = 0; k < 4; ++k) std::swap(tool.connectivity[b + k], tool.connectivity[b + 4 + k]);
  io::write_mesh(d / "plane.vtk", quad_plane(8));
  io::write_mesh(d / "tool.vtk", tool);
  std::string err;
  EXPECT_EQ(run(fmt::format("insert {} {} -o {} --report {}", d / "plane.vtk", d / "tool.vtk", d / "o.vtk", d / "r.json"), d, err), 2);
  EXPECT_NE(err.find(d / "tool.vtk"), std::string::npos) << err;
  EXPECT_NE(err.find("invalid_cell: cell 5"), std::string::npos) << err;
  EXPECT_NE(err.find("0-based"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(d / "o.vtk"));
  EXPECT_FALSE(fs::exists(d / "r.json"));
}

TEST(InputCheckCli, TrustInputsSkipsTheCheck) {
  const Dir d;
  MeshArrays target = quad_plane(8);
  target.points[1] = {0.3, 0.06, 0.5};  // a node of the first quads moved over its neighbour: overlap far from the tool
  io::write_mesh(d / "plane.vtk", target);
  io::write_mesh(d / "tool.vtk", hex_block({0.3, 0.3, 0.2}, {0.7, 0.7, 0.8}, {2, 2, 2}));
  std::string err;
  const std::string args = fmt::format("insert {} {} -o {} --report {}", d / "plane.vtk", d / "tool.vtk", d / "o.vtk", d / "r.json");
  EXPECT_EQ(run(args, d, err), 2);
  EXPECT_NE(err.find("the target is not a valid input"), std::string::npos) << err;
  EXPECT_NE(err.find("cells_overlap"), std::string::npos) << err;
  EXPECT_EQ(run(args + " --trust-inputs", d, err), 0) << err;  // the overlap is far from the tool
  std::ifstream in(d / "r.json");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str().find("input check"), std::string::npos);  // no such phase when skipped
}

}  // namespace
}  // namespace nhmd::check
