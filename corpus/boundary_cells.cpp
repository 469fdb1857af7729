#include "boundary_cells.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <set>

#include "reference/cell_tables.hpp"

namespace nhmd::corpus {
namespace {

using Coords = std::vector<std::array<double, 3>>;  // sorted: a cell's place, whatever its numbering
using Nodes = std::vector<index_t>;                 // sorted node ids

int dim_of(CellType t) { return ref::ref_cell(t).dim; }

Coords coords_of(const MeshArrays& m, std::size_t c) {
  Coords k;
  for (index_t n : m.cell(c)) k.push_back(m.points[n]);
  std::sort(k.begin(), k.end());
  return k;
}

Nodes sorted(Nodes n) {
  std::sort(n.begin(), n.end());
  return n;
}

std::int64_t origin_of(const MeshArrays& out, std::size_t c) {
  const auto it = out.cell_data.find("origin");
  return it == out.cell_data.end() ? -1 : it->second[c];
}

std::string where(const MeshArrays& m, std::size_t c) {
  const auto& p = m.points[m.cell(c)[0]];
  return fmt::format("{} {} (first node ({}, {}, {}))", name(m.cell_types[c]), c, p[0], p[1], p[2]);
}

// The faces (size 3, 4) and edges (size 2) of every 3D cell of `m` accepted by `keep`, as
// sorted node ids; and, per face or edge, the 3D cells that have it.
std::map<Nodes, std::vector<std::size_t>> faces_and_edges(const MeshArrays& m, auto keep) {
  std::map<Nodes, std::vector<std::size_t>> f;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    if (dim_of(m.cell_types[c]) != 3 || !keep(c)) continue;
    const ref::RefCell rc = ref::ref_cell(m.cell_types[c]);
    const auto nodes = m.cell(c);
    for (const ref::RefFace& face : rc.faces) {
      Nodes n;
      for (int i = 0; i < face.size; ++i) n.push_back(nodes[face.n[i]]);
      f[sorted(n)].push_back(c);
    }
    for (const auto& e : rc.edges) f[sorted({nodes[e[0]], nodes[e[1]]})].push_back(c);
  }
  return f;
}

}  // namespace

bool has_boundary_cells(const MeshArrays& target) {
  if (target.dimension() != 3) return false;
  return std::any_of(target.cell_types.begin(), target.cell_types.end(),
                     [](CellType t) { return dim_of(t) == 1 || dim_of(t) == 2; });
}

BoundaryCellVerdict check_boundary_cells(const MeshArrays& target, const MeshArrays& out) {
  BoundaryCellVerdict v;
  if (!out.cell_data.count("origin")) {
    v.violations.push_back("the output has no \"origin\" cell data: its cells cannot be told apart");
    return v;
  }
  std::vector<std::string> keys;  // the target's integer cell data, to be carried
  for (const auto& [k, values] : target.cell_data)
    if (k != "origin") keys.push_back(k);
  for (const std::string& k : keys)
    if (!out.cell_data.count(k))
      v.violations.push_back(fmt::format("the target's cell data \"{}\" is not in the output", k));

  // 1. Each kept or modified 2D/1D cell of the output lies on a face/edge of a non-tool 3D cell.
  const auto out_faces = faces_and_edges(out, [&](std::size_t c) { return origin_of(out, c) != 2; });
  std::map<Coords, std::vector<std::size_t>> out_lower;  // output 2D/1D cells with origin 0, by place
  for (std::size_t c = 0; c < out.num_cells(); ++c) {
    const int d = dim_of(out.cell_types[c]);
    const std::int64_t o = origin_of(out, c);
    if ((d != 1 && d != 2) || (o != 0 && o != 1)) continue;
    ++v.output_cells;
    const auto nodes = out.cell(c);
    if (!out_faces.count(sorted(Nodes(nodes.begin(), nodes.end()))))
      v.violations.push_back(fmt::format("output {} (origin {}) is not {} of any kept, modified or filler 3D cell",
                                         where(out, c), o, d == 2 ? "a face" : "an edge"));
    if (o == 0) out_lower[coords_of(out, c)].push_back(c);
  }

  // 2. Each target 2D/1D cell of a 3D cell kept unchanged is in the output, with its tags.
  std::set<Coords> unchanged;  // places of the output's 3D cells with origin 0
  for (std::size_t c = 0; c < out.num_cells(); ++c)
    if (dim_of(out.cell_types[c]) == 3 && origin_of(out, c) == 0) unchanged.insert(coords_of(out, c));
  const auto target_faces = faces_and_edges(target, [](std::size_t) { return true; });
  std::set<Coords> target_lower;
  std::map<std::pair<int, std::string>, std::set<std::int64_t>> values_by_dim;  // (dim, key) -> values
  for (std::size_t c = 0; c < target.num_cells(); ++c) {
    const int d = dim_of(target.cell_types[c]);
    if (d != 1 && d != 2) continue;
    ++v.target_cells;
    const Coords place = coords_of(target, c);
    target_lower.insert(place);
    for (const std::string& k : keys) values_by_dim[{d, k}].insert(target.cell_data.at(k)[c]);
    const auto nodes = target.cell(c);
    const auto it = target_faces.find(sorted(Nodes(nodes.begin(), nodes.end())));
    if (it == target_faces.end()) continue;  // a loose boundary cell of the input: not ours to judge
    const bool kept = std::any_of(it->second.begin(), it->second.end(),
                                  [&](std::size_t k) { return unchanged.count(coords_of(target, k)) > 0; });
    if (!kept) continue;
    ++v.required;
    const auto found = out_lower.find(place);
    std::size_t match = out.num_cells();
    if (found != out_lower.end())
      for (std::size_t o : found->second)
        if (out.cell_types[o] == target.cell_types[c]) match = o;
    if (match == out.num_cells()) {
      v.violations.push_back(fmt::format("target {} bounds a 3D cell kept unchanged but is not in the output "
                                         "(origin 0, same coordinates)",
                                         where(target, c)));
      continue;
    }
    for (const std::string& k : keys) {
      const auto ok = out.cell_data.find(k);
      if (ok != out.cell_data.end() && ok->second[match] != target.cell_data.at(k)[c])
        v.violations.push_back(fmt::format("output {} carries {} = {}, the target cell {} had {}", where(out, match),
                                           k, ok->second[match], c, target.cell_data.at(k)[c]));
    }
  }

  // 3. Kept 2D/1D cells come from the target; modified ones carry one of the target's tags.
  for (std::size_t c = 0; c < out.num_cells(); ++c) {
    const int d = dim_of(out.cell_types[c]);
    const std::int64_t o = origin_of(out, c);
    if ((d != 1 && d != 2) || (o != 0 && o != 1)) continue;
    if (o == 0 && !target_lower.count(coords_of(out, c)))
      v.violations.push_back(fmt::format("output {} has origin 0 (kept) but no target cell has its coordinates",
                                         where(out, c)));
    if (o == 1)
      for (const std::string& k : keys) {
        const auto ok = out.cell_data.find(k);
        if (ok == out.cell_data.end()) continue;
        const auto& allowed = values_by_dim[{d, k}];
        if (!allowed.count(ok->second[c]))
          v.violations.push_back(fmt::format("output {} (modified) carries {} = {}, which no {}D target cell has",
                                             where(out, c), k, ok->second[c], d));
      }
  }
  return v;
}

}  // namespace nhmd::corpus
