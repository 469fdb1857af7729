#include "check/tool_coverage.hpp"

#include <fmt/format.h>

#include "check/corner_tets.hpp"
#include "geometry/predicates.hpp"
#include "insert/inside.hpp"

namespace nhmd::check {

void check_tool_coverage(const MeshArrays& tool, const insert::ToolSurface& surface, InputCheck& out) {
  if (!surface.from_volume) return;
  const insert::InsideTest inside(surface);
  std::vector<char> done(tool.num_cells(), 0);
  for (std::size_t t = 0; t < surface.triangles.size(); ++t) {
    const index_t c = surface.source_cell[t];
    if (done[c]) continue;
    done[c] = 1;
    const CellType type = tool.cell_types[c];
    const auto nodes = tool.cell(c);
    // A point strictly inside each positive corner tet, near its corner: one of them inside
    // the tool's surface is enough (a warped face may cut a corner tet; a part of the tool
    // nested in another puts every corner of the cells along it in the doubly covered region).
    bool any_inside = false, decided = false;
    insert::Side s = insert::Side::outside;
    geo::Point3 q{};
    for (const auto& ct : corner_tets(type)) {
      const geo::Point3& p0 = tool.points[nodes[ct[0]]];
      const geo::Point3& p1 = tool.points[nodes[ct[1]]];
      const geo::Point3& p2 = tool.points[nodes[ct[2]]];
      const geo::Point3& p3 = tool.points[nodes[ct[3]]];
      geo::Point3 r{};
      for (int k = 0; k < 3; ++k) r[k] = (5 * p0[k] + p1[k] + p2[k] + p3[k]) / 8;
      // Strictly inside the (positive) corner tet: each face sees r on the tet's side.
      if (geo::orient3d(r, p1, p2, p3) <= 0 || geo::orient3d(p0, r, p2, p3) <= 0 ||
          geo::orient3d(p0, p1, r, p3) <= 0 || geo::orient3d(p0, p1, p2, r) <= 0)
        continue;  // too thin to place a point in double: not decided by this corner
      const insert::Side side = inside.classify(r);
      if (!decided || side == insert::Side::boundary) {
        s = side;
        q = r;
      }
      decided = true;
      if (side == insert::Side::inside) {
        any_inside = true;
        break;
      }
    }
    if (!decided || any_inside) continue;
    out.add({ProblemKind::tool_covered_twice, {c},
             s == insert::Side::outside
                 ? fmt::format("{}: the point ({}, {}, {}) inside it is covered by another part of the tool too "
                               "(the tool's surface encloses it an even number of times)",
                               name(type), q[0], q[1], q[2])
                 : fmt::format("{}: the tool's surface passes through the point ({}, {}, {}) inside it",
                               name(type), q[0], q[1], q[2])});
  }
}

}  // namespace nhmd::check
