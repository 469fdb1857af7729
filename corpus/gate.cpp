#include "gate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include "reference/cell_tables.hpp"

namespace nhmd::corpus {
namespace {

struct Box {
  std::array<double, 3> lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::infinity()};
  std::array<double, 3> hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()};
  void add(const std::array<double, 3>& p) {
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  }
  [[nodiscard]] bool meets(const Box& o) const {
    for (int a = 0; a < 3; ++a)
      if (hi[a] < o.lo[a] || o.hi[a] < lo[a]) return false;
    return true;
  }
  [[nodiscard]] bool inside(const Box& o) const {
    for (int a = 0; a < 3; ++a)
      if (lo[a] < o.lo[a] || hi[a] > o.hi[a]) return false;
    return true;
  }
};

}  // namespace

Clearance clearance(const MeshArrays& target, const MeshArrays& tool) {
  Clearance r;
  std::map<std::vector<index_t>, int> faces;  // sorted node ids -> how many 3D cells have it
  Box target_box, tool_box;
  for (std::size_t c = 0; c < target.num_cells(); ++c) {
    const ref::RefCell rc = ref::ref_cell(target.cell_types[c]);
    if (rc.dim != 3) continue;
    const auto nodes = target.cell(c);
    for (index_t n : nodes) target_box.add(target.points[n]);
    for (const ref::RefFace& f : rc.faces) {
      std::vector<index_t> k;
      for (int i = 0; i < f.size; ++i) k.push_back(nodes[f.n[i]]);
      std::sort(k.begin(), k.end());
      ++faces[k];
    }
  }
  std::vector<char> on_boundary(target.num_points(), 0);
  for (const auto& [k, count] : faces)
    if (count == 1)
      for (index_t n : k) on_boundary[n] = 1;
  // S: the tool's 2D cells, or the boundary faces of its 3D cells; per node of S, d_m is the
  // shortest side of its faces (offset.hpp's d_m; the paper's, the shortest edge at the node,
  // is at least as long: S' then reaches further than this bound).
  std::vector<std::vector<index_t>> s_faces;
  std::map<std::vector<index_t>, std::pair<int, std::vector<index_t>>> tool_faces;  // sorted -> (count, face)
  for (std::size_t c = 0; c < tool.num_cells(); ++c) {
    const auto nodes = tool.cell(c);
    for (index_t n : nodes) tool_box.add(tool.points[n]);
    const ref::RefCell rc = ref::ref_cell(tool.cell_types[c]);
    if (rc.dim == 2) s_faces.emplace_back(nodes.begin(), nodes.end());
    if (rc.dim != 3) continue;
    for (const ref::RefFace& f : rc.faces) {
      std::vector<index_t> face;
      for (int i = 0; i < f.size; ++i) face.push_back(nodes[f.n[i]]);
      std::vector<index_t> key = face;
      std::sort(key.begin(), key.end());
      auto& slot = tool_faces[key];
      ++slot.first;
      slot.second = face;
    }
  }
  for (const auto& [key, slot] : tool_faces)
    if (slot.first == 1) s_faces.push_back(slot.second);
  std::vector<double> d_m(tool.num_points(), std::numeric_limits<double>::infinity());
  for (const auto& f : s_faces) {
    double shortest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < f.size(); ++i) {
      const auto &a = tool.points[f[i]], &b = tool.points[f[(i + 1) % f.size()]];
      shortest = std::min(shortest, std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                                              (a[2] - b[2]) * (a[2] - b[2])));
    }
    for (index_t n : f) d_m[n] = std::min(d_m[n], shortest);
  }
  double reach = 0;
  for (double d : d_m)
    if (std::isfinite(d)) reach = std::max(reach, 0.5 * d);
  r.tool_box_inside = tool_box.inside(target_box);
  r.offset_reach = reach;
  Box grown = tool_box;
  for (int a = 0; a < 3; ++a) grown.lo[a] -= r.offset_reach, grown.hi[a] += r.offset_reach;
  for (std::size_t c = 0; c < target.num_cells(); ++c) {
    if (ref::ref_cell(target.cell_types[c]).dim != 3) continue;
    const auto nodes = target.cell(c);
    if (std::none_of(nodes.begin(), nodes.end(), [&](index_t n) { return on_boundary[n] != 0; })) continue;
    ++r.boundary_cells;
    Box b;
    for (index_t n : nodes) b.add(target.points[n]);
    r.met_by_tool += b.meets(tool_box);
    r.met_by_offset += b.meets(grown);
  }
  r.clear = r.tool_box_inside && r.met_by_tool == 0;
  r.offset_clear = r.tool_box_inside && r.met_by_offset == 0;
  r.detail = fmt::format("tool box {} the target's; of the {} target cells touching the boundary, {} have a box "
                         "that meets the tool's box, {} the tool's box grown by the reach of S' ({:.4g})",
                         r.tool_box_inside ? "inside" : "NOT inside", r.boundary_cells, r.met_by_tool,
                         r.met_by_offset, r.offset_reach);
  return r;
}

}  // namespace nhmd::corpus
