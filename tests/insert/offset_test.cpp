// make_offset (insert/offset.hpp): S', the offset copy of the tool's surface (paper 3.3).
// The invariants are checked here on their own, without make_offset's checks or the insertion's
// inside test: the tool's surface and the inside test are the tests' own (support/own_inside),
// S' triangles are compared brute force with the exact primitives of geometry/intersect.hpp,
// and triangles that share nodes by the rule written below (a shared corner: the opposite sides
// must miss the other triangle; a shared side: no coplanar fold).
// Shapes: a tet ball, a cube of hexes (exact moves: 0.5 side along the corner, edge and face
// normals), the same cube rotated, the corpus's sharp-corner and cone-tip tools, the
// submarine, two blocks across a narrow gap (halvings), and a saddle vertex whose normal points
// into S (the sharp-corner repair).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "generators/box.hpp"
#include "generators/catalog.hpp"
#include "generators/shells.hpp"
#include "generators/tet_ball.hpp"
#include "generators/transform.hpp"
#include "geometry/intersect.hpp"
#include "geometry/predicates.hpp"
#include "insert/context.hpp"
#include "insert/offset.hpp"
#include "reference/cell_tables.hpp"
#include "support/own_inside.hpp"

namespace nhmd::test {
namespace {

using geo::Point3;
using Tri = std::array<index_t, 3>;

// ---- the tests' own view of S and S' ----

// The triangles a surface over `pts` is judged by: its faces split at the smallest node id,
// then the other triangulation of every quad whose corners are not coplanar (the warped-quad
// rule restated).
std::vector<Tri> judged_triangles(const OwnSurface& own, const std::vector<Point3>& pts) {
  std::vector<Tri> t = own.triangles;
  for (const auto& f : own.faces) {
    if (f.size() != 4) continue;
    if (geo::orient3d(pts[f[0]], pts[f[1]], pts[f[2]], pts[f[3]]) == 0) continue;
    const std::array<index_t, 4> q{f[0], f[1], f[2], f[3]};
    const auto split = ref::quad_split(q);
    const int m = split[0][0];  // the corner the split diagonal starts from
    t.push_back({q[(m + 1) % 4], q[(m + 2) % 4], q[(m + 3) % 4]});
    t.push_back({q[(m + 1) % 4], q[(m + 3) % 4], q[m]});
  }
  return t;
}

geo::Box3 box(const std::vector<Point3>& p, const Tri& t) { return geo::bounding_box(p[t[0]], p[t[1]], p[t[2]]); }

// Coplanar a, b on the same side of the line uv (a, b, u, v coplanar, neither on the line).
bool same_side_in_plane(const Point3& u, const Point3& v, const Point3& a, const Point3& b) {
  for (int axis = 0; axis < 3; ++axis) {
    const int sa = geo::orient2d_projected(u, v, a, axis);
    if (sa != 0) return sa == geo::orient2d_projected(u, v, b, axis);
  }
  return false;
}

// Do two triangles of one surface (same numbering) meet beyond what their shared nodes span?
bool meet_improperly(const std::vector<Point3>& p, const Tri& s, const Tri& t) {
  std::vector<index_t> shared, s_only, t_only;
  for (index_t a : s) (std::find(t.begin(), t.end(), a) != t.end() ? shared : s_only).push_back(a);
  for (index_t b : t)
    if (std::find(s.begin(), s.end(), b) == s.end()) t_only.push_back(b);
  if (shared.empty()) return geo::triangles_intersect(p[s[0]], p[s[1]], p[s[2]], p[t[0]], p[t[1]], p[t[2]]);
  if (shared.size() == 3) return true;  // the same triangle twice
  if (shared.size() == 2) {
    const Point3 &u = p[shared[0]], &v = p[shared[1]], &a = p[s_only[0]], &b = p[t_only[0]];
    return geo::orient3d(u, v, a, b) == 0 && same_side_in_plane(u, v, a, b);
  }
  // One shared corner: they meet beyond it iff a side opposite it meets the other triangle.
  return geo::segment_intersects_triangle(p[s_only[0]], p[s_only[1]], p[t[0]], p[t[1]], p[t[2]]) ||
         geo::segment_intersects_triangle(p[t_only[0]], p[t_only[1]], p[s[0]], p[s[1]], p[s[2]]);
}

double volume6(const std::vector<Point3>& p, const std::vector<Tri>& tris) {
  double v = 0;
  for (const Tri& t : tris) v += geo::dot(p[t[0]], geo::cross(p[t[1]], p[t[2]]));
  return v;
}

// p in the closed tet abcd (any orientation).
bool in_closed_tet(const Point3& q, const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  const int o = geo::orient3d(a, b, c, d);
  if (o == 0) return false;
  return geo::orient3d(q, b, c, d) * o >= 0 && geo::orient3d(a, q, c, d) * o >= 0 &&
         geo::orient3d(a, b, q, d) * o >= 0 && geo::orient3d(a, b, c, q) * o >= 0;
}

// Every invariant of offset.hpp, one line per violation (the first 10 of each kind).
std::vector<std::string> offset_violations(const MeshArrays& tool, const insert::OffsetSurface& off) {
  std::vector<std::string> bad;
  const OwnSurface own = own_tool_surface(tool);
  const std::vector<Point3>& p0 = own.points;
  const std::vector<Point3>& p1 = off.points;
  if (p1.size() != p0.size()) return {"S' has not one point per tool node"};
  std::vector<char> on_s(p0.size(), 0);
  for (const Tri& t : own.triangles)
    for (index_t v : t) on_s[v] = 1;
  const std::vector<Tri> s_tris = judged_triangles(own, p0);
  const std::vector<Tri> o_tris = judged_triangles(own, p1);
  // S' meets S nowhere.
  std::size_t n = 0;
  for (const Tri& a : o_tris)
    for (const Tri& b : s_tris)
      if (box(p1, a).overlaps(box(p0, b)) &&
          geo::triangles_intersect(p1[a[0]], p1[a[1]], p1[a[2]], p0[b[0]], p0[b[1]], p0[b[2]]) && n++ < 10)
        bad.push_back(fmt::format("S' ({} {} {}) meets S ({} {} {})", a[0], a[1], a[2], b[0], b[1], b[2]));
  // S' meets itself only in shared nodes and sides; no S' triangle is degenerate.
  n = 0;
  for (std::size_t i = 0; i < o_tris.size(); ++i) {
    const Tri& a = o_tris[i];
    if (geo::collinear(p1[a[0]], p1[a[1]], p1[a[2]])) {
      bad.push_back(fmt::format("S' ({} {} {}) is degenerate", a[0], a[1], a[2]));
      continue;
    }
    for (std::size_t j = i + 1; j < o_tris.size(); ++j)
      if (box(p1, a).overlaps(box(p1, o_tris[j])) && meet_improperly(p1, a, o_tris[j]) && n++ < 10)
        bad.push_back(fmt::format("S' ({} {} {}) meets S' ({} {} {})", a[0], a[1], a[2], o_tris[j][0], o_tris[j][1],
                                  o_tris[j][2]));
  }
  // Every node of S moved strictly outside S (a warped quad's sliver counts as S); other nodes
  // stay; the distances are what moved.
  const OwnInside inside(own);
  std::vector<std::array<index_t, 4>> slivers;
  for (const auto& f : own.faces)
    if (f.size() == 4 && geo::orient3d(p0[f[0]], p0[f[1]], p0[f[2]], p0[f[3]]) != 0) slivers.push_back({f[0], f[1], f[2], f[3]});
  n = 0;
  for (index_t v = 0; v < p0.size(); ++v) {
    const double moved = std::sqrt(geo::distance2(p0[v], p1[v]));
    if (std::abs(off.distance[v] - moved) > 1e-12 * (1 + moved))
      bad.push_back(fmt::format("node {}: distance {} but it moved {}", v, off.distance[v], moved));
    if (!on_s[v]) {
      if (p1[v] != p0[v]) bad.push_back(fmt::format("node {} is not on S but moved", v));
      continue;
    }
    const OwnSide side = inside.side(p1[v]);
    bool in_sliver = false;
    for (const auto& q : slivers) in_sliver = in_sliver || in_closed_tet(p1[v], p0[q[0]], p0[q[1]], p0[q[2]], p0[q[3]]);
    if ((side != OwnSide::outside || in_sliver) && n++ < 10)
      bad.push_back(fmt::format("S' node {} ({}, {}, {}) is {} S", v, p1[v][0], p1[v][1], p1[v][2],
                                in_sliver ? "in a warped quad's sliver of" : side_name(side)));
  }
  // Outward like S and around it: S' encloses more.
  const double v0 = volume6(p0, own.triangles), v1 = volume6(p1, own.triangles);
  if (!(v1 > v0)) bad.push_back(fmt::format("S' encloses {} / 6, S {} / 6: not outward around S", v1, v0));
  // What the result hands on agrees with S' (the same triangles as S, the guard by the rule).
  if (off.triangles.triangles.size() != own.triangles.size() || off.guard.size() != o_tris.size())
    bad.push_back(fmt::format("S' has {} triangles and {} guard triangles, expected {} and {}",
                              off.triangles.triangles.size(), off.guard.size(), own.triangles.size(), o_tris.size()));
  if (off.surface.faces().size() != own.faces.size())
    bad.push_back(fmt::format("S' has {} faces, S {}", off.surface.faces().size(), own.faces.size()));
  return bad;
}

// The shortest side of the faces of each node (the tests' own d_m), 0 off S.
std::vector<double> own_dm(const MeshArrays& tool) {
  const OwnSurface own = own_tool_surface(tool);
  std::vector<double> dm(own.points.size(), 0.0);
  for (const auto& f : own.faces) {
    double shortest = INFINITY;
    for (std::size_t k = 0; k < f.size(); ++k)
      shortest = std::min(shortest, std::sqrt(geo::distance2(own.points[f[k]], own.points[f[(k + 1) % f.size()]])));
    for (index_t v : f) dm[v] = dm[v] == 0 ? shortest : std::min(dm[v], shortest);
  }
  return dm;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += "\n  " + l;
  return s;
}

// A tool, a one-cell target around it (the context needs one; S' does not read it), the
// context and S'.
struct OffsetCase {
  MeshArrays target, tool;
  std::unique_ptr<insert::InsertionContext> ctx;
  insert::OffsetSurface off;
  explicit OffsetCase(MeshArrays s, const insert::OffsetOptions& options = {}) : tool(std::move(s)) {
    const gen::Box3 b = gen::bounding_box(tool);
    gen::BoxSpec spec;
    for (int k = 0; k < 3; ++k) {
      spec.lo[k] = b.lo[k] - 1;
      spec.hi[k] = b.hi[k] + 1;
    }
    spec.cells = {1, 1, 1};
    target = gen::hex_box(spec);
    ctx = std::make_unique<insert::InsertionContext>(target, tool, "tool");
    off = insert::make_offset(*ctx, options);
  }
  [[nodiscard]] std::string failures() const { return joined(off.failures); }
};

MeshArrays case_tool(std::string_view kind, std::uint64_t seed = 1) {
  const gen::Kind* k = gen::find_kind(kind);
  EXPECT_NE(k, nullptr) << kind;
  gen::Params p;
  p.seed = seed;
  return *gen::generate(*k, p).tool;
}

// Every node of S moved exactly fraction * d_m (nothing halved or repaired).
void expect_paper_distances(const OffsetCase& c, double fraction = 0.5) {
  EXPECT_EQ(c.off.halvings, 0u);
  EXPECT_EQ(c.off.halved_nodes, 0u);
  EXPECT_EQ(c.off.sharp_repairs, 0u);
  const std::vector<double> dm = own_dm(c.tool);
  for (index_t v = 0; v < dm.size(); ++v)
    if (dm[v] > 0) {
      EXPECT_NEAR(c.off.distance[v], fraction * dm[v], 1e-12 * dm[v]) << "node " << v;
    }
}

// ---- the shapes ----

TEST(Offset, TetBallMovesEveryNodeHalfItsShortestSideRadially) {
  gen::BallSpec spec;
  spec.subdivisions = 2;
  OffsetCase c(gen::tet_ball(spec));
  ASSERT_TRUE(c.off.ok()) << c.failures();
  EXPECT_EQ(joined(offset_violations(c.tool, c.off)), "");
  expect_paper_distances(c);
  // On a subdivided icosahedron the angle-weighted normal is close to the radius.
  for (index_t v : c.ctx->S.surface_nodes()) {
    const geo::Vec3 r = geo::sub(c.tool.points[v], spec.center);
    const geo::Vec3 d = geo::sub(c.off.points[v], c.tool.points[v]);
    EXPECT_GT(geo::dot(r, d) / (geo::norm(r) * geo::norm(d)), std::cos(3.0 * M_PI / 180)) << "node " << v;
  }
}

// The expected unit normal of a node of an axis-aligned box's surface: the sum of the outward
// axis directions of the box faces it lies on (corner: 3, edge: 2, face: 1), normalised.
geo::Vec3 box_normal(const Point3& p, const Point3& lo, const Point3& hi) {
  geo::Vec3 n{0, 0, 0};
  for (int k = 0; k < 3; ++k) n[k] = p[k] == lo[k] ? -1.0 : p[k] == hi[k] ? 1.0 : 0.0;
  return geo::scale(n, 1 / geo::norm(n));
}

TEST(Offset, CubeOfHexesMovesCornersEdgesAndFacesHalfASide) {
  const Point3 lo{0.2, 0.3, 0.1}, hi{0.8, 0.9, 0.7};
  OffsetCase c(gen::hex_box({lo, hi, {3, 3, 3}}));
  ASSERT_TRUE(c.off.ok()) << c.failures();
  EXPECT_EQ(joined(offset_violations(c.tool, c.off)), "");
  expect_paper_distances(c);
  const double h = 0.2;  // the side of every hex
  for (index_t v : c.ctx->S.surface_nodes()) {
    const geo::Vec3 want = geo::add(c.tool.points[v], geo::scale(box_normal(c.tool.points[v], lo, hi), 0.5 * h));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(c.off.points[v][k], want[k], 1e-12) << "node " << v << " axis " << k;
  }
  // S' keeps the quads; its corner quads are warped (three nodes moved differently).
  EXPECT_EQ(c.off.surface.faces().size(), 6u * 9u);
  EXPECT_GT(c.off.triangles.warped_quads.size(), 0u);
}

TEST(Offset, RotatedCubeMovesAlongTheRotatedNormals) {
  const Point3 lo{0, 0, 0}, hi{1, 1, 1};
  MeshArrays tool = gen::hex_box({lo, hi, {2, 2, 2}});
  const MeshArrays straight = tool;
  const gen::Rotation r = gen::seeded_rotation(7);
  gen::rotate(tool, r, {0.5, 0.5, 0.5});
  OffsetCase c(std::move(tool));
  ASSERT_TRUE(c.off.ok()) << c.failures();
  EXPECT_EQ(joined(offset_violations(c.tool, c.off)), "");
  expect_paper_distances(c);
  for (index_t v : c.ctx->S.surface_nodes()) {
    const geo::Vec3 want = r.apply(box_normal(straight.points[v], lo, hi));
    const geo::Vec3 d = geo::sub(c.off.points[v], c.tool.points[v]);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(d[k], 0.25 * want[k], 1e-9) << "node " << v << " axis " << k;
  }
}

TEST(Offset, CorpusSharpCornersBlockInGenericPosition) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    OffsetCase c(case_tool("case-sharp-corners", seed));
    ASSERT_TRUE(c.off.ok()) << "seed " << seed << c.failures();
    EXPECT_EQ(joined(offset_violations(c.tool, c.off)), "") << "seed " << seed;
    expect_paper_distances(c);
  }
}

