#include "check/input_check.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "check/cell_checks.hpp"
#include "check/self_overlap.hpp"
#include "check/tool_coverage.hpp"
#include "check/volume_conformity.hpp"
#include "insert/tool_surface.hpp"
#include "mesh/error.hpp"

namespace nhmd::check {

std::string_view to_string(ProblemKind k) {
  switch (k) {
    case ProblemKind::repeated_node: return "repeated_node";
    case ProblemKind::invalid_cell: return "invalid_cell";
    case ProblemKind::undecided_cell: return "undecided_cell";
    case ProblemKind::degenerate_cell: return "degenerate_cell";
    case ProblemKind::cell_not_star_shaped: return "cell_not_star_shaped";
    case ProblemKind::face_shared_by_more_than_two: return "face_shared_by_more_than_two";
    case ProblemKind::face_same_orientation: return "face_same_orientation";
    case ProblemKind::quad_met_by_triangles: return "quad_met_by_triangles";
    case ProblemKind::cells_fold_over_face: return "cells_fold_over_face";
    case ProblemKind::surface_open: return "surface_open";
    case ProblemKind::surface_misoriented: return "surface_misoriented";
    case ProblemKind::surface_self_intersection: return "surface_self_intersection";
    case ProblemKind::tool_covered_twice: return "tool_covered_twice";
    case ProblemKind::cells_overlap: return "cells_overlap";
  }
  return "?";
}

void InputCheck::add(InputProblem p) {
  ++total;
  if (problems.size() < kMaxStored) problems.push_back(std::move(p));
}

std::string describe(const InputCheck& c, const MeshArrays& m, std::size_t max_lines) {
  std::string out;
  for (std::size_t i = 0; i < c.problems.size() && i < max_lines; ++i) {
    const InputProblem& p = c.problems[i];
    std::string cells;
    for (index_t id : p.cells) cells += fmt::format("{}{}", cells.empty() ? "" : ", ", m.cell_name(id));
    out += fmt::format("  {}: {}{}{}\n", to_string(p.kind), cells, cells.empty() ? "" : ": ", p.detail);
  }
  const std::size_t shown = std::min(max_lines, c.problems.size());
  if (c.total > shown) out += fmt::format("  ... and {} more\n", c.total - shown);
  return out;
}

namespace {

// The 2D cells and lines of `m` as simplices owned by their cell; quads split on the diagonal
// through the smallest node id (the cell tables' one rule for target-against-target tests).
std::vector<OwnedSimplex> surface_simplices(const MeshArrays& m) {
  std::vector<OwnedSimplex> out;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const auto n = m.cell(c);
    const index_t owner = static_cast<index_t>(c);
    auto tri = [&](index_t a, index_t b, index_t d) {
      OwnedSimplex s;
      s.owner = owner;
      s.s.size = 3;
      s.s.ids = {a, b, d};
      s.s.p = {m.points[a], m.points[b], m.points[d]};
      out.push_back(s);
    };
    switch (m.cell_types[c]) {
      case CellType::triangle: tri(n[0], n[1], n[2]); break;
      case CellType::quadrilateral: {
        const std::size_t k = static_cast<std::size_t>(std::min_element(n.begin(), n.end()) - n.begin());
        tri(n[k], n[(k + 1) % 4], n[(k + 2) % 4]);
        tri(n[k], n[(k + 2) % 4], n[(k + 3) % 4]);
        break;
      }
      case CellType::line: {
        OwnedSimplex s;
        s.owner = owner;
        s.s.size = 2;
        s.s.ids = {n[0], n[1], invalid_index};
        s.s.p = {m.points[n[0]], m.points[n[1]], m.points[n[1]]};
        out.push_back(s);
        break;
      }
      default: break;
    }
  }
  return out;
}

bool has_repeated_nodes(const InputCheck& c) {
  return std::any_of(c.problems.begin(), c.problems.end(),
                     [](const InputProblem& p) { return p.kind == ProblemKind::repeated_node; });
}

}  // namespace

InputCheck check_target(const MeshArrays& target, const std::string& source, unsigned threads) {
  InputCheck out;
  out.source = source;
  check_cells(target, out);
  if (has_repeated_nodes(out)) return out;  // the overlap test's precondition
  for (const auto& [a, b] : improper_pairs(surface_simplices(target), threads))
    out.add({ProblemKind::cells_overlap, {a, b},
             fmt::format("{} and {} meet beyond their shared nodes", name(target.cell_types[a]),
                         name(target.cell_types[b]))});
  return out;
}

