// tool_surface and compare_inside (see inside.hpp): plain C++ over the two oracles.
#include <fmt/format.h>

#include "mesh/error.hpp"
#include "reference/faces.hpp"
#include "reference/inside.hpp"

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
  v.measures["points"] = static_cast<double>(points.size());
  v.measures["outside"] = static_cast<double>(n[0]);
  v.measures["inside"] = static_cast<double>(n[1]);
  v.measures["boundary"] = static_cast<double>(n[2]);
  v.measures["tetgen_tets"] = static_cast<double>(tg.num_tets());
  return v;
}

}  // namespace nhmd::ref