TEST(Offset, ConeTipMovesAlongTheAxis) {
  OffsetCase c(case_tool("case-cone-tip"));
  ASSERT_TRUE(c.off.ok()) << c.failures();
  EXPECT_EQ(joined(offset_violations(c.tool, c.off)), "");
  // The apex: the highest node; by symmetry its normal is +z.
  index_t apex = 0;
  for (index_t v = 0; v < c.tool.num_points(); ++v)
    if (c.tool.points[v][2] > c.tool.points[apex][2]) apex = v;
  const geo::Vec3 d = geo::sub(c.off.points[apex], c.tool.points[apex]);
  EXPECT_GT(d[2], 0);
  EXPECT_LT(std::hypot(d[0], d[1]), 1e-9 * d[2]);
  EXPECT_NEAR(c.off.distance[apex], 0.5 * own_dm(c.tool)[apex], 1e-12);
}

TEST(Offset, SubmarineShell) {
  OffsetCase c(gen::tri_submarine({}));
  ASSERT_TRUE(c.off.ok()) << c.failures();
  EXPECT_EQ(joined(offset_violations(c.tool, c.off)), "");
  std::size_t full = 0;
  const std::vector<double> dm = own_dm(c.tool);
  for (index_t v : c.ctx->S.surface_nodes()) full += std::abs(c.off.distance[v] - 0.5 * dm[v]) <= 1e-12 * dm[v];
  EXPECT_EQ(full + c.off.halved_nodes + c.off.sharp_repairs, c.ctx->S.surface_nodes().size());
}

