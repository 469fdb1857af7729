// The fast paths of check::improper_pairs (triangles sharing one vertex or none) decide like
// geo::improper_intersection, on random triangle pairs with small integer coordinates (so
// that coplanar pairs, collinear edges and touching corners are frequent).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <random>

#include "check/self_overlap.hpp"
#include "geometry/intersect.hpp"

namespace nhmd::check {
namespace {

// Each property run checks 200 pairs from a std::mt19937 seeded by RapidCheck (printed on
// failure with the pair).
RC_GTEST_PROP(SelfOverlap, FastPathsAgreeWithImproperIntersection, ()) {
  const auto seed = *rc::gen::inRange<std::uint32_t>(0, 1u << 30);
  std::mt19937 rng(seed);
  auto coord = [&](int n) { return double(std::uniform_int_distribution<int>(0, n - 1)(rng)); };
  for (int trial = 0; trial < 200; ++trial) {
    const bool planar = rng() % 3 != 0;
    const int shared = static_cast<int>(rng() % 3);  // 0, 1 or 2 shared vertices
    std::array<geo::Point3, 6> p;
    for (auto& q : p) q = {coord(4), coord(4), planar ? 0.0 : coord(3)};
    geo::IdSimplex a{3, {0, 1, 2}, {p[0], p[1], p[2]}};
    geo::IdSimplex b{3, {3, 4, 5}, {p[3], p[4], p[5]}};
    // Share the first `shared` vertices of a (same id, same point), from a random position of b.
    const int at = static_cast<int>(rng() % 3);
    for (int s = 0; s < shared; ++s) {
      b.ids[(at + s) % 3] = a.ids[s];
      b.p[(at + s) % 3] = a.p[s];
    }
    if (geo::collinear(a.p[0], a.p[1], a.p[2]) || geo::collinear(b.p[0], b.p[1], b.p[2])) continue;
    const bool expected = geo::improper_intersection(a, b);
    const auto pairs = improper_pairs({OwnedSimplex{a, 0}, OwnedSimplex{b, 1}});
    RC_ASSERT(pairs.size() == (expected ? 1u : 0u));
  }
}

}  // namespace
}  // namespace nhmd::check
