// Removal for volume targets (detect_volume.hpp): detect.cpp's detection with S' (and S) in
// place of S, one more reason (a cell that holds S' inside it), and the target's lower-dimensional
// cells following the 3D cells they bound.
#include "insert/detect_volume.hpp"

#include <algorithm>

#include "geometry/box_tree.hpp"
#include "geometry/intersect.hpp"
#include "insert/context.hpp"

namespace nhmd::insert {

namespace {

using geo::Point3;

// The triangles of one surface (guard triangles over their points) in a box tree.
struct GuardSet {
  const std::vector<Point3>* points = nullptr;
  const std::vector<std::array<index_t, 3>>* triangles = nullptr;
  const geo::BoxTree* tree = nullptr;
};

geo::BoxTree guard_tree(const std::vector<Point3>& points, const std::vector<std::array<index_t, 3>>& triangles) {
  std::vector<geo::Box3> boxes;
  boxes.reserve(triangles.size());
  for (const auto& t : triangles) boxes.push_back(geo::bounding_box(points[t[0]], points[t[1]], points[t[2]]));
  return geo::BoxTree(boxes);
}

// True if the closed segment or triangle meets a closed triangle of g.
bool touches(const GuardSet& g, std::span<const Point3> simplex) {
  bool hit = false;
  g.tree->for_each_overlap(geo::bounding_box(simplex), [&](index_t i) {
    if (hit) return;
    const auto& t = (*g.triangles)[i];
    const Point3 &a = (*g.points)[t[0]], &b = (*g.points)[t[1]], &c = (*g.points)[t[2]];
    hit = simplex.size() == 2 ? geo::segment_intersects_triangle(simplex[0], simplex[1], a, b, c)
                              : geo::triangles_intersect(simplex[0], simplex[1], simplex[2], a, b, c);
  });
  return hit;
}

// One node of each connected component of S' (the smallest id): a cell that holds one component
// strictly inside without meeting it holds all of that component.
std::vector<index_t> component_representatives(const PolygonSurface& s) {
  std::vector<index_t> reps;
  std::vector<bool> seen(s.points().size(), false);
  std::vector<index_t> stack;
  for (index_t v : s.surface_nodes()) {
    if (seen[v]) continue;
    reps.push_back(v);
    seen[v] = true;
    stack.assign(1, v);
    while (!stack.empty()) {
      const index_t u = stack.back();
      stack.pop_back();
      for (index_t w : s.neighbours(u))
        if (!seen[w]) {
          seen[w] = true;
          stack.push_back(w);
        }
    }
  }
  return reps;
}

// True if p lies strictly inside 3D cell c of m, for a cell whose faces do not meet p's
// component: inside the closed surface of its faces (quads by the split rule; exact parity,
// inside.hpp's brute-force test), or strictly inside the tet between the two triangulations of
// a warped quad face (the other split would call it inside).
bool cell_holds(const MeshArrays& m, index_t c, const Point3& p) {
  const auto nodes = m.cell(c);
  const CellDescriptor& d = descriptor(m.cell_types[c]);
  std::vector<Point3> pts;
  pts.reserve(nodes.size());
  for (index_t v : nodes) pts.push_back(m.points[v]);
  std::vector<std::array<index_t, 3>> tris;
  for (int f = 0; f < d.num_faces; ++f) {
    const LocalFace& lf = d.faces[f];
    if (lf.size == 3) {
      tris.push_back({lf.nodes[0], lf.nodes[1], lf.nodes[2]});
      continue;
    }
    const std::array<index_t, 4> ids{nodes[lf.nodes[0]], nodes[lf.nodes[1]], nodes[lf.nodes[2]], nodes[lf.nodes[3]]};
    for (const auto& t : quad_split(std::span<const index_t, 4>(ids)))
      tris.push_back({lf.nodes[t[0]], lf.nodes[t[1]], lf.nodes[t[2]]});
    const Point3 &a = pts[lf.nodes[0]], &b = pts[lf.nodes[1]], &q = pts[lf.nodes[2]], &e = pts[lf.nodes[3]];
    const int o = geo::orient3d(a, b, q, e);
    if (o == 0) continue;  // planar: no sliver
    // Strictly inside the tet (a, b, q, e) oriented positively.
    const std::array<Point3, 4> t = o > 0 ? std::array<Point3, 4>{a, b, q, e} : std::array<Point3, 4>{b, a, q, e};
    if (geo::orient3d(t[0], t[1], t[2], p) > 0 && geo::orient3d(t[0], t[3], t[1], p) > 0 &&
        geo::orient3d(t[1], t[3], t[2], p) > 0 && geo::orient3d(t[2], t[3], t[0], p) > 0)
      return true;
  }
  return classify_brute_force(pts, tris, p) != Side::outside;
}

}  // namespace

void detect_undesired_volume(InsertionContext& ctx, const OffsetSurface& offset, int extra_layers, unsigned threads) {
  const MeshArrays& target = ctx.target;
  const Nhmd& mesh = ctx.target_mesh;
  Detection& d = ctx.detection;
  d = Detection{};
  const index_t nc = static_cast<index_t>(target.num_cells());

  // Nodes against S' (inside or on it: removed).
  const InsideTest inside_offset(offset.triangles);
  d.node_side = inside_offset.classify(target.points, threads);
  d.cell_removal.assign(nc, Removal::kept);

  const geo::BoxTree offset_tree = guard_tree(offset.triangles.points, offset.guard);
  const GuardSet s_prime{&offset.triangles.points, &offset.guard, &offset_tree};
  const GuardSet s{&ctx.surface.points, &ctx.guard, &ctx.tool_tree};
  geo::Box3 near = offset_tree.bounds();
  near.extend(ctx.tool_tree.bounds());

  std::vector<std::array<Point3, 3>> tris;
  std::vector<std::array<Point3, 2>> segs;
  // Judges cell c by its own nodes and faces: a node inside or on S', a face (segment,
  // triangle) meeting S' or S.
  auto judge = [&](index_t c) {
    bool node_in = false;
    for (index_t v : target.cell(c)) node_in |= d.node_side[v] != Side::outside;
    if (node_in) return Removal::node_inside;
    geo::Box3 box;
    for (index_t v : target.cell(c)) box.extend(target.points[v]);
    if (!box.overlaps(near)) return Removal::kept;
    cell_simplices(target, c, tris, segs);
    for (const auto& t : tris)
      if (touches(s_prime, t) || touches(s, t)) return Removal::touches_tool;
    for (const auto& g : segs)
      if (touches(s_prime, g) || touches(s, g)) return Removal::touches_tool;
    return Removal::kept;
  };
  for (index_t c = 0; c < nc; ++c)
    if (dimension(target.cell_types[c]) == 3) d.cell_removal[c] = judge(c);

  // A kept 3D cell that holds a component of S' strictly inside (a tool smaller than a cell).
  const std::vector<index_t> reps = component_representatives(offset.surface);
  if (!reps.empty()) {
    for (index_t c = 0; c < nc; ++c) {
      if (dimension(target.cell_types[c]) != 3 || d.removed(TargetCell(c))) continue;
      geo::Box3 box;
      for (index_t v : target.cell(c)) box.extend(target.points[v]);
      for (index_t r : reps)
        if (box.contains(offset.points[r]) && cell_holds(target, c, offset.points[r])) {
          d.cell_removal[c] = Removal::touches_tool;
          break;
        }
    }
  }

  // Extra layers, node-adjacent, over the 3D cells (detect.cpp's rule).
  std::vector<CellId> around;
  for (int layer = 0; layer < extra_layers; ++layer) {
    std::vector<index_t> grow;
    for (index_t v = 0; v < target.num_points(); ++v) {
      mesh.cells_around_node(NodeId(v), around);
      const bool touches_removed = std::any_of(around.begin(), around.end(), [&](CellId c) {
        return dimension(mesh.type(c)) == 3 && d.removed(TargetCell(mesh.input_cell(c)));
      });
      if (!touches_removed) continue;
      for (CellId c : around)
        if (dimension(mesh.type(c)) == 3 && !d.removed(TargetCell(mesh.input_cell(c))))
          grow.push_back(mesh.input_cell(c));
    }
    if (grow.empty()) break;
    for (index_t c : grow) d.cell_removal[c] = Removal::extra_layer;
  }

  // Lower-dimensional cells follow the 3D cells that have all their nodes: removed when every
  // one is (with the first reason among them, in Removal's order), kept when one is kept. A
  // cell that bounds no 3D cell is judged by its own nodes and faces, as a 3D cell is.
  for (index_t c = 0; c < nc; ++c) {
    if (dimension(target.cell_types[c]) == 3) continue;
    const auto nodes = target.cell(c);
    mesh.cells_around_node(NodeId(nodes[0]), around);
    bool any3d = false, kept3d = false;
    Removal why = Removal::room;
    for (CellId k : around) {
      if (dimension(mesh.type(k)) != 3) continue;
      const auto kn = mesh.nodes(k);
      const bool has_all = std::all_of(nodes.begin(), nodes.end(), [&](index_t v) {
        return std::find(kn.begin(), kn.end(), v) != kn.end();
      });
      if (!has_all) continue;
      any3d = true;
      const Removal r = d.cell_removal[mesh.input_cell(k)];
      if (r == Removal::kept) {
        kept3d = true;
        break;
      }
      why = std::min(why, r);
    }
    d.cell_removal[c] = !any3d ? judge(c) : kept3d ? Removal::kept : why;
  }

  mark_terminals(target, mesh, d);
}

}  // namespace nhmd::insert
