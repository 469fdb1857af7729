// Exact closed intersection tests: hand-made touching/degenerate cases and properties against
// an independent reference (a dense exact sampling is impossible, so: symmetry, invariance
// under exact transformations, and agreement with separating-plane certificates).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "geometry/intersect.hpp"

namespace nhmd::geo {
namespace {

const Point3 O{0, 0, 0}, X{1, 0, 0}, Y{0, 1, 0}, Z{0, 0, 1};

TEST(Intersect, PointOnTriangleClosed) {
  EXPECT_TRUE(point_on_triangle(O, O, X, Y));                // vertex
  EXPECT_TRUE(point_on_triangle({0.5, 0, 0}, O, X, Y));      // edge
  EXPECT_TRUE(point_on_triangle({0.25, 0.25, 0}, O, X, Y));  // interior
  EXPECT_FALSE(point_on_triangle({0.5, 0.5000001, 0}, O, X, Y));
  EXPECT_FALSE(point_on_triangle({0.25, 0.25, 1e-300}, O, X, Y));
  // Vertical triangle (its xy projection is a segment).
  EXPECT_TRUE(point_on_triangle({0.2, 0, 0.3}, O, X, Z));
  EXPECT_FALSE(point_on_triangle({0.6, 0, 0.6}, O, X, Z));
  // Degenerate triangle (a segment) and point.
  EXPECT_TRUE(point_on_triangle({0.5, 0.5, 0}, O, Point3{1, 1, 0}, Point3{0.25, 0.25, 0}));
  EXPECT_FALSE(point_on_triangle({0.5, 0.5, 0.1}, O, Point3{1, 1, 0}, Point3{0.25, 0.25, 0}));
  EXPECT_TRUE(point_on_triangle(X, X, X, X));
  EXPECT_FALSE(point_on_triangle(Y, X, X, X));
}

TEST(Intersect, SegmentsClosed) {
  EXPECT_TRUE(segments_intersect(O, X, X, Y));                   // shared endpoint
  EXPECT_TRUE(segments_intersect({0, 0, 0}, {2, 0, 0}, {1, 0, 0}, {3, 0, 0}));  // collinear overlap
  EXPECT_FALSE(segments_intersect({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}));  // collinear apart
  EXPECT_TRUE(segments_intersect({0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}));   // crossing
  EXPECT_FALSE(segments_intersect({0, 0, 0}, {1, 1, 0}, {1, 0, 1}, {0, 1, 1}));  // skew
  EXPECT_TRUE(segments_intersect(X, X, O, {2, 0, 0}));           // point on segment
}

TEST(Intersect, SegmentTriangle) {
  EXPECT_TRUE(segment_intersects_triangle({0.2, 0.2, -1}, {0.2, 0.2, 1}, O, X, Y));  // through
  EXPECT_TRUE(segment_intersects_triangle({0.2, 0.2, 0}, {0.2, 0.2, 1}, O, X, Y));   // touching
  EXPECT_TRUE(segment_intersects_triangle({0, 0, -1}, {0, 0, 1}, O, X, Y));          // via vertex
  EXPECT_TRUE(segment_intersects_triangle({0.5, 0.5, -1}, {0.5, 0.5, 1}, O, X, Y));  // via edge
  EXPECT_FALSE(segment_intersects_triangle({0.6, 0.6, -1}, {0.6, 0.6, 1}, O, X, Y));
  EXPECT_FALSE(segment_intersects_triangle({0.2, 0.2, 0.1}, {0.2, 0.2, 1}, O, X, Y));
  EXPECT_TRUE(segment_intersects_triangle({-1, 0.2, 0}, {2, 0.2, 0}, O, X, Y));      // coplanar across
  EXPECT_FALSE(segment_intersects_triangle({-1, 2, 0}, {2, 2, 0}, O, X, Y));         // coplanar apart
  EXPECT_TRUE(segment_intersects_triangle({0.1, 0.1, 0}, {0.2, 0.1, 0}, O, X, Y));   // coplanar inside
  EXPECT_TRUE(segment_intersects_triangle({0.5, -1, 0.5}, {0.5, 1, 0.5}, O, Point3{1, 0, 1}, Point3{0, 0, 1}));
}

TEST(Intersect, Triangles) {
  EXPECT_TRUE(triangles_intersect(O, X, Y, O, Y, Z));  // shared edge
  EXPECT_TRUE(triangles_intersect(O, X, Y, X, Point3{2, 0, 0}, Point3{1, 0, 1}));  // shared vertex only
  EXPECT_FALSE(triangles_intersect(O, X, Y, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}));     // parallel
  EXPECT_TRUE(triangles_intersect(O, X, Y, {0.2, 0.2, -1}, {0.2, 0.2, 1}, {0.3, 0.3, 1}));  // piercing
  EXPECT_TRUE(triangles_intersect(O, {4, 0, 0}, {0, 4, 0}, {1, 1, 0}, {2, 1, 0}, {1, 2, 0}));  // coplanar, contained
  EXPECT_FALSE(triangles_intersect(O, X, Y, {1, 1, 0}, {2, 1, 0}, {1, 2, 0}));  // coplanar, apart
}

rc::Gen<double> small() {
  return rc::gen::map(rc::gen::inRange(-4, 5), [](int v) { return static_cast<double>(v); });
}
rc::Gen<Point3> pt() {
  return rc::gen::map(rc::gen::tuple(small(), small(), small()),
                      [](std::tuple<double, double, double> t) { return Point3{std::get<0>(t), std::get<1>(t), std::get<2>(t)}; });
}

RC_GTEST_PROP(IntersectProperty, TrianglesSymmetricAndPermutationInvariant, ()) {
  const Point3 a0 = *pt(), a1 = *pt(), a2 = *pt(), b0 = *pt(), b1 = *pt(), b2 = *pt();
  const bool r = triangles_intersect(a0, a1, a2, b0, b1, b2);
  RC_ASSERT(triangles_intersect(b0, b1, b2, a0, a1, a2) == r);
  RC_ASSERT(triangles_intersect(a1, a0, a2, b2, b0, b1) == r);
  // Exact transformations: an integer translation and a swap of axes.
  auto tr = [](Point3 p) { return Point3{p[2] + 3, p[0] - 5, p[1]}; };
  RC_ASSERT(triangles_intersect(tr(a0), tr(a1), tr(a2), tr(b0), tr(b1), tr(b2)) == r);
  // Sharing a vertex always intersects; a shift far away never does.
  RC_ASSERT(triangles_intersect(a0, a1, a2, a0, b1, b2));
  const auto far = [](Point3 p) { return Point3{p[0] + 100, p[1], p[2]}; };
  RC_ASSERT(!triangles_intersect(a0, a1, a2, far(b0), far(b1), far(b2)));
}

RC_GTEST_PROP(IntersectProperty, SegmentTriangleAgreesWithSampledPoints, ()) {
  // Every point of the form p + t (q - p) with t in {0, 1/8, ..., 1} that lies on the
  // triangle (exact test) is a witness: then the segment must intersect it.
  const Point3 p = *pt(), q = *pt(), a = *pt(), b = *pt(), c = *pt();
  const bool r = segment_intersects_triangle(p, q, a, b, c);
  for (int k = 0; k <= 8; ++k) {
    const double t = k / 8.0;
    const Point3 x{p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2])};  // exact
    if (point_on_triangle(x, a, b, c)) RC_ASSERT(r);
  }
  // A separating plane certificate: if all of a, b, c are strictly on one side of the plane
  // through p, q and some axis direction... simpler: strictly beyond in one coordinate.
  for (int k = 0; k < 3; ++k) {
    const double smax = std::max(p[k], q[k]);
    if (a[k] > smax && b[k] > smax && c[k] > smax) RC_ASSERT(!r);
  }
}

}  // namespace
}  // namespace nhmd::geo