TEST(Offset, InwardShellMovesOutwardToo) {
  // The sphere with every triangle reversed: a closed shell given inward; S' must still lie
  // outside it (what the volume tells, not the orientation as given).
  MeshArrays s = gen::tri_sphere({0.5, 0.5, 0.5}, 0.3, 1);
  for (std::size_t c = 0; c < s.num_cells(); ++c) std::swap(s.connectivity[s.offsets[c] + 1], s.connectivity[s.offsets[c] + 2]);
  OffsetCase c(s);
  ASSERT_TRUE(c.off.ok()) << c.failures();
  expect_paper_distances(c);
  for (index_t v : c.ctx->S.surface_nodes())
    EXPECT_GT(geo::distance2(c.off.points[v], {0.5, 0.5, 0.5}), geo::distance2(c.tool.points[v], {0.5, 0.5, 0.5}));
}

TEST(Offset, NarrowGapIsHalvedUntilNothingCrosses) {
  OffsetCase c(case_tool("case-narrow-gap"));
  ASSERT_TRUE(c.off.ok()) << c.failures();
  EXPECT_EQ(joined(offset_violations(c.tool, c.off)), "");
  EXPECT_GT(c.off.halved_nodes, 0u);
  EXPECT_GE(c.off.halvings, c.off.halved_nodes);
  // The paper's move would cross: without halvings there is no S'.
  OffsetCase none(case_tool("case-narrow-gap"), {.max_halvings = 0});
  ASSERT_FALSE(none.off.ok());
  EXPECT_NE(none.off.failures[0].find("tool node"), std::string::npos) << none.failures();
  EXPECT_NE(none.off.failures[0].find("meets"), std::string::npos) << none.failures();
}

