// NearestPoint: a k-d tree stored implicitly (median of each range at its middle, split axis
// cycling x, y, z), built with nth_element on (coordinate, id) so it is deterministic.
#include "geometry/nearest_point.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace nhmd::geo {

NearestPoint::NearestPoint(std::span<const Point3> points, std::span<const index_t> ids) {
  if (ids.empty()) {
    ids_.resize(points.size());
    std::iota(ids_.begin(), ids_.end(), index_t{0});
  } else {
    ids_.assign(ids.begin(), ids.end());
  }
  std::vector<Point3> all(points.begin(), points.end());
  points_.resize(ids_.size());
  for (std::size_t k = 0; k < ids_.size(); ++k) points_[k] = all[ids_[k]];
  build(0, ids_.size(), 0);
}

void NearestPoint::build(std::size_t lo, std::size_t hi, int depth) {
  if (hi - lo <= 1) return;
  const int axis = depth % 3;
  const std::size_t mid = lo + (hi - lo) / 2;
  std::vector<std::size_t> idx(hi - lo);
  std::iota(idx.begin(), idx.end(), lo);
  std::nth_element(idx.begin(), idx.begin() + (mid - lo), idx.end(), [&](std::size_t a, std::size_t b) {
    return points_[a][axis] < points_[b][axis] || (points_[a][axis] == points_[b][axis] && ids_[a] < ids_[b]);
  });
  std::vector<Point3> p(hi - lo);
  std::vector<index_t> id(hi - lo);
  for (std::size_t k = 0; k < idx.size(); ++k) {
    p[k] = points_[idx[k]];
    id[k] = ids_[idx[k]];
  }
  std::copy(p.begin(), p.end(), points_.begin() + lo);
  std::copy(id.begin(), id.end(), ids_.begin() + lo);
  build(lo, mid, depth + 1);
  build(mid + 1, hi, depth + 1);
}

void NearestPoint::search(std::size_t lo, std::size_t hi, int depth, const Point3& q, double& best_d2,
                          index_t& best_id) const {
  if (lo >= hi) return;
  const std::size_t mid = lo + (hi - lo) / 2;
  const double d2 = distance2(points_[mid], q);
  if (d2 < best_d2 || (d2 == best_d2 && ids_[mid] < best_id)) {
    best_d2 = d2;
    best_id = ids_[mid];
  }
  const int axis = depth % 3;
  const double delta = q[axis] - points_[mid][axis];
  const bool left_first = delta <= 0;
  if (left_first) search(lo, mid, depth + 1, q, best_d2, best_id);
  else search(mid + 1, hi, depth + 1, q, best_d2, best_id);
  // Visit the far side unless it is strictly farther than the best (ties may hold smaller ids).
  if (delta * delta <= best_d2) {
    if (left_first) search(mid + 1, hi, depth + 1, q, best_d2, best_id);
    else search(lo, mid, depth + 1, q, best_d2, best_id);
  }
}

index_t NearestPoint::nearest(const Point3& q) const {
  double best = std::numeric_limits<double>::infinity();
  index_t id = invalid_index;
  search(0, ids_.size(), 0, q, best, id);
  return id;
}

}  // namespace nhmd::geo
