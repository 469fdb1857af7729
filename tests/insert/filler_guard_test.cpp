// The filler guard (src/insert/filler_guard.hpp) on its own: a candidate cell is accepted, and
// one that crosses it (or a kept target cell, or a tool triangle) beyond shared nodes is
// rejected. Earlier fillers are tested both far back in the build order (in the guard's box
// tree) and just accepted (in the tail it scans one by one), and withdrawn fillers no longer
// count. The scene: one kept target quad in z = 0 over [0, 1]^2, a tool tet far away at
// x in [5, 6], and isolated target nodes placed where each candidate needs its corners (the
// guard checks geometry; the nodes need not belong to a cell). A removed target line spans the
// scene, so that the context's work region (S and the nodes of removed cells, where every
// filler of an insertion lies) covers every candidate.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "generators/folded_hex.hpp"
#include "geometry/cell_validity.hpp"

#include "insert/context.hpp"
#include "insert/detect.hpp"
#include "insert/filler_guard.hpp"

namespace nhmd::test {
namespace {

using insert::FillerGuard;
using insert::WorkNode;

class GuardScene {
 public:
  GuardScene() {
    for (const auto& p : {geo::Point3{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}) target_.points.push_back(p);
    target_.add_cell(CellType::quadrilateral, {0, 1, 2, 3});
    target_.points.push_back({-1, -2, -2});
    target_.points.push_back({700, 2, 4});
    target_.add_cell(CellType::line, {4, 5});
    tool_.points = {{5, 0, 0}, {6, 0, 0}, {5, 1, 0}, {5, 0, 1}};
    tool_.add_cell(CellType::tetrahedron, {0, 1, 2, 3});
  }
  /// Replaces the tool (call before guard()).
  void set_tool(MeshArrays tool) { tool_ = std::move(tool); }
  /// A free target node at p (call before context()).
  WorkNode node(const geo::Point3& p) {
    target_.points.push_back(p);
    return pending(static_cast<index_t>(target_.points.size() - 1));
  }
  std::array<WorkNode, 3> triangle(const geo::Point3& a, const geo::Point3& b, const geo::Point3& c) {
    return {node(a), node(b), node(c)};
  }
  /// Builds the context (no target cell is removed: the tool is far) and the guard.
  FillerGuard& guard() {
    ctx_ = std::make_unique<insert::InsertionContext>(target_, tool_, "tool");
    insert::detect_undesired(*ctx_, 0);
    EXPECT_FALSE(ctx_->detection.removed(insert::TargetCell(0)));
    ctx_->detection.cell_removal[1] = insert::Removal::room;  // the line spanning the scene
    EXPECT_TRUE(ctx_->index_work_region());
    guard_ = std::make_unique<FillerGuard>(*ctx_);
    return *guard_;
  }
  insert::InsertionContext& ctx() { return *ctx_; }
  /// The work node of target node v (valid once the context exists).
  WorkNode work(WorkNode pending_node) const { return ctx_->work.target(pending_node.value); }
  std::array<WorkNode, 3> work(const std::array<WorkNode, 3>& t) const { return {work(t[0]), work(t[1]), work(t[2])}; }
  WorkNode tool(index_t t) const { return ctx_->work.tool(t); }

 private:
  // Until the context exists the work numbering is unknown: keep the target id, mapped by work().
  static WorkNode pending(index_t v) {
    WorkNode w;
    w.value = v;
    return w;
  }
  MeshArrays target_, tool_;
  std::unique_ptr<insert::InsertionContext> ctx_;
  std::unique_ptr<FillerGuard> guard_;
};

TEST(FillerGuard, KeptTargetCells) {
  GuardScene s;
  const auto above = s.triangle({0.2, 0.5, 1}, {0.8, 0.5, 1}, {0.5, 0.9, 1});      // clear of the quad
  const auto through = s.triangle({0.5, 0.5, 1}, {0.5, 0.2, -1}, {0.5, 0.8, -1});  // pierces it
  const auto on_edge = s.triangle({0.2, 0, 0}, {0.8, 0, 0}, {0.5, -1, 0});          // touches its edge
  FillerGuard& g = s.guard();
  EXPECT_TRUE(g.valid(s.work(above)));
  EXPECT_FALSE(g.valid(s.work(through)));
  EXPECT_FALSE(g.valid(s.work(on_edge)));  // meets the quad on its edge 0-1, at no shared node
  // A triangle standing on the quad's edge 0-1 (shared nodes) is fine; lying on it is not.
  const WorkNode n0 = s.ctx().work.target(0), n1 = s.ctx().work.target(1), n2 = s.ctx().work.target(2);
  const WorkNode up = s.work(above[0]);
  EXPECT_TRUE(g.valid({n0, n1, up}));
  EXPECT_TRUE(g.valid({n1, n0, s.work(on_edge[2])}));           // outside the quad, in its plane
  EXPECT_FALSE(g.valid({n0, n2, s.work(on_edge[2])}));          // covers part of the quad
  // With the quad removed (the mask of the context), nothing is in the way.
  s.ctx().detection.cell_removal[0] = insert::Removal::room;
  EXPECT_TRUE(g.valid(s.work(through)));
  EXPECT_TRUE(g.valid({n0, n2, s.work(on_edge[2])}));
}

TEST(FillerGuard, ToolTriangles) {
  GuardScene s;
  // The tool's face z = 0 (x in [5, 6], y in [0, 1]) is pierced by the first, missed by the second.
  const auto through = s.triangle({5.2, 0.2, 0.5}, {5.2, 0.3, -0.5}, {5.3, 0.2, -0.5});
  const auto beside = s.triangle({7.2, 0.2, 0.5}, {7.2, 0.3, -0.5}, {7.3, 0.2, -0.5});
  FillerGuard& g = s.guard();
  EXPECT_FALSE(g.valid(s.work(through)));
  EXPECT_TRUE(g.valid(s.work(beside)));
  // A filler on a tool edge (its two tool nodes shared) out to a target node is fine.
  EXPECT_TRUE(g.valid({s.tool(1), s.tool(3), s.work(beside[0])}));
  // A filler on a tool face (the same three nodes) is rejected.
  EXPECT_FALSE(g.valid({s.tool(0), s.tool(2), s.tool(1)}));
}

// The warped-quad rule (README): the guard also tests the other triangulation of a warped tool
// quad. The tool is a hex over [10, 11] x [0, 1] x [0, 1] with its top corner (11, 1) raised to
// z = 1.25, numbered so that the top quad 4 5 6 7 is split on 4-6 (z = 1 + y / 4 and
// z = 1 + x' / 4, 1.125 at the centre); its other triangulation, on 5-7, is z = 1 at the centre.
TEST(FillerGuard, OtherTriangulationOfAWarpedToolQuad) {
  GuardScene s;
  MeshArrays hex;
  hex.points = {{10, 0, 0}, {11, 0, 0}, {11, 1, 0}, {10, 1, 0}, {10, 0, 1}, {11, 0, 1}, {11, 1, 1.25}, {10, 1, 1}};
  hex.add_cell(CellType::hexahedron, {0, 1, 2, 3, 4, 5, 6, 7});
  s.set_tool(hex);
  // Crosses z = 1 near the centre (the other triangulation), stays below the split one (>= 1.1).
  const auto between = s.triangle({10.5, 0.5, 1.05}, {10.45, 0.5, 0.95}, {10.55, 0.5, 0.95});
  const auto above = s.triangle({10.5, 0.5, 1.55}, {10.45, 0.5, 1.45}, {10.55, 0.5, 1.45});
  FillerGuard& g = s.guard();
  ASSERT_EQ(s.ctx().surface.warped_quads.size(), 1u);
  EXPECT_FALSE(g.valid(s.work(between)));
  EXPECT_TRUE(g.valid(s.work(above)));
}

TEST(FillerGuard, EarlierFillersNearAndFarInBuildOrder) {
  GuardScene s;
  // First filler F0 in the plane z = 2; then 300 small fillers elsewhere (the guard's tree is
  // rebuilt on the way, so F0 is far back in it); then the last one, Fn, in the plane z = 3.
  const auto f0 = s.triangle({0, 0, 2}, {1, 0, 2}, {0, 1, 2});
  const auto cross0 = s.triangle({0.2, 0.2, 2.5}, {0.2, 0.3, 1.5}, {0.3, 0.2, 1.5});
  std::vector<std::array<WorkNode, 3>> others;
  for (int i = 0; i < 300; ++i) {
    const double x = 10 + 2 * i;
    others.push_back(s.triangle({x, 0, 0}, {x + 1, 0, 0}, {x, 1, 0}));
  }
  const auto fn = s.triangle({0, 0, 3}, {1, 0, 3}, {0, 1, 3});
  const auto crossn = s.triangle({0.2, 0.2, 3.5}, {0.2, 0.3, 2.6}, {0.3, 0.2, 2.6});
  const auto miss = s.triangle({0.2, 0.2, 2.5}, {0.2, 0.3, 2.6}, {0.3, 0.2, 2.6});  // between F0 and Fn
  FillerGuard& g = s.guard();
  ASSERT_TRUE(g.valid(s.work(f0)));
  EXPECT_TRUE(g.valid(s.work(cross0)));  // nothing accepted yet
  const FillerGuard::Handle h0 = g.accept(s.work(f0));
  EXPECT_FALSE(g.valid(s.work(cross0)));  // F0 just accepted (the scanned tail)
  for (const auto& t : others) {
    ASSERT_TRUE(g.valid(s.work(t)));
    g.accept(s.work(t));
  }
  EXPECT_FALSE(g.valid(s.work(cross0)));  // F0 far back (in the tree)
  ASSERT_TRUE(g.valid(s.work(fn)));
  const FillerGuard::Handle hn = g.accept(s.work(fn));
  EXPECT_FALSE(g.valid(s.work(crossn)));  // Fn, the last one
  EXPECT_TRUE(g.valid(s.work(miss)));
  // The same triangle again is not a conflict (duplicates are merged by the caller).
  EXPECT_TRUE(g.valid(s.work(fn)));
  // Withdrawn fillers no longer count; restored ones do.
  g.set_active(h0, false);
  g.set_active(hn, false);
  EXPECT_TRUE(g.valid(s.work(cross0)));
  EXPECT_TRUE(g.valid(s.work(crossn)));
  g.set_active(h0, true);
  EXPECT_FALSE(g.valid(s.work(cross0)));
  EXPECT_EQ(g.size(), 302u);
}

TEST(FillerGuard, QuadsAndVolumeCellsAreCheckedThroughTheirPieces) {
  GuardScene s;
  // A quad over the kept quad, and one whose corner dips through it; a tet above, and one
  // with a face through the kept quad.
  std::array<WorkNode, 4> q_above{s.node({0, 0, 1}), s.node({1, 0, 1}), s.node({1, 1, 1}), s.node({0, 1, 1})};
  std::array<WorkNode, 4> q_dip{s.node({0, 0, 1}), s.node({1, 0, 1}), s.node({0.5, 0.5, -1}), s.node({0, 1, 1})};
  std::array<WorkNode, 4> tet_above{s.node({0, 0, 2}), s.node({1, 0, 2}), s.node({0, 1, 2}), s.node({0, 0, 3})};
  std::array<WorkNode, 4> tet_through{s.node({0.2, 0.2, 1}), s.node({0.8, 0.2, 1}), s.node({0.2, 0.8, 1}),
                                      s.node({0.3, 0.3, -1})};
  const auto through_q = s.triangle({0.5, 0.5, 1.5}, {0.4, 0.5, 0.5}, {0.6, 0.5, 0.5});  // z = 1, not z = 0
  FillerGuard& g = s.guard();
  auto w = [&](const std::array<WorkNode, 4>& a) {
    return std::array<WorkNode, 4>{s.work(a[0]), s.work(a[1]), s.work(a[2]), s.work(a[3])};
  };
  EXPECT_TRUE(g.valid(CellType::quadrilateral, w(q_above)));
  EXPECT_FALSE(g.valid(CellType::quadrilateral, w(q_dip)));
  EXPECT_TRUE(g.valid(CellType::tetrahedron, w(tet_above)));
  EXPECT_FALSE(g.valid(CellType::tetrahedron, w(tet_through)));
  // An accepted quad blocks a triangle through it.
  EXPECT_TRUE(g.valid(s.work(through_q)));
  g.accept(CellType::quadrilateral, w(q_above));
  EXPECT_FALSE(g.valid(s.work(through_q)));
}

// 3D cells (the volume front, paper 3.3): whole-cell validity, containment, and standing on a
// tool face, a kept face (add_kept_face) or an earlier 3D filler only from the other side.
TEST(FillerGuard, VolumeCellsAreValidOverTheirWholeExtent) {
  GuardScene s;
  const std::array<WorkNode, 4> tet{s.node({0, 0, 2}), s.node({1, 0, 2}), s.node({0, 1, 2}), s.node({0, 0, 3})};
  // A hex with all eight corners positive whose interior folds (generators/folded_hex.hpp),
  // moved to x = 20.
  const MeshArrays folded = gen::folded_hex(2026);
  std::array<WorkNode, 8> twisted{};
  for (int i = 0; i < 8; ++i) {
    auto q = folded.points[folded.cell(0)[i]];
    q[0] += 20;
    twisted[i] = s.node(q);
  }
  FillerGuard& g = s.guard();
  auto w = [&](auto a) {
    for (auto& n : a) n = s.work(n);
    return a;
  };
  EXPECT_TRUE(g.valid(CellType::tetrahedron, w(tet)));
  auto inverted = w(tet);
  std::swap(inverted[1], inverted[2]);
  EXPECT_FALSE(g.valid(CellType::tetrahedron, inverted));
  const auto hex = w(twisted);
  std::array<geo::Vec3, 8> p{};
  for (int i = 0; i < 8; ++i) p[i] = s.ctx().point(hex[i]);
  ASSERT_NE(geo::whole_cell_validity(CellType::hexahedron, p), geo::CellValidity::valid);
  EXPECT_FALSE(g.valid(CellType::hexahedron, hex));
}

TEST(FillerGuard, VolumeCellsMustNotContainAnything) {
  GuardScene s;
  // A tet around the whole tool tet (x in [5, 6]), one around the kept quad (z = 0 over
  // [0, 1]^2), one beside both; then one around an accepted filler tet.
  const std::array<WorkNode, 4> around_tool{s.node({4, -1, -1}), s.node({9, -1, -1}), s.node({4, 4, -1}),
                                            s.node({4, -1, 4})};
  const std::array<WorkNode, 4> around_quad{s.node({-1, -1, -1}), s.node({4, -1, -1}), s.node({-1, 4, -1}),
                                            s.node({-1, -1, 2})};
  const std::array<WorkNode, 4> beside{s.node({10, 0, 0}), s.node({11, 0, 0}), s.node({10, 1, 0}),
                                       s.node({10, 0, 1})};
  const std::array<WorkNode, 4> small{s.node({30.2, 0.2, 0.2}), s.node({30.4, 0.2, 0.2}), s.node({30.2, 0.4, 0.2}),
                                      s.node({30.2, 0.2, 0.4})};
  const std::array<WorkNode, 4> big{s.node({29, -1, -1}), s.node({33, -1, -1}), s.node({29, 3, -1}),
                                    s.node({29, -1, 3})};
  FillerGuard& g = s.guard();
  auto w = [&](auto a) {
    for (auto& n : a) n = s.work(n);
    return a;
  };
  EXPECT_FALSE(g.valid(CellType::tetrahedron, w(around_tool)));
  EXPECT_FALSE(g.valid(CellType::tetrahedron, w(around_quad)));
  EXPECT_TRUE(g.valid(CellType::tetrahedron, w(beside)));
  ASSERT_TRUE(g.valid(CellType::tetrahedron, w(big)));
  const FillerGuard::Handle h = g.accept(CellType::tetrahedron, w(small));
  EXPECT_FALSE(g.valid(CellType::tetrahedron, w(big)));
  g.set_active(h, false);
  EXPECT_TRUE(g.valid(CellType::tetrahedron, w(big)));
  // With the kept quad removed, nothing is inside the second one.
  s.ctx().detection.cell_removal[0] = insert::Removal::room;
  EXPECT_TRUE(g.valid(CellType::tetrahedron, w(around_quad)));
}

TEST(FillerGuard, VolumeCellsStandOnToolAndKeptFacesFromOutside) {
  GuardScene s;
  // The tool tet's face z = 0 is (0 2 1), outward (down). A kept quad face at z = 5 over
  // [0, 1]^2, oriented down (into the gap below it).
  const WorkNode below = s.node({5.2, 0.2, -0.5}), inside = s.node({5.2, 0.2, 0.2});
  const std::array<WorkNode, 4> kq{s.node({0, 0, 5}), s.node({0, 1, 5}), s.node({1, 1, 5}), s.node({1, 0, 5})};
  const WorkNode under = s.node({0.5, 0.5, 4}), over = s.node({0.5, 0.5, 6});
  const std::array<WorkNode, 4> t40{s.node({40, 0, 0}), s.node({41, 0, 0}), s.node({40, 1, 0}), s.node({40, 0, 1})};
  const WorkNode up40 = s.node({40.2, 0.2, 0.4}), down40 = s.node({40.2, 0.2, -1});
  FillerGuard& g = s.guard();
  const WorkNode t0 = s.tool(0), t1 = s.tool(1), t2 = s.tool(2);
  // On the tool face from outside: the cell's face (0 2 1) is the tool's reversed.
  EXPECT_TRUE(g.valid(CellType::tetrahedron, std::array<WorkNode, 4>{t0, t2, t1, s.work(below)}));
  EXPECT_FALSE(g.valid(CellType::tetrahedron, std::array<WorkNode, 4>{t0, t1, t2, s.work(inside)}));
  std::array<WorkNode, 4> q{};
  for (int i = 0; i < 4; ++i) q[i] = s.work(kq[i]);
  g.add_kept_face(q);
  // A pyramid under the kept quad with it as its base, reversed (the base face (0 3 2 1) is
  // outward, up): valid. Over it (the kept cell's side): refused.
  EXPECT_TRUE(g.valid(CellType::pyramid, std::array<WorkNode, 5>{q[0], q[1], q[2], q[3], s.work(under)}));
  EXPECT_FALSE(g.valid(CellType::pyramid, std::array<WorkNode, 5>{q[0], q[3], q[2], q[1], s.work(over)}));
  // Half of the quad met by a tet's triangle: refused (a quad is met by a quad).
  EXPECT_FALSE(g.valid(CellType::tetrahedron, std::array<WorkNode, 4>{q[0], q[1], q[2], s.work(under)}));
  // A triangle through the kept face: refused.
  EXPECT_FALSE(g.valid(std::array<WorkNode, 3>{s.work(under), s.work(over), q[0]}) &&
               g.valid(std::array<WorkNode, 3>{s.work(under), s.work(over), q[1]}));
  // Two tets on one triangle: from the other side accepted, from the same side refused.
  const std::array<WorkNode, 4> a{s.work(t40[0]), s.work(t40[1]), s.work(t40[2]), s.work(t40[3])};
  const std::array<WorkNode, 4> same{a[0], a[1], a[2], s.work(up40)};
  const std::array<WorkNode, 4> other{a[0], a[2], a[1], s.work(down40)};
  ASSERT_TRUE(g.valid(CellType::tetrahedron, a));
  (void)g.accept(CellType::tetrahedron, a);
  EXPECT_FALSE(g.valid(CellType::tetrahedron, same));
  EXPECT_TRUE(g.valid(CellType::tetrahedron, other));
}

}  // namespace
}  // namespace nhmd::test