// A closed column whose top is a fan of six triangles around one saddle vertex p (the origin)
// with ring nodes at heights far apart: the angle-weighted normal of p points below its fan,
// into S, whatever the distance. Vertical walls under the ring down to z = -10, a fan bottom.
MeshArrays saddle_column() {
  const double deg[6] = {0, 20, 60, 160, 230, 250};
  const double z[6] = {3, -2, 4, -4, 6, -3};
  MeshArrays m;
  m.points.push_back({0, 0, 0});  // 0: p
  for (int i = 0; i < 6; ++i) m.points.push_back({std::cos(deg[i] * M_PI / 180), std::sin(deg[i] * M_PI / 180), z[i]});
  for (int i = 0; i < 6; ++i) m.points.push_back({m.points[1 + i][0], m.points[1 + i][1], -10});
  m.points.push_back({0, 0, -10});  // 13: bottom centre
  for (index_t i = 0; i < 6; ++i) {
    const index_t j = (i + 1) % 6;
    m.add_cell(CellType::triangle, {0, 1 + i, 1 + j});        // top fan
    m.add_cell(CellType::triangle, {7 + i, 7 + j, 1 + j});    // wall
    m.add_cell(CellType::triangle, {7 + i, 1 + j, 1 + i});
    m.add_cell(CellType::triangle, {13, 7 + j, 7 + i});       // bottom
  }
  return m;
}

