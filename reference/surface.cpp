// tool_surface and compare_inside (see inside.hpp): plain C++ over the two oracles.
#include <fmt/format.h>

#include "mesh/error.hpp"
#include "reference/faces.hpp"
#include "reference/inside.hpp"
#include "reference/validity.hpp"

#include <algorithm>

namespace nhmd::ref {

const char* side_name(Side s) {
  switch (s) {
    case Side::outside: return "outside";
    case Side::inside: return "inside";
    case Side::boundary: return "boundary";
  }
  return "?";
}

Surface tool_surface(const MeshArrays& tool) {
  std::vector<std::array<index_t, 4>> faces;
  bool volume = false;
  for (CellType t : tool.cell_types) volume = volume || dimension(t) == 3;
  if (volume) {
    faces = boundary_faces(tool);
  } else {
    for (std::size_t c = 0; c < tool.num_cells(); ++c)
      if (dimension(tool.cell_types[c]) == 2) {
        const auto n = tool.cell(c);
        faces.push_back({n[0], n[1], n[2], n.size() == 4 ? n[3] : invalid_index});
      }
  }
  if (faces.empty()) throw InputError("tool has no 2D or 3D cells: it has no closed surface");
  Surface s;
  for (const auto& f : faces) {
    if (f[3] == invalid_index) continue;
    Sliver q;
    for (int k = 0; k < 4; ++k) q.p[k] = tool.points[f[k]];
    if (cgal_orientation(q.p[0], q.p[1], q.p[2], q.p[3]) == 0) continue;  // planar: no sliver
    q.lo = q.hi = q.p[0];
    for (const auto& c : q.p)
      for (int k = 0; k < 3; ++k) q.lo[k] = std::min(q.lo[k], c[k]), q.hi[k] = std::max(q.hi[k], c[k]);
    s.sliver_max_dx = std::max(s.sliver_max_dx, q.hi[0] - q.lo[0]);
    s.slivers.push_back(q);
  }
  std::sort(s.slivers.begin(), s.slivers.end(), [](const Sliver& a, const Sliver& b) { return a.lo[0] < b.lo[0]; });
  std::vector<index_t> remap(tool.num_points(), invalid_index);
  for (const auto& t : triangulate(faces)) {
    std::array<index_t, 3> r;
    for (int k = 0; k < 3; ++k) {
      if (remap[t[k]] == invalid_index) {
        remap[t[k]] = static_cast<index_t>(s.points.size());
        s.points.push_back(tool.points[t[k]]);
      }
      r[k] = remap[t[k]];
    }
    s.triangles.push_back(r);
  }
  return s;
}

std::optional<Side> sliver_side(const Surface& s, const std::array<double, 3>& p, OrientFn orient) {
  // Slivers whose lo[0] lies in [p.x - max dx, p.x] are the only ones whose box can hold p.
  auto first = std::lower_bound(s.slivers.begin(), s.slivers.end(), p[0] - s.sliver_max_dx,
                                [](const Sliver& q, double x) { return q.lo[0] < x; });
  bool on = false;
  for (auto it = first; it != s.slivers.end() && it->lo[0] <= p[0]; ++it) {
    const Sliver& q = *it;
    bool in_box = true;
    for (int k = 0; k < 3; ++k) in_box = in_box && q.lo[k] <= p[k] && p[k] <= q.hi[k];
    if (!in_box) continue;
    const auto& [a, b, c, d] = q.p;
    const int o = orient(a, b, c, d);
    const int sg[4] = {orient(p, b, c, d), orient(a, p, c, d), orient(a, b, p, d), orient(a, b, c, p)};
    bool closed = true, open = true;
    for (int x : sg) {
      closed = closed && (x == o || x == 0);
      open = open && x == o;
    }
    if (open) return Side::inside;
    on = on || closed;
  }
  if (on) return Side::boundary;
  return std::nullopt;
}

Verdict compare_inside(const Surface& s, std::span<const std::array<double, 3>> points) {
  Verdict v;
  v.oracle = "inside";
  const CgalInside cgal(s);
  const TetgenInside tg(s);
  std::size_t n[3] = {0, 0, 0};
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Side a = cgal.side(points[i]), b = tg.side(points[i]);
    ++n[static_cast<int>(a)];
    if (a == b) continue;
    Offender o;
    o.kind = "inside_disagreement";
    o.nodes = {static_cast<index_t>(i)};
    o.points = {points[i]};
    o.detail = fmt::format("point {} ({}, {}, {}): CGAL says {}, TetGen says {}", i, points[i][0], points[i][1],
                           points[i][2], side_name(a), side_name(b));
    v.add(std::move(o));
  }
  v.tallies["points"] = points.size();
  v.tallies["outside"] = n[0];
  v.tallies["inside"] = n[1];
  v.tallies["boundary"] = n[2];
  v.tallies["tetgen_tets"] = tg.num_tets();
  return v;
}

}  // namespace nhmd::ref
