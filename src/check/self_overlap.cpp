#include "check/self_overlap.hpp"

#include <algorithm>

#include "geometry/box_tree.hpp"
#include "geometry/intersect.hpp"

namespace nhmd::check {

std::vector<std::pair<index_t, index_t>> improper_pairs(const std::vector<OwnedSimplex>& simplices) {
  const std::size_t n = simplices.size();
  std::vector<char> usable(n, 1);
  std::vector<geo::Box3> boxes(n);
  for (std::size_t i = 0; i < n; ++i) {
    const geo::IdSimplex& s = simplices[i].s;
    boxes[i] = geo::bounding_box(std::span<const geo::Point3>(s.p.data(), static_cast<std::size_t>(s.size)));
    usable[i] = s.size == 3 ? !geo::collinear(s.p[0], s.p[1], s.p[2]) : s.p[0] != s.p[1];
    if (!usable[i]) boxes[i] = geo::Box3{};  // empty: never reported
  }
  const geo::BoxTree tree(boxes);
  std::vector<std::pair<index_t, index_t>> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (!usable[i]) continue;
    const OwnedSimplex& a = simplices[i];
    tree.for_each_overlap(boxes[i], [&](index_t j) {
      if (j <= i || !usable[j]) return;
      const OwnedSimplex& b = simplices[j];
      if (a.owner == b.owner) return;
      const std::pair<index_t, index_t> key = std::minmax(a.owner, b.owner);
      if (!out.empty() && out.back() == key) return;  // cheap repeat filter; sorted below
      if (geo::improper_intersection(a.s, b.s)) out.emplace_back(key);
    });
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace nhmd::check
