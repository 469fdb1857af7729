// The insertion pipeline for line and surface targets (paper 3.1-3.2) on cases built here:
// removal counts checked against an independent box computation, and every output checked
// with check_insertion (the guide's guarantees, computed without src/insert's own checks).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <fmt/format.h>
#include <algorithm>
#include <map>

#include "generators/shells.hpp"
#include "generators/surfaces.hpp"
#include "insert/insert.hpp"
#include "support/insert_cases.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"
#include "test_data.hpp"

namespace nhmd::test {
namespace {

using insert::InsertOptions;
using insert::insert_mesh;

// Quads of plane_grid(n, 0, 1, .) whose closed square meets the closed [lo, hi] footprint,
// grown by `layers` rings (node-adjacent cells).
std::size_t quads_touching(int n, std::array<double, 2> lo, std::array<double, 2> hi, int layers) {
  std::size_t count = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      bool hit = false;
      for (int dj = -layers; dj <= layers && !hit; ++dj)
        for (int di = -layers; di <= layers && !hit; ++di) {
          const int a = i + di, b = j + dj;
          if (a < 0 || b < 0 || a >= n || b >= n) continue;
          hit = double(a) / n <= hi[0] && lo[0] <= double(a + 1) / n && double(b) / n <= hi[1] &&
                lo[1] <= double(b + 1) / n;
        }
      count += hit;
    }
  return count;
}

TEST(InsertSurface, QuadPlaneWithHexBox) {
  const MeshArrays target = plane_grid(20, 0, 1, 0.5);
  const MeshArrays tool = hex_tool({0.33, 0.31, 0.2}, {0.71, 0.68, 0.8}, {4, 4, 3});
  for (int layers : {0, 1, 2}) {
    InsertOptions o;
    o.extra_layers = layers;
    const auto r = insert_mesh(target, tool, o);
    ASSERT_TRUE(r.report.ok()) << joined(r.report.failures);
    EXPECT_EQ(r.report.removed[4], quads_touching(20, {0.33, 0.31}, {0.71, 0.68}, layers)) << layers;
    EXPECT_EQ(r.report.removed_extra, quads_touching(20, {0.33, 0.31}, {0.71, 0.68}, layers) -
                                          quads_touching(20, {0.33, 0.31}, {0.71, 0.68}, 0));
    EXPECT_EQ(r.report.terminal_edges, r.report.strip_triangles);
    EXPECT_GT(r.report.path_triangles, 0u);
    const auto bad = check_insertion(target, tool, r.mesh);
    EXPECT_TRUE(bad.empty()) << joined(bad);
  }
}

TEST(InsertSurface, TrianglePlaneWithSphereShell) {
  const MeshArrays target = plane_grid(24, -1, 1, 0.05, true);
  const MeshArrays tool = uv_sphere({0.02, -0.03, 0}, 0.55, 10, 16);
  const auto r = insert_mesh(target, tool, {});
  ASSERT_TRUE(r.report.ok()) << joined(r.report.failures);
  EXPECT_GT(r.report.removed[5], 0u);
  const auto bad = check_insertion(target, tool, r.mesh);
  EXPECT_TRUE(bad.empty()) << joined(bad);
}

TEST(InsertSurface, CrossingPlanesKeepTheirNonManifoldLine) {
  const MeshArrays target = crossing_planes(16);
  const MeshArrays tool = hex_tool({0.3, 0.28, 0.29}, {0.72, 0.7, 0.68}, {3, 3, 3});
  const auto r = insert_mesh(target, tool, {});
  ASSERT_TRUE(r.report.ok()) << joined(r.report.failures);
  EXPECT_EQ(r.report.non_manifold_nodes, 2u);  // where the crossing line meets the hole
  const auto bad = check_insertion(target, tool, r.mesh);
  EXPECT_TRUE(bad.empty()) << joined(bad);
  // The crossing line goes on to the tool: an edge (target node, tool node) with four fillers.
  std::map<std::pair<index_t, index_t>, int> uses;
  const auto& origin = r.mesh.cell_data.at("origin");
  for (std::size_t c = 0; c < r.mesh.num_cells(); ++c) {
    if (origin[c] != 3) continue;
    const auto n = r.mesh.cell(c);
    for (int i = 0; i < 3; ++i) ++uses[std::minmax(n[i], n[(i + 1) % 3])];
  }
  int four = 0;
  for (const auto& [e, k] : uses) {
    EXPECT_LE(k, 4);
    four += k == 4 && (e.first < tool.num_points()) != (e.second < tool.num_points());
  }
  EXPECT_EQ(four, 2);
}

// Found by the crossing-planes property (its seed 942 in a 1000-seed sweep, 2026-12-13): a
// UV sphere cut through its equator by z = 0.5, the equator's nodes in that plane, and a cap
// of it through y = 0.5. At the non-manifold node (0.7, 0.5, 0.5) no single tool node makes
// valid strip triangles for all four terminal edges anchored there (the sheets see different
// parts of the tool): the edges get one apex each and the fans join them.
TEST(InsertSurface, NonManifoldNodeWhoseSheetsSeeDifferentPartsOfTheTool) {
  const MeshArrays target = crossing_planes(10);
  const std::array<double, 3> lo{0.375, 0.1875, 0.171875}, hi{0.765625, 0.5625, 0.828125};
  const MeshArrays tool = uv_sphere({(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2},
                                    std::min({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}) / 2, 6, 7);
  const auto r = insert_mesh(target, tool, {});
  ASSERT_TRUE(r.report.ok()) << joined(r.report.failures);
  const auto bad = check_insertion(target, tool, r.mesh);
  EXPECT_TRUE(bad.empty()) << joined(bad);
}

TEST(InsertSurface, ToolSmallerThanACellRemovesThatCell) {
  const MeshArrays target = plane_grid(4, 0, 1, 0.5);
  const MeshArrays tool = hex_tool({0.3, 0.3, 0.45}, {0.4, 0.4, 0.55}, {1, 1, 1});  // inside quad (1, 1)
  const auto r = insert_mesh(target, tool, {});
  ASSERT_TRUE(r.report.ok()) << joined(r.report.failures);
  EXPECT_EQ(r.report.target_nodes_inside, 0u);
  EXPECT_EQ(r.report.removed_touching, 1u);
  EXPECT_EQ(r.report.terminal_edges, 4u);
  const auto bad = check_insertion(target, tool, r.mesh);
  EXPECT_TRUE(bad.empty()) << joined(bad);
}

// Target nodes exactly on the tool's faces (issue 19): the plane z = 0.5 with 16 x 16 quads
// through the hex box [0.25, 0.75]^3, whose side faces x, y = 0.25, 0.75 hold a ring of target
// nodes. 100 quads meet the box's footprint, 64 of them have a node strictly inside, and the
// other 36 (the ring) only touch the tool, by their nodes and edges on its faces: they are
// removed at once as touching. The report's counts are the only witness: keeping them by
// mistake gives the same output, since the room rounds remove those 36 later (room 36, one
// round, touching 0).
TEST(InsertSurface, NodesExactlyOnToolFacesAreRemovedAsTouchingNotForRoom) {
  const MeshArrays target = plane_grid(16, 0, 1, 0.5);
  const MeshArrays tool = hex_tool({0.25, 0.25, 0.25}, {0.75, 0.75, 0.75}, {4, 4, 3});
  const auto r = insert_mesh(target, tool, {});
  ASSERT_TRUE(r.report.ok()) << joined(r.report.failures);
  ASSERT_EQ(quads_touching(16, {0.25, 0.25}, {0.75, 0.75}, 0), 100u);
  EXPECT_EQ(r.report.removed[4], 100u);
  EXPECT_EQ(r.report.target_nodes_inside, 49u);    // x, y in {5..11} / 16: 7 x 7 nodes
  EXPECT_EQ(r.report.target_nodes_boundary, 32u);  // the ring on the side faces: 4 x 8
  EXPECT_EQ(r.report.removed_node_inside, 64u);
  EXPECT_EQ(r.report.removed_touching, 36u);
  EXPECT_EQ(r.report.removed_room, 0u);
  EXPECT_EQ(r.report.room_rounds, 0u);
  const auto bad = check_insertion(target, tool, r.mesh);
  EXPECT_TRUE(bad.empty()) << joined(bad);
}

TEST(InsertSurface, CornerPokingThroughACellRemovesIt) {
  const MeshArrays target = plane_grid(4, 0, 1, 0.5, true);
  // A box below the plane, tilted so that only one corner pokes through, inside one triangle.
  MeshArrays tool = hex_tool({-0.1, -0.1, -0.1}, {0.1, 0.1, 0.1}, {1, 1, 1});
  for (auto& p : tool.points) {
    // Rotate so that the corner (1,1,1) points up (+z), then move it to (0.42, 0.3, 0.55).
    const double x = p[0], y = p[1], z = p[2];
    const double u = (x - y) / std::sqrt(2.0), v = (x + y - 2 * z) / std::sqrt(6.0), w = (x + y + z) / std::sqrt(3.0);
    const double top = 0.1 * std::sqrt(3.0);
    p = {0.42 + u, 0.3 + v, 0.55 - top + w};
  }
  const auto r = insert_mesh(target, tool, {});
  ASSERT_TRUE(r.report.ok()) << joined(r.report.failures);
  EXPECT_EQ(r.report.target_nodes_inside, 0u);
  EXPECT_GE(r.report.removed_touching, 1u);
  const auto bad = check_insertion(target, tool, r.mesh);
  EXPECT_TRUE(bad.empty()) << joined(bad);
}

TEST(InsertLines, LineNetworkWithHexBox) {
  const MeshArrays target = line_grid(10, 2);
  const MeshArrays tool = hex_tool({0.33, 0.35, 0.31}, {0.75, 0.69, 0.72}, {3, 3, 3});
  const auto r = insert_mesh(target, tool, {});
  ASSERT_TRUE(r.report.ok()) << joined(r.report.failures);
  EXPECT_GT(r.report.removed[6], 0u);
  EXPECT_EQ(r.report.added[6], r.report.terminal_nodes);
  const auto bad = check_insertion(target, tool, r.mesh);
  EXPECT_TRUE(bad.empty()) << joined(bad);
}

// A real tool (libigl's sphere.obj, 760 triangles, radius 0.7; its stand-in, the same UV sphere
// to 1e-6) through a quad plane at its equator: there the closest node of some terminal edges
// lies in the plane beside the edge, where the paper's triangle would fold over the kept quad;
// the next closest valid node is used.
void expect_equator_uses_next_closest(const std::string& sphere) {
  const MeshArrays tool = io::read_mesh(sphere);
  MeshArrays target = plane_grid(40, -1.12, 1.12, 0.0);
  const auto r = insert_mesh(target, tool, {});
  ASSERT_TRUE(r.report.ok()) << sphere << "\n" << joined(r.report.failures);
  EXPECT_GT(r.report.apex_not_closest, 0u) << sphere;
  const auto bad = check_insertion(target, tool, r.mesh);
  EXPECT_TRUE(bad.empty()) << sphere << "\n" << joined(bad);
}
TEST(InsertSurface, SphereStandinAtItsEquatorUsesTheNextClosestNodeWhereNeeded) {
  expect_equator_uses_next_closest(test::data_surface("sphere-standin.obj"));
}
TEST(InsertSurface, SphereObjAtItsEquatorUsesTheNextClosestNodeWhereNeeded) {
  NHMD_ORIGINAL_SURFACE_OR_SKIP(sphere, "sphere.obj");
  expect_equator_uses_next_closest(sphere);
}

TEST(Insert, VolumeToolNearTheTargetBoundaryIsReportedNotAResult) {
  // Every cell of a 2x2x2 box touches its boundary: the removal reaches it (part 3, issue 14).
  const MeshArrays target = hex_tool({0, 0, 0}, {1, 1, 1}, {2, 2, 2});
  const MeshArrays tool = uv_sphere({0.5, 0.5, 0.5}, 0.2, 4, 6);
  const auto r = insert_mesh(target, tool, {});
  ASSERT_FALSE(r.report.ok());
  EXPECT_NE(r.report.failures.front().find("target's boundary"), std::string::npos) << r.report.failures.front();
  EXPECT_TRUE(r.report.volume_target);
}

TEST(Insert, OpenToolIsRejected) {
  const MeshArrays target = plane_grid(4, 0, 1, 0.5);
  MeshArrays tool = uv_sphere({0.5, 0.5, 0.5}, 0.3, 4, 6);
  tool.cell_types.pop_back();
  tool.offsets.pop_back();
  tool.connectivity.resize(tool.offsets.back());
  EXPECT_THROW((void)insert_mesh(target, tool, {}), InputError);
}

TEST(Insert, SameInputsSameOutput) {
  const MeshArrays target = crossing_planes(12);
  const MeshArrays tool = uv_sphere({0.51, 0.49, 0.5}, 0.3, 8, 12);
  InsertOptions one, two;
  two.threads = 2;
  const auto a = insert_mesh(target, tool, one), b = insert_mesh(target, tool, two);
  ASSERT_TRUE(a.report.ok()) << joined(a.report.failures);
  EXPECT_EQ(a.mesh.points, b.mesh.points);
  EXPECT_EQ(a.mesh.cell_types, b.mesh.cell_types);
  EXPECT_EQ(a.mesh.connectivity, b.mesh.connectivity);
  EXPECT_EQ(a.mesh.cell_data, b.mesh.cell_data);
}

// --- random cases ------------------------------------------------------------------------------

struct RandomCase {
  MeshArrays target, tool;
  std::string what;
};

/// kinds: 0 quad plane, 1 triangle plane, 2 crossing quad planes; drawn from [first, last].
rc::Gen<RandomCase> random_surface_case(int first, int last) {
  return rc::gen::exec([first, last] {
    const int kind = *rc::gen::inRange(first, last + 1);
    const int n = 2 * *rc::gen::inRange(3, 9);
    RandomCase c;
    const double z0 = 0.5;
    if (kind == 2) c.target = crossing_planes(n);
    else c.target = plane_grid(n, 0, 1, z0, kind == 1);
    // A box tool around the plane (crossing it), in 1/64 steps so that faces may coincide
    // with target grid lines and nodes (degenerate contact) as often as not.
    auto coord = [](int lo, int hi) { return *rc::gen::inRange(lo, hi) / 64.0; };
    const std::array<double, 3> lo{coord(8, 28), coord(8, 28), coord(8, 30)};
    const std::array<double, 3> hi{coord(36, 56), coord(36, 56), coord(34, 56)};
    const std::array<int, 3> cells{*rc::gen::inRange(1, 5), *rc::gen::inRange(1, 5), *rc::gen::inRange(1, 5)};
    const bool sphere = *rc::gen::inRange(0, 3) == 0;
    int stacks = 0, slices = 0;
    if (sphere) {
      stacks = *rc::gen::inRange(3, 9);
      slices = *rc::gen::inRange(4, 13);
      c.tool = uv_sphere({(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2},
                         std::min({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}) / 2, stacks, slices);
    } else {
      c.tool = hex_tool(lo, hi, cells);
    }
    c.what = fmt::format("target kind {} n {}; tool {} lo ({}, {}, {}) hi ({}, {}, {}) cells {} {} {}", kind, n,
                         sphere ? fmt::format("sphere stacks {} slices {}", stacks, slices) : "hex box", lo[0], lo[1],
                         lo[2], hi[0], hi[1], hi[2], cells[0], cells[1], cells[2]);
    return c;
  });
}

// The insertion of case c succeeded (r) and its output meets the guarantees, by the
// independent check and by the reference oracles.
void require_guarantees(const RandomCase& c, const insert::InsertResult& r) {
  if (!r.report.ok()) RC_FAIL(c.what + "\n" + joined(r.report.failures));
  const auto bad = check_insertion(c.target, c.tool, r.mesh);
  if (!bad.empty()) RC_FAIL(c.what + "\n" + joined(bad));
  const auto oracles = reference_check(c.target, c.tool, r.mesh);
  if (!oracles.empty()) RC_FAIL(c.what + "\n" + joined(oracles));
}

// A single quad or triangle plane through a box or a sphere: the insertion succeeds and its
// output meets the guarantees.
RC_GTEST_PROP(InsertProperty, RandomPlaneCasesMeetTheGuarantees, ()) {
  const RandomCase c = *random_surface_case(0, 1);
  require_guarantees(c, insert_mesh(c.target, c.tool, {}));
}

// Two crossing planes (a non-manifold target) through a box or a sphere: the insertion
// succeeds and its output meets the guarantees. Without room (room_rounds 0: the paper's
// connection and the local repairs only) 26 of 1000 such seeds failed, each at a fan on the
// crossing line, mostly with tool nodes lying in a target plane; growing the hole around the
// failing nodes (InsertOptions::room_rounds) inserts all 1000 (and 3000 of 3000, 2026-12-13).
RC_GTEST_PROP(InsertProperty, CrossingPlaneCasesMeetTheGuarantees, ()) {
  const RandomCase c = *random_surface_case(2, 2);
  const auto r = insert_mesh(c.target, c.tool, {});
  RC_CLASSIFY(r.report.room_rounds > 0, "room made");
  require_guarantees(c, r);
}

// The same cases with no room made (room_rounds 0): either the insertion succeeds and meets
// the guarantees, or it reports a failure whose mesh really breaks one (no false alarm).
RC_GTEST_PROP(InsertProperty, CrossingPlaneCasesWithoutRoomMeetTheGuaranteesOrFailVisibly, ()) {
  const RandomCase c = *random_surface_case(2, 2);
  InsertOptions o;
  o.room_rounds = 0;
  const auto r = insert_mesh(c.target, c.tool, o);
  const auto bad = check_insertion(c.target, c.tool, r.mesh);
  RC_CLASSIFY(r.report.ok(), "inserted");
  RC_CLASSIFY(!r.report.ok(), "failure reported");
  RC_ASSERT(r.report.room_rounds == 0u);
  RC_ASSERT(r.report.removed_room == 0u);
  if (r.report.ok() && !bad.empty()) RC_FAIL(c.what + "\n" + joined(bad));
  if (!r.report.ok() && bad.empty()) RC_FAIL("false alarm: " + c.what + "\n" + joined(r.report.failures));
  if (r.report.ok()) {
    const auto oracles = reference_check(c.target, c.tool, r.mesh);
    if (!oracles.empty()) RC_FAIL(c.what + "\n" + joined(oracles));
  }
}

// A crossing-plane case the paper's connection cannot make (seed 999 of a scan of random
// cases): a fan at target node 42 on the crossing line finds no valid tool path. With room,
// the cells around the failing nodes go and the connection succeeds.
TEST(InsertSurface, CrossingPlanesFailingFanGetsRoom) {
  const MeshArrays target = crossing_planes(6);
  const MeshArrays tool = uv_sphere({0.453125, 0.5859375, 0.3515625}, 0.1640625, 5, 10);
  InsertOptions none;
  none.room_rounds = 0;
  const auto paper = insert_mesh(target, tool, none);
  ASSERT_FALSE(paper.report.ok());
  EXPECT_NE(joined(paper.report.failures).find("fan at target node 42 "), std::string::npos)
      << joined(paper.report.failures);
  const auto r = insert_mesh(target, tool, {});
  ASSERT_TRUE(r.report.ok()) << joined(r.report.failures);
  EXPECT_GE(r.report.room_rounds, 1u);
  EXPECT_GT(r.report.removed_room, 0u);
  std::size_t removed = 0, removed_before = 0;
  for (std::size_t k : r.report.removed) removed += k;
  for (std::size_t k : paper.report.removed) removed_before += k;
  EXPECT_EQ(removed, removed_before + r.report.removed_room);
  const auto bad = check_insertion(target, tool, r.mesh);
  EXPECT_TRUE(bad.empty()) << joined(bad);
  const auto oracles = reference_check(target, tool, r.mesh);
  EXPECT_TRUE(oracles.empty()) << joined(oracles);
}

// Pinned with one room round (issue 19): two crossing quad planes (24^3 box, gen::quad_cross)
// and a triangle torus around the crossing line (gen::tri_torus, nhmd generate's defaults).
// The right code makes room once, around the 12 cells where the connection is stuck,
// and succeeds. A filler guard that misses earlier fillers (recent ones, or all) accepts
// fillers that cross each other; the final self-check then blames their nodes, the room grows
// beyond what one round gives, and with --room-rounds 1 the insertion fails (it succeeded
// with 2 rounds and 26 cells of room when the guard skipped its recent fillers).
TEST(InsertSurface, QuadCrossWithTorusInOneRoomRound) {
  gen::BoxSpec box;
  box.cells = {24, 24, 24};
  const MeshArrays target = gen::quad_cross(box);
  const MeshArrays tool = gen::tri_torus({0.5, 0.5, 0.5}, 0.3, 0.09, 24, 12);
  InsertOptions one;
  one.room_rounds = 1;
  const auto r = insert_mesh(target, tool, one);
  ASSERT_TRUE(r.report.ok()) << joined(r.report.failures);
  EXPECT_EQ(r.report.room_rounds, 1u);
  EXPECT_EQ(r.report.removed_room, 12u);
  const auto bad = check_insertion(target, tool, r.mesh);
  EXPECT_TRUE(bad.empty()) << joined(bad);
}

// --paper-only runs the paper's recipe alone: no apex other than the closest, no split group,
// no room round. Where the plain recipe works (a plane through a hex box) it succeeds; on the
// case above, which needs the repairs and the room, it fails and says where, while the default
// succeeds.
TEST(InsertSurface, PaperOnlyTurnsOffWhatGoesBeyondThePaper) {
  InsertOptions paper;
  paper.paper_only = true;
  const MeshArrays plane = plane_grid(20, 0, 1, 0.5);
  const MeshArrays box = hex_tool({0.33, 0.31, 0.2}, {0.71, 0.68, 0.8}, {4, 4, 3});
  const auto p = insert_mesh(plane, box, paper);
  ASSERT_TRUE(p.report.ok()) << joined(p.report.failures);
  EXPECT_EQ(p.report.apex_not_closest, 0u);
  EXPECT_EQ(p.report.room_rounds, 0u);
  EXPECT_EQ(p.report.strip_triangles, p.report.terminal_edges);
  const auto bad = check_insertion(plane, box, p.mesh);
  EXPECT_TRUE(bad.empty()) << joined(bad);

  const MeshArrays target = crossing_planes(6);
  const MeshArrays tool = uv_sphere({0.453125, 0.5859375, 0.3515625}, 0.1640625, 5, 10);
  const auto f = insert_mesh(target, tool, paper);
  EXPECT_FALSE(f.report.ok());
  EXPECT_EQ(f.report.apex_not_closest, 0u);
  EXPECT_EQ(f.report.groups_split, 0u);
  EXPECT_EQ(f.report.room_rounds, 0u);
  EXPECT_EQ(f.report.removed_room, 0u);
  const auto r = insert_mesh(target, tool, {});
  EXPECT_TRUE(r.report.ok()) << joined(r.report.failures);
  EXPECT_GT(r.report.apex_not_closest + r.report.room_rounds, 0u);
}

// The insertion context builds the target's NHMD once; the room rounds change only the removal
// mask beside it. Counted by Nhmd::builds() over the whole insertion, so a step that builds one
// again (of the target or of anything else) fails this. The tool: a triangle sphere (its
// polygon surface and graph need no NHMD) and a hex box (its boundary faces come from one NHMD
// of the tool).
TEST(InsertStructures, TheTargetsNhmdIsBuiltOnceRoomRoundsIncluded) {
  const MeshArrays target = crossing_planes(6);
  const MeshArrays sphere = uv_sphere({0.453125, 0.5859375, 0.3515625}, 0.1640625, 5, 10);
  const auto r = insert_mesh(target, sphere, {});
  ASSERT_TRUE(r.report.ok()) << joined(r.report.failures);
  ASSERT_GE(r.report.room_rounds, 1u);  // the case of CrossingPlanesFailingFanGetsRoom
  EXPECT_EQ(r.report.target_nhmd_builds, 1u);
  EXPECT_EQ(r.report.nhmd_builds, 1u);  // the target's
  const MeshArrays box = hex_tool({0.3, 0.28, 0.29}, {0.72, 0.7, 0.68}, {3, 3, 3});
  const auto v = insert_mesh(target, box, {});
  ASSERT_TRUE(v.report.ok()) << joined(v.report.failures);
  EXPECT_EQ(v.report.target_nhmd_builds, 1u);
  EXPECT_EQ(v.report.nhmd_builds, 2u);  // the target's, the tool's boundary faces
}

// A single plane through a box tool, the paper's first example.
RC_GTEST_PROP(InsertProperty, PlaneThroughHexBoxMeetsTheGuarantees, ()) {
  const int n = *rc::gen::inRange(4, 24);
  const bool triangles = *rc::gen::inRange(0, 2) == 1;
  auto coord = [](int lo, int hi) { return *rc::gen::inRange(lo, hi) / 64.0; };
  const std::array<double, 3> lo{coord(8, 28), coord(8, 28), coord(8, 30)};
  const std::array<double, 3> hi{coord(36, 56), coord(36, 56), coord(34, 56)};
  const std::array<int, 3> cells{*rc::gen::inRange(1, 6), *rc::gen::inRange(1, 6), *rc::gen::inRange(1, 6)};
  const MeshArrays target = plane_grid(n, 0, 1, 0.5, triangles);
  const MeshArrays tool = hex_tool(lo, hi, cells);
  const auto r = insert_mesh(target, tool, {});
  const std::string what = fmt::format("n {} triangles {} lo ({}, {}, {}) hi ({}, {}, {}) cells {} {} {}", n, triangles,
                                       lo[0], lo[1], lo[2], hi[0], hi[1], hi[2], cells[0], cells[1], cells[2]);
  if (!r.report.ok()) RC_FAIL(what + "\n" + joined(r.report.failures));
  const auto bad = check_insertion(target, tool, r.mesh);
  if (!bad.empty()) RC_FAIL(what + "\n" + joined(bad));
  const auto oracles = reference_check(target, tool, r.mesh);
  if (!oracles.empty()) RC_FAIL(what + "\n" + joined(oracles));
}

RC_GTEST_PROP(InsertProperty, RandomLineCasesMeetTheGuarantees, ()) {
  const int n = *rc::gen::inRange(4, 11);
  const int spacing = *rc::gen::inRange(1, 3);
  const MeshArrays target = line_grid(n, spacing);
  auto coord = [](int lo, int hi) { return *rc::gen::inRange(lo, hi) / 64.0; };
  const MeshArrays tool = hex_tool({coord(8, 28), coord(8, 28), coord(8, 28)}, {coord(36, 56), coord(36, 56), coord(36, 56)},
                                   {*rc::gen::inRange(1, 4), *rc::gen::inRange(1, 4), *rc::gen::inRange(1, 4)});
  const auto r = insert_mesh(target, tool, {});
  if (!r.report.ok()) RC_FAIL(joined(r.report.failures));
  const auto bad = check_insertion(target, tool, r.mesh);
  if (!bad.empty()) RC_FAIL(joined(bad));
}

}  // namespace
}  // namespace nhmd::test
