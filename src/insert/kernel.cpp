// A kernel point of a pocket (kernel.hpp): maximise t subject to n_i . x + t <= n_i . a_i for
// every face plane (unit outward normal n_i through a_i) and x in the pocket's box, by a dense
// tableau simplex with Bland's rule (a pocket has a few dozen planes). Variables are shifted so
// that the origin is feasible: x = lo + y (y >= 0), t = t' - M with M large enough.
#include "insert/kernel.hpp"

#include <cmath>
#include <vector>

namespace nhmd::insert {

KernelPoint kernel_point(std::span<const std::array<geo::Point3, 3>> triangles) {
  geo::Box3 box;
  for (const auto& t : triangles)
    for (const auto& p : t) box.extend(p);
  KernelPoint out;
  if (box.empty()) return out;
  out.point = box.center();
  const geo::Vec3 size = box.size();
  const double diag = geo::norm(size);
  struct Plane {
    geo::Vec3 n;
    double rhs;  // n . (a - lo)
  };
  std::vector<Plane> planes;
  double M = 0;
  for (const auto& t : triangles) {
    const geo::Vec3 n = geo::cross(geo::sub(t[1], t[0]), geo::sub(t[2], t[0]));
    const double len = geo::norm(n);
    if (!(len > 0)) continue;
    const geo::Vec3 u = geo::scale(n, 1 / len);
    const double rhs = geo::dot(u, geo::sub(t[0], box.lo));
    planes.push_back({u, rhs});
    M = std::max(M, -rhs);
  }
  M += diag;
  // Rows: planes, then y_k <= size_k, then t' <= M + diag. Columns: y0 y1 y2 t', slacks, rhs.
  const std::size_t m = planes.size() + 4, nv = 4, cols = nv + m + 1;
  std::vector<double> T((m + 1) * cols, 0.0);
  auto at = [&](std::size_t r, std::size_t c) -> double& { return T[r * cols + c]; };
  std::vector<std::size_t> basis(m);
  for (std::size_t i = 0; i < m; ++i) {
    if (i < planes.size()) {
      for (int k = 0; k < 3; ++k) at(i, k) = planes[i].n[k];
      at(i, 3) = 1;
      at(i, cols - 1) = planes[i].rhs + M;
    } else if (i < planes.size() + 3) {
      at(i, i - planes.size()) = 1;
      at(i, cols - 1) = size[i - planes.size()];
    } else {
      at(i, 3) = 1;
      at(i, cols - 1) = M + diag;
    }
    at(i, nv + i) = 1;
    basis[i] = nv + i;
  }
  at(m, 3) = -1;  // objective row: maximise t'  (reduced costs, negative = improving)
  const double eps = 1e-12;
  for (int iter = 0; iter < 500; ++iter) {
    std::size_t enter = cols;
    for (std::size_t c = 0; c + 1 < cols; ++c)
      if (at(m, c) < -eps) {
        enter = c;  // Bland: the first improving column
        break;
      }
    if (enter == cols) break;
    std::size_t leave = m;
    double best = 0;
    for (std::size_t r = 0; r < m; ++r)
      if (at(r, enter) > eps) {
        const double ratio = at(r, cols - 1) / at(r, enter);
        if (leave == m || ratio < best - eps || (ratio <= best + eps && basis[r] < basis[leave])) {
          leave = r;
          best = ratio;
        }
      }
    if (leave == m) break;  // unbounded: cannot happen with the box rows
    const double piv = at(leave, enter);
    for (std::size_t c = 0; c < cols; ++c) at(leave, c) /= piv;
    for (std::size_t r = 0; r <= m; ++r) {
      if (r == leave) continue;
      const double f = at(r, enter);
      if (f == 0) continue;
      for (std::size_t c = 0; c < cols; ++c) at(r, c) -= f * at(leave, c);
    }
    basis[leave] = enter;
  }
  std::array<double, 4> x{0, 0, 0, 0};
  for (std::size_t r = 0; r < m; ++r)
    if (basis[r] < nv) x[basis[r]] = at(r, cols - 1);
  out.point = {box.lo[0] + x[0], box.lo[1] + x[1], box.lo[2] + x[2]};
  out.depth = x[3] - M;
  return out;
}

}  // namespace nhmd::insert
