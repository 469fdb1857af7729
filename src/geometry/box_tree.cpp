// BoxTree construction: top-down median split of the item centres along the longest axis of
// their bounds; ties broken by item id so the tree is the same on every platform.
#include "geometry/box_tree.hpp"

#include <algorithm>
#include <numeric>

namespace nhmd::geo {

BoxTree::BoxTree(std::span<const Box3> boxes, int leaf_size) {
  const index_t leaf = static_cast<index_t>(std::max(1, leaf_size));
  for (std::size_t i = 0; i < boxes.size(); ++i)
    if (!boxes[i].empty()) items_.push_back(static_cast<index_t>(i));
  if (items_.empty()) return;
  std::vector<Point3> centre(boxes.size());
  for (index_t i : items_) centre[i] = boxes[i].center();
  nodes_.reserve(2 * (items_.size() / leaf + 1));
  nodes_.push_back({});
  struct Job {
    index_t node, lo, hi;
  };
  std::vector<Job> jobs{{0, 0, static_cast<index_t>(items_.size())}};
  while (!jobs.empty()) {
    const Job j = jobs.back();
    jobs.pop_back();
    Box3 box, cbox;
    for (index_t k = j.lo; k < j.hi; ++k) {
      box.extend(boxes[items_[k]]);
      cbox.extend(centre[items_[k]]);
    }
    nodes_[j.node].box = box;
    if (j.hi - j.lo <= leaf) {
      nodes_[j.node].first = j.lo;
      nodes_[j.node].count = j.hi - j.lo;
      continue;
    }
    const Vec3 ext = cbox.size();
    const int axis = ext[0] >= ext[1] && ext[0] >= ext[2] ? 0 : (ext[1] >= ext[2] ? 1 : 2);
    const index_t mid = j.lo + (j.hi - j.lo) / 2;
    std::nth_element(items_.begin() + j.lo, items_.begin() + mid, items_.begin() + j.hi, [&](index_t a, index_t b) {
      return centre[a][axis] < centre[b][axis] || (centre[a][axis] == centre[b][axis] && a < b);
    });
    const index_t left = static_cast<index_t>(nodes_.size());
    nodes_.push_back({});
    nodes_.push_back({});
    nodes_[j.node].first = left;
    nodes_[j.node].count = 0;
    jobs.push_back({left + 1, mid, j.hi});
    jobs.push_back({left, j.lo, mid});
  }
  boxes_.resize(items_.size());
  for (std::size_t k = 0; k < items_.size(); ++k) boxes_[k] = boxes[items_[k]];
}

void BoxTree::overlapping(const Box3& query, std::vector<index_t>& out) const {
  out.clear();
  for_each_overlap(query, [&](index_t i) { out.push_back(i); });
  std::sort(out.begin(), out.end());
}

}  // namespace nhmd::geo
