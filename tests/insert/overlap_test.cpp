// geometry/overlap.hpp: contact of triangles and segments beyond their shared nodes. Fixed
// cases, then RapidCheck against an oracle built on another function (triangles_intersect of
// geometry/intersect.hpp) on small-integer points, where degeneracies are common: the part
// of a triangle away from the shared vertex (edge) by a dyadic margin is exact in doubles,
// and with coordinates in [-3, 3] no intersection point comes closer than that margin.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "geometry/intersect.hpp"
#include "geometry/overlap.hpp"

namespace nhmd::geo {
namespace {

IdSimplex tri(std::array<index_t, 3> ids, Point3 a, Point3 b, Point3 c) { return {3, ids, {a, b, c}}; }
IdSimplex seg(index_t i, index_t j, Point3 a, Point3 b) { return {2, {i, j, 0}, {a, b, {}}}; }

TEST(Overlap, SharedEdgeFoldOnlyWhenCoplanarSameSide) {
  const Point3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  EXPECT_TRUE(improper_intersection(tri({0, 1, 2}, a, b, c), tri({0, 1, 3}, a, b, {0.5, 0.2, 0})));   // fold
  EXPECT_FALSE(improper_intersection(tri({0, 1, 2}, a, b, c), tri({0, 1, 3}, a, b, {0.5, -1, 0})));  // flat
  EXPECT_FALSE(improper_intersection(tri({0, 1, 2}, a, b, c), tri({1, 0, 3}, b, a, {0.5, 1, 1})));   // bent
}

TEST(Overlap, SharedVertex) {
  const Point3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  EXPECT_FALSE(improper_intersection(tri({0, 1, 2}, a, b, c), tri({0, 3, 4}, a, {-1, 0, 0}, {0, -1, 0})));
  EXPECT_FALSE(improper_intersection(tri({0, 1, 2}, a, b, c), tri({0, 3, 4}, a, {0, 0, 1}, {1, 1, 1})));
  EXPECT_TRUE(improper_intersection(tri({0, 1, 2}, a, b, c), tri({0, 3, 4}, a, {1, 1, 1}, {1, 1, -1})));  // pierces
  EXPECT_TRUE(improper_intersection(tri({0, 1, 2}, a, b, c), tri({0, 3, 4}, a, {2, 0, 0}, {0, 0, 1})));   // along ab
  EXPECT_TRUE(improper_intersection(tri({0, 1, 2}, a, b, c), tri({0, 3, 4}, a, {0.2, 0.2, 0}, {0.3, 0.1, 0})));
}

TEST(Overlap, DisjointIdsAndDuplicates) {
  const Point3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  EXPECT_TRUE(improper_intersection(tri({0, 1, 2}, a, b, c), tri({2, 1, 0}, c, b, a)));
  // The same point under another id is contact at a point that is not a shared node.
  EXPECT_TRUE(improper_intersection(tri({0, 1, 2}, a, b, c), tri({5, 3, 4}, a, {-1, 0, 0}, {0, -1, 0})));
  EXPECT_FALSE(improper_intersection(tri({0, 1, 2}, a, b, c), tri({5, 3, 4}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1})));
}

TEST(Overlap, Segments) {
  const Point3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  EXPECT_FALSE(improper_intersection(seg(0, 1, a, b), tri({0, 1, 2}, a, b, c)));        // an edge of it
  EXPECT_FALSE(improper_intersection(seg(0, 7, a, {0, 0, 1}), tri({0, 1, 2}, a, b, c)));  // leaves the vertex
  EXPECT_TRUE(improper_intersection(seg(0, 7, a, {1, 1, 0}), tri({0, 1, 2}, a, b, c)));   // runs inside
  EXPECT_FALSE(improper_intersection(seg(0, 7, a, {-1, -1, 0}), tri({0, 1, 2}, a, b, c)));
  EXPECT_TRUE(improper_intersection(seg(8, 7, {0.2, 0.2, -1}, {0.2, 0.2, 1}), tri({0, 1, 2}, a, b, c)));
  EXPECT_TRUE(improper_intersection(seg(0, 1, a, b), seg(0, 2, a, {2, 0, 0})));   // collinear, same way
  EXPECT_FALSE(improper_intersection(seg(0, 1, a, b), seg(0, 2, a, {-2, 0, 0})));  // opposite
  EXPECT_FALSE(improper_intersection(seg(0, 1, a, b), seg(0, 2, a, c)));
  EXPECT_TRUE(improper_intersection(seg(3, 4, {0.5, -1, 0}, {0.5, 1, 0}), seg(0, 1, a, b)));
}

// --- property: agreement with the margin oracle ------------------------------------------------
constexpr double kMargin = 0x1p-20;

Point3 lerp(const Point3& p, const Point3& q, double t) {
  return {p[0] + (q[0] - p[0]) * t, p[1] + (q[1] - p[1]) * t, p[2] + (q[2] - p[2]) * t};
}
rc::Gen<Point3> small_point() {
  return rc::gen::map(rc::gen::tuple(rc::gen::inRange(-3, 4), rc::gen::inRange(-3, 4), rc::gen::inRange(-3, 4)),
                      [](std::tuple<int, int, int> t) {
                        return Point3{double(std::get<0>(t)), double(std::get<1>(t)), double(std::get<2>(t))};
                      });
}

// Triangle abc away from vertex a: the quad (a + m(b-a), b, c, a + m(c-a)) as two triangles.
bool away_from_vertex_meets(const Point3& a, const Point3& b, const Point3& c, const Point3* t) {
  const Point3 ab = lerp(a, b, kMargin), ac = lerp(a, c, kMargin);
  return triangles_intersect(ab, b, c, t[0], t[1], t[2]) || triangles_intersect(ab, c, ac, t[0], t[1], t[2]);
}

RC_GTEST_PROP(OverlapProperty, SharedVertexAgreesWithMarginOracle, ()) {
  const Point3 a = *small_point(), b = *small_point(), c = *small_point(), d = *small_point(), e = *small_point();
  RC_PRE(!collinear(a, b, c) && !collinear(a, d, e));
  const IdSimplex s = tri({0, 1, 2}, a, b, c), t = tri({0, 3, 4}, a, d, e);
  const Point3 tt[3] = {a, d, e};
  const bool oracle = away_from_vertex_meets(a, b, c, tt);
  RC_ASSERT(improper_intersection(s, t) == oracle);
  RC_ASSERT(improper_intersection(t, s) == oracle);
}

RC_GTEST_PROP(OverlapProperty, SharedEdgeAgreesWithMarginOracle, ()) {
  const Point3 a = *small_point(), b = *small_point(), c = *small_point(), d = *small_point();
  RC_PRE(!collinear(a, b, c) && !collinear(a, b, d));
  // abd away from edge ab: the triangle (a + m(d-a), b + m(d-b), d).
  const bool oracle = triangles_intersect(a, b, c, lerp(a, d, kMargin), lerp(b, d, kMargin), d);
  RC_ASSERT(improper_intersection(tri({0, 1, 2}, a, b, c), tri({1, 0, 3}, b, a, d)) == oracle);
}

RC_GTEST_PROP(OverlapProperty, SegmentFromSharedVertexAgreesWithMarginOracle, ()) {
  const Point3 a = *small_point(), b = *small_point(), c = *small_point(), q = *small_point();
  RC_PRE(!collinear(a, b, c) && q != a);
  const bool oracle = segment_intersects_triangle(lerp(a, q, kMargin), q, a, b, c);
  RC_ASSERT(improper_intersection(seg(0, 9, a, q), tri({0, 1, 2}, a, b, c)) == oracle);
}

RC_GTEST_PROP(OverlapProperty, NoSharedIdsIsPlainIntersection, ()) {
  const Point3 a = *small_point(), b = *small_point(), c = *small_point();
  const Point3 d = *small_point(), e = *small_point(), f = *small_point();
  RC_PRE(!collinear(a, b, c) && !collinear(d, e, f));
  RC_ASSERT(improper_intersection(tri({0, 1, 2}, a, b, c), tri({3, 4, 5}, d, e, f)) ==
            triangles_intersect(a, b, c, d, e, f));
}

}  // namespace
}  // namespace nhmd::geo