InputCheck check_tool(const MeshArrays& tool, const std::string& source, unsigned threads) {
  InputCheck out;
  out.source = source;
  check_cells(tool, out);
  if (has_repeated_nodes(out)) return out;
  if (tool.dimension() == 3) check_volume_conformity(tool, out);
  const insert::ToolSurface surface = insert::extract_tool_surface(tool, source);
  const insert::SurfaceDefects defects = insert::find_defects(surface);
  // The cells whose surface triangles use edge (a, b), for the message.
  auto cells_of_edge = [&](index_t a, index_t b) {
    std::vector<index_t> cells;
    for (std::size_t t = 0; t < surface.triangles.size(); ++t) {
      const auto& tri = surface.triangles[t];
      const bool ha = tri[0] == a || tri[1] == a || tri[2] == a;
      const bool hb = tri[0] == b || tri[1] == b || tri[2] == b;
      if (ha && hb) cells.push_back(surface.source_cell[t]);
    }
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    return cells;
  };
  constexpr std::size_t kNamed = 20;  // edges whose cells are looked up (a scan each)
  for (std::size_t i = 0; i < defects.open_edges.size(); ++i) {
    const insert::EdgeUse& e = defects.open_edges[i];
    out.add({ProblemKind::surface_open, i < kNamed ? cells_of_edge(e.a, e.b) : std::vector<index_t>{},
             fmt::format("the tool's surface is not closed: the edge of nodes {} is used by {} triangle(s)",
                         tool.node_list({e.a, e.b}), e.uses)});
  }
  for (std::size_t i = 0; i < defects.misoriented_edges.size(); ++i) {
    const insert::EdgeUse& e = defects.misoriented_edges[i];
    out.add({ProblemKind::surface_misoriented, i < kNamed ? cells_of_edge(e.a, e.b) : std::vector<index_t>{},
             fmt::format("the tool's surface is not consistently oriented: its two cells on the edge of nodes {} "
                         "traverse it in the same direction (they must traverse it in opposite directions)",
                         tool.node_list({e.a, e.b}))});
  }
  if (!defects.ok()) return out;  // the tests below need a closed surface

  std::vector<OwnedSimplex> tris;
  tris.reserve(surface.triangles.size());
  for (std::size_t t = 0; t < surface.triangles.size(); ++t) {
    OwnedSimplex s;
    s.owner = static_cast<index_t>(t);
    s.s.size = 3;
    s.s.ids = surface.triangles[t];
    for (int k = 0; k < 3; ++k) s.s.p[k] = surface.points[surface.triangles[t][k]];
    tris.push_back(s);
  }
  const auto crossings = improper_pairs(tris, threads);
  for (const auto& [a, b] : crossings) {
    const index_t ca = surface.source_cell[a], cb = surface.source_cell[b];
    const auto& ta = surface.triangles[a];
    const auto& tb = surface.triangles[b];
    out.add({ProblemKind::surface_self_intersection, ca == cb ? std::vector<index_t>{ca} : std::vector<index_t>{ca, cb},
             fmt::format("the tool's surface intersects itself: triangles (nodes {}) and (nodes {}) meet beyond "
                         "their shared nodes (cells crossing, overlapping, or a hanging node)",
                         tool.node_list(ta), tool.node_list(tb))});
  }
  if (crossings.empty()) check_tool_coverage(tool, surface, out);
  return out;
}

void require_valid_inputs(const MeshArrays& target, const MeshArrays& tool, const std::string& target_name,
                          const std::string& tool_name, unsigned threads) {
  const InputCheck t = check_tool(tool, tool_name, threads);
  const InputCheck g = check_target(target, target_name, threads);
  if (t.ok() && g.ok()) return;
  std::string msg;
  auto part = [&](const InputCheck& c, const MeshArrays& m, std::string_view role) {
    if (c.ok()) return;
    msg += fmt::format("{}{}: the {} is not a valid input: {} problem{}\n  {}\n{}", msg.empty() ? "" : "\n", c.source,
                       role, c.total, c.total == 1 ? "" : "s", m.numbering_line(), describe(c, m));
  };
  part(t, tool, "tool");
  part(g, target, "target");
  msg += "(nhmd insert checks both inputs before it works; --trust-inputs skips the check)";
  throw InputError(msg);
}

}  // namespace nhmd::check
