// BoxTree and NearestPoint against brute force on seeded random inputs with many ties.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "geometry/box_tree.hpp"
#include "geometry/nearest_point.hpp"

namespace nhmd::geo {
namespace {

TEST(BoxTree, MatchesBruteForce) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<int> u(0, 20), w(0, 4);
    std::vector<Box3> boxes(500);
    for (auto& b : boxes)
      for (int k = 0; k < 3; ++k) {
        b.lo[k] = u(rng);
        b.hi[k] = b.lo[k] + w(rng);
      }
    boxes[17] = Box3{};  // an empty box is never reported
    const BoxTree tree(boxes, 3);
    EXPECT_EQ(tree.size(), boxes.size() - 1);
    std::vector<index_t> got;
    for (int q = 0; q < 200; ++q) {
      Box3 query;
      for (int k = 0; k < 3; ++k) {
        query.lo[k] = u(rng);
        query.hi[k] = query.lo[k] + w(rng);
      }
      tree.overlapping(query, got);
      std::vector<index_t> want;
      for (std::size_t i = 0; i < boxes.size(); ++i)
        if (!boxes[i].empty() && boxes[i].overlaps(query)) want.push_back(static_cast<index_t>(i));
      ASSERT_EQ(got, want) << "seed " << seed << " query " << q;
    }
  }
}

TEST(BoxTree, EmptyInput) {
  const BoxTree tree(std::vector<Box3>{});
  std::vector<index_t> got{1, 2};
  tree.containing({0, 0, 0}, got);
  EXPECT_TRUE(got.empty());
}

TEST(NearestPoint, MatchesBruteForceWithSmallestIdOnTies) {
  std::mt19937_64 rng(99);
  std::uniform_int_distribution<int> u(0, 6);
  std::vector<Point3> pts(400);
  for (auto& p : pts) p = {double(u(rng)), double(u(rng)), double(u(rng))};  // many duplicates
  std::vector<index_t> subset;
  for (index_t i = 0; i < pts.size(); i += 3) subset.push_back(i);
  const NearestPoint all(pts), some(pts, subset);
  for (int q = 0; q < 300; ++q) {
    const Point3 x{u(rng) + 0.5 * (q % 2), double(u(rng)), u(rng) - 0.5};
    auto brute = [&](const std::vector<index_t>& ids) {
      index_t best = invalid_index;
      double bd = 1e300;
      for (index_t i : ids) {
        const double d = distance2(pts[i], x);
        if (d < bd || (d == bd && i < best)) bd = d, best = i;
      }
      return best;
    };
    std::vector<index_t> every(pts.size());
    for (index_t i = 0; i < pts.size(); ++i) every[i] = i;
    ASSERT_EQ(all.nearest(x), brute(every)) << "query " << q;
    ASSERT_EQ(some.nearest(x), brute(subset)) << "query " << q;
  }
  EXPECT_EQ(NearestPoint(std::vector<Point3>{}).nearest({0, 0, 0}), invalid_index);
}

}  // namespace
}  // namespace nhmd::geo
