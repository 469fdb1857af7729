// NearestPoint: exact-tie-deterministic nearest-neighbour queries over a fixed point set
// (a k-d tree). Used to join terminal nodes to their closest tool-surface node (paper 3.2).
// Distances are squared Euclidean in double; ties go to the smallest point id.
#pragma once
#include <span>
#include <vector>

#include "geometry/vec3.hpp"
#include "mesh/index.hpp"

namespace nhmd::geo {

class NearestPoint {
 public:
  NearestPoint() = default;
  /// Indexes points[i] for every i in `ids` (all points if `ids` is empty). The points are
  /// copied; ids are reported back as given.
  explicit NearestPoint(std::span<const Point3> points, std::span<const index_t> ids = {});

  /// The id of the indexed point closest to q (ties: smallest id); invalid_index if empty.
  [[nodiscard]] index_t nearest(const Point3& q) const;
  [[nodiscard]] std::size_t size() const { return ids_.size(); }

 private:
  void build(std::size_t lo, std::size_t hi, int depth);
  void search(std::size_t lo, std::size_t hi, int depth, const Point3& q, double& best_d2,
              index_t& best_id) const;
  std::vector<Point3> points_;  // in k-d order (median of each range at its middle)
  std::vector<index_t> ids_;
};

}  // namespace nhmd::geo
