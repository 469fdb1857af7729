#include "render/plane_section.hpp"

#include <algorithm>
#include <stdexcept>

namespace nhmd::render {

std::array<double, 2> plane_coordinates(const Plane& plane, const std::array<double, 3>& p) {
  switch (plane.axis) {
    case 0: return {p[1], p[2]};
    case 1: return {p[0], p[2]};
    case 2: return {p[0], p[1]};
    default: throw std::invalid_argument("render::Plane: axis must be 0, 1 or 2");
  }
}

namespace {
using P2 = std::array<double, 2>;

double cross(const P2& o, const P2& a, const P2& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Andrew's monotone chain: counter-clockwise, collinear points dropped.
std::vector<P2> convex_hull(std::vector<P2> pts) {
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return {};
  std::vector<P2> h(2 * pts.size());
  std::size_t k = 0;
  for (const P2& p : pts) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p) <= 0) --k;
    h[k++] = p;
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  if (h.size() < 3) return {};
  return h;
}

// The points where the edges of cell c cross the plane and its nodes on it, if the cell is
// cut: min d < 0 <= max d (half_open), else min d <= 0 <= max d with some d != 0; false otherwise.
bool cut_points(const MeshArrays& mesh, const Plane& plane, std::size_t c, bool half_open, std::vector<P2>& pts) {
  const CellType t = mesh.cell_types[c];
  const auto nodes = mesh.cell(c);
  std::array<double, 8> d{};
  double lo = 0, hi = 0;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    d[k] = mesh.points[nodes[k]][plane.axis] - plane.at;
    lo = k == 0 ? d[k] : std::min(lo, d[k]);
    hi = k == 0 ? d[k] : std::max(hi, d[k]);
  }
  if (half_open ? !(lo < 0 && hi >= 0) : !(lo <= 0 && hi >= 0 && (lo < 0 || hi > 0))) return false;
  pts.clear();
  for (std::size_t k = 0; k < nodes.size(); ++k)
    if (d[k] == 0) pts.push_back(plane_coordinates(plane, mesh.points[nodes[k]]));
  const CellDescriptor& desc = descriptor(t);
  for (int e = 0; e < desc.num_edges; ++e) {
    const int a = desc.edges[e][0], b = desc.edges[e][1];
    if ((d[a] < 0 && d[b] > 0) || (d[a] > 0 && d[b] < 0)) {
      const double s = d[a] / (d[a] - d[b]);
      const auto& pa = mesh.points[nodes[a]];
      const auto& pb = mesh.points[nodes[b]];
      std::array<double, 3> x{};
      for (int i = 0; i < 3; ++i) x[i] = pa[i] + s * (pb[i] - pa[i]);
      pts.push_back(plane_coordinates(plane, x));
    }
  }
  return true;
}

void check_axis(const Plane& plane) {
  if (plane.axis < 0 || plane.axis > 2) throw std::invalid_argument("render::Plane: axis must be 0, 1 or 2");
}
}  // namespace

std::vector<SectionPolygon> section_polygons(const MeshArrays& mesh, const Plane& plane) {
  check_axis(plane);
  std::vector<SectionPolygon> out;
  std::vector<P2> pts;
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    if (dimension(mesh.cell_types[c]) != 3 || !cut_points(mesh, plane, c, true, pts)) continue;
    std::vector<P2> hull = convex_hull(pts);
    if (!hull.empty()) out.push_back({c, std::move(hull)});
  }
  return out;
}

std::vector<SectionSegment> section_segments(const MeshArrays& mesh, const Plane& plane) {
  check_axis(plane);
  std::vector<SectionSegment> out;
  std::vector<P2> pts;
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    if (dimension(mesh.cell_types[c]) != 2 || !cut_points(mesh, plane, c, false, pts)) continue;
    double best = 0;
    SectionSegment seg{c, {}, {}};
    for (std::size_t i = 0; i < pts.size(); ++i)
      for (std::size_t j = i + 1; j < pts.size(); ++j) {
        const double dx = pts[i][0] - pts[j][0], dy = pts[i][1] - pts[j][1];
        if (dx * dx + dy * dy > best) best = dx * dx + dy * dy, seg.a = pts[i], seg.b = pts[j];
      }
    if (best > 0) out.push_back(seg);
  }
  return out;
}

}  // namespace nhmd::render
