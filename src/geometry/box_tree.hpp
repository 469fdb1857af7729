// BoxTree: a static bounding-volume hierarchy over closed axis-aligned boxes (one per
// triangle, cell, ...), answering "which boxes overlap this box / contain this point".
// Built once by median splits along the longest axis; deterministic; queries are read-only
// and may run from several threads at once.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "geometry/vec3.hpp"
#include "mesh/index.hpp"

namespace nhmd::geo {

class BoxTree {
 public:
  BoxTree() = default;
  /// boxes[i] is the box of item i; empty boxes are never reported. leaf_size >= 1.
  explicit BoxTree(std::span<const Box3> boxes, int leaf_size = 4);

  /// Calls visit(i) for every item whose box overlaps `query` (closed). Order: tree order
  /// (deterministic); use overlapping() for ascending ids.
  template <class Visit>
  void for_each_overlap(const Box3& query, Visit&& visit) const {
    if (nodes_.empty()) return;
    index_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes_[stack[--top]];
      if (!n.box.overlaps(query)) continue;
      if (n.count > 0) {
        for (index_t k = n.first; k < n.first + n.count; ++k)
          if (boxes_[k].overlaps(query)) visit(items_[k]);
      } else {
        stack[top++] = n.first;      // left child
        stack[top++] = n.first + 1;  // right child
      }
    }
  }
  /// Items whose box overlaps `query`, ascending, into out (cleared first).
  void overlapping(const Box3& query, std::vector<index_t>& out) const;
  /// Items whose box contains p, ascending.
  void containing(const Point3& p, std::vector<index_t>& out) const { overlapping(Box3{p, p}, out); }

  [[nodiscard]] std::size_t size() const { return items_.size(); }
  [[nodiscard]] Box3 bounds() const { return nodes_.empty() ? Box3{} : nodes_[0].box; }

 private:
  struct Node {
    Box3 box;
    index_t first = 0;  // leaf: first slot in items_/boxes_; inner: index of the left child
    index_t count = 0;  // leaf: number of items (> 0); inner: 0
  };
  std::vector<Node> nodes_;
  std::vector<index_t> items_;  // item ids in tree order
  std::vector<Box3> boxes_;     // their boxes, same order
};

}  // namespace nhmd::geo
