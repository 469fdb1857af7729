#include "insert/detect.hpp"

#include <algorithm>
#include <map>

#include "geometry/intersect.hpp"
#include "insert/context.hpp"

namespace nhmd::insert {

namespace {

using geo::Point3;

// True if the closed segment or triangle meets any closed tool triangle or, by the warped-quad
// rule, the other triangulation of a warped tool quad (the region between the two is tool: a
// cell reaching into it touches one of them): the context's guard triangles.
bool touches_tool(const InsertionContext& ctx, std::span<const Point3> simplex) {
  const ToolSurface& s = ctx.surface;
  bool hit = false;
  ctx.tool_tree.for_each_overlap(geo::bounding_box(simplex), [&](index_t i) {
    if (hit) return;
    const auto& t = ctx.guard[i];
    const Point3 &a = s.points[t[0]], &b = s.points[t[1]], &c = s.points[t[2]];
    hit = simplex.size() == 2 ? geo::segment_intersects_triangle(simplex[0], simplex[1], a, b, c)
                              : geo::triangles_intersect(simplex[0], simplex[1], simplex[2], a, b, c);
  });
  return hit;
}

}  // namespace

// A quad is covered by both of its triangulations: the one exception to the split rule
// (mesh/cell_type.hpp quad_both_splits).
void cell_simplices(const MeshArrays& m, index_t c, std::vector<std::array<Point3, 3>>& tris,
                    std::vector<std::array<Point3, 2>>& segs) {
  tris.clear();
  segs.clear();
  const auto nodes = m.cell(c);
  const auto& d = descriptor(m.cell_types[c]);
  auto p = [&](int local) { return m.points[nodes[local]]; };
  if (d.dimension == 1) {
    segs.push_back({p(0), p(1)});
    return;
  }
  for (int f = 0; f < d.num_faces; ++f) {
    const auto& lf = d.faces[f];
    if (lf.size == 3) {
      tris.push_back({p(lf.nodes[0]), p(lf.nodes[1]), p(lf.nodes[2])});
    } else {
      for (const auto& t : quad_both_splits)
        tris.push_back({p(lf.nodes[t[0]]), p(lf.nodes[t[1]]), p(lf.nodes[t[2]])});
    }
  }
}

void mark_terminals(const MeshArrays& target, const Nhmd& mesh, Detection& d) {
  const index_t nc = static_cast<index_t>(target.num_cells());
  d.removed_by_type = {};
  d.removed_node_inside = d.removed_touching = d.removed_extra = d.removed_room = 0;
  d.terminal_nodes.clear();
  d.terminal_edges.clear();
  d.terminal_faces.clear();
  std::vector<CellId> around;
  for (index_t c = 0; c < nc; ++c) {
    switch (d.cell_removal[c]) {
      case Removal::kept: continue;
      case Removal::node_inside: ++d.removed_node_inside; break;
      case Removal::touches_tool: ++d.removed_touching; break;
      case Removal::extra_layer: ++d.removed_extra; break;
      case Removal::room: ++d.removed_room; break;
    }
    ++d.removed_by_type[static_cast<int>(target.cell_types[c])];
  }

  // Terminal nodes: used by a kept and by a removed cell.
  for (index_t v = 0; v < target.num_points(); ++v) {
    mesh.cells_around_node(NodeId(v), around);
    bool kept = false, removed = false;
    for (CellId c : around) (d.removed(TargetCell(mesh.input_cell(c))) ? removed : kept) = true;
    if (kept && removed) d.terminal_nodes.push_back(v);
  }

  // Terminal edges: edges of removed 2D cells that a kept 2D cell also has.
  std::map<std::pair<index_t, index_t>, TerminalEdge> edges;
  std::vector<EdgeId> occ;
  for (index_t c = mesh.cell_begin()[4]; c < mesh.cell_begin()[6]; ++c) {
    if (!d.removed(TargetCell(mesh.input_cell(CellId(c))))) continue;
    const auto& desc = descriptor(mesh.type(CellId(c)));
    for (int le = 0; le < desc.num_edges; ++le) {
      const auto [a, b] = mesh.edge_nodes({CellId(c), static_cast<std::uint8_t>(le)});
      mesh.edge_occurrences(a, b, occ);
      for (const EdgeId& o : occ) {
        const TargetCell kc(mesh.input_cell(o.cell));
        if (dimension(mesh.type(o.cell)) != 2 || d.removed(kc)) continue;
        const auto key = std::minmax(a.value, b.value);
        auto it = edges.find(key);
        if (it != edges.end() && it->second.kept_cell <= kc) continue;
        const auto [ka, kb] = mesh.edge_nodes(o);
        edges[key] = TerminalEdge{ka.value, kb.value, kc};
      }
    }
  }
  for (const auto& [key, e] : edges) d.terminal_edges.push_back(e);

  // Terminal faces: faces of removed 3D cells that a kept 3D cell also has.
  std::map<std::array<index_t, 4>, TerminalFace> faces;
  std::vector<FaceId> across;
  for (index_t c = mesh.cell_begin()[0]; c < mesh.cell_begin()[4]; ++c) {
    if (!d.removed(TargetCell(mesh.input_cell(CellId(c))))) continue;
    const auto& desc = descriptor(mesh.type(CellId(c)));
    for (int lf = 0; lf < desc.num_faces; ++lf) {
      mesh.faces_across({CellId(c), static_cast<std::uint8_t>(lf)}, across);
      for (const FaceId& g : across) {
        const TargetCell kc(mesh.input_cell(g.cell));
        if (d.removed(kc)) continue;
        const LocalNodes fn = mesh.face_nodes(g);
        TerminalFace tf{fn.size, {invalid_index, invalid_index, invalid_index, invalid_index}, kc};
        for (int i = 0; i < fn.size; ++i) tf.nodes[i] = fn.nodes[i].value;
        std::array<index_t, 4> key = tf.nodes;
        std::sort(key.begin(), key.end());
        auto it = faces.find(key);
        if (it == faces.end() || kc < it->second.kept_cell) faces[key] = tf;
      }
    }
  }
  for (const auto& [key, f] : faces) d.terminal_faces.push_back(f);
}

void detect_undesired(InsertionContext& ctx, int extra_layers, unsigned threads) {
  const MeshArrays& target = ctx.target;
  Detection& d = ctx.detection;
  d = Detection{};
  const std::size_t nc = target.num_cells();
  d.node_side = ctx.inside.classify(target.points, threads);
  d.cell_removal.assign(nc, Removal::kept);
  std::vector<std::array<Point3, 3>> tris;
  std::vector<std::array<Point3, 2>> segs;
  for (index_t c = 0; c < nc; ++c) {
    bool inside_node = false;
    for (index_t v : target.cell(c)) inside_node |= d.node_side[v] == Side::inside;
    if (inside_node) {
      d.cell_removal[c] = Removal::node_inside;
      continue;
    }
    cell_simplices(target, c, tris, segs);
    bool touch = false;
    for (const auto& s : segs) touch = touch || touches_tool(ctx, s);
    for (const auto& t : tris) touch = touch || touches_tool(ctx, t);
    if (touch) d.cell_removal[c] = Removal::touches_tool;
  }

  const Nhmd& mesh = ctx.target_mesh;
  std::vector<CellId> around;
  for (int layer = 0; layer < extra_layers; ++layer) {
    std::vector<index_t> grow;
    for (index_t v = 0; v < target.num_points(); ++v) {
      mesh.cells_around_node(NodeId(v), around);
      const bool touches_removed = std::any_of(around.begin(), around.end(), [&](CellId c) {
        return d.cell_removal[mesh.input_cell(c)] != Removal::kept;
      });
      if (!touches_removed) continue;
      for (CellId c : around)
        if (d.cell_removal[mesh.input_cell(c)] == Removal::kept) grow.push_back(mesh.input_cell(c));
    }
    if (grow.empty()) break;
    for (index_t c : grow) d.cell_removal[c] = Removal::extra_layer;
  }

  mark_terminals(target, mesh, d);
}

std::size_t make_room(InsertionContext& ctx, const std::vector<index_t>& nodes, const std::vector<char>* keep) {
  const Nhmd& mesh = ctx.target_mesh;
  Detection& d = ctx.detection;
  std::vector<CellId> around;
  std::size_t grown = 0;
  for (index_t v : nodes) {
    mesh.cells_around_node(NodeId(v), around);
    for (CellId c : around) {
      Removal& r = d.cell_removal[mesh.input_cell(c)];
      if (r != Removal::kept || (keep && (*keep)[mesh.input_cell(c)])) continue;
      r = Removal::room;
      ++grown;
    }
  }
  if (grown) mark_terminals(ctx.target, mesh, d);
  return grown;
}

}  // namespace nhmd::insert