TEST(Offset, SaddleVertexWithoutTheRepairStaysInS) {
  const MeshArrays tool = saddle_column();
  {  // The premise, judged on its own: p + s n is inside S for the angle-weighted normal n.
    const OwnSurface own = own_tool_surface(tool);
    geo::Vec3 sum{0, 0, 0};
    for (const Tri& t : own.triangles) {
      if (t[0] != 0) continue;  // the fan lists p first
      const geo::Vec3 a = geo::sub(tool.points[t[1]], tool.points[0]), b = geo::sub(tool.points[t[2]], tool.points[0]);
      const geo::Vec3 c = geo::cross(a, b);
      sum = geo::add(sum, geo::scale(c, std::atan2(geo::norm(c), geo::dot(a, b)) / geo::norm(c)));
    }
    const OwnInside inside(own);
    for (double s : {1e-6, 1e-3, 0.1, 1.0})
      ASSERT_EQ(inside.side(geo::scale(sum, s / geo::norm(sum))), OwnSide::inside) << s;
  }
  // The paper without its repair: halving a move into S keeps it in S, so S' fails at p.
  OffsetCase plain(tool, {.sharp_corner_repair = false});
  ASSERT_FALSE(plain.off.ok());
  EXPECT_EQ(plain.off.sharp_repairs, 0u);
  EXPECT_NE(plain.failures().find("tool node 0 (0, 0, 0)"), std::string::npos) << plain.failures();
  EXPECT_NE(plain.failures().find("inside S"), std::string::npos) << plain.failures();
  // With it, p is placed by the repair (this saddle is too sharp for any S' to exist near it:
  // its ring nodes then fail, each named).
  OffsetCase c(tool);
  EXPECT_GE(c.off.sharp_repairs, 1u);
}

// The checks above can fail: an S' with a node pushed back into S, or one pushed across the
// cube, is caught.
TEST(Offset, OwnChecksCatchABrokenOffset) {
  OffsetCase c(gen::hex_box({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}));
  ASSERT_TRUE(c.off.ok()) << c.failures();
  ASSERT_EQ(joined(offset_violations(c.tool, c.off)), "");
  const index_t v = c.ctx->S.surface_nodes().front();  // a corner, node (0, 0, 0)
  insert::OffsetSurface inward = c.off;
  inward.points[v] = {0.1, 0.1, 0.1};
  inward.distance[v] = std::sqrt(0.03);
  const std::string in = joined(offset_violations(c.tool, inward));
  EXPECT_NE(in.find("is inside S"), std::string::npos) << in;
  EXPECT_NE(in.find("meets S ("), std::string::npos) << in;
  insert::OffsetSurface across = c.off;
  across.points[v] = {2, 2, 2};
  across.distance[v] = std::sqrt(12.0);
  const std::string x = joined(offset_violations(c.tool, across));
  EXPECT_NE(x.find("meets S' ("), std::string::npos) << x;
  insert::OffsetSurface flat = c.off;
  for (index_t w : c.ctx->S.surface_nodes()) flat.distance[w] = 0;
  EXPECT_NE(joined(offset_violations(c.tool, flat)).find("distance 0 but it moved"), std::string::npos);
}

TEST(Offset, IsDeterministic) {
  OffsetCase a(case_tool("case-narrow-gap")), b(case_tool("case-narrow-gap"));
  EXPECT_EQ(a.off.points, b.off.points);
  EXPECT_EQ(a.off.halvings, b.off.halvings);
}

TEST(Offset, FractionScalesTheMove) {
  OffsetCase c(gen::hex_box({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}), {.fraction = 0.25});
  ASSERT_TRUE(c.off.ok()) << c.failures();
  EXPECT_EQ(joined(offset_violations(c.tool, c.off)), "");
  expect_paper_distances(c, 0.25);
}

}  // namespace
}  // namespace nhmd::test
